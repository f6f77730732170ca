#pragma once
// Meshes generated in code, for tests, demos and benchmarks. All are clean, consistently
// oriented where the surface is orientable, and deterministic for a given seed.
#include <cstdint>
#include <string>
#include "orbifold/core/mesh.h"

namespace orb {

/// Icosphere: `subdivisions` Loop-style midpoint subdivisions of the icosahedron projected to the
/// unit sphere (10*4^s+2 vertices), each vertex moved radially by noise * U(-1,1) * mean edge length.
TriMesh make_icosphere(int subdivisions, double noise = 0.0, std::uint64_t seed = 1);
/// Icosphere with about `target_vertices` vertices: the smallest subdivision level reaching it.
TriMesh make_icosphere_near(int target_vertices, double noise = 0.0, std::uint64_t seed = 1);
/// Sphere-type "bumpy blob": icosphere with radius 1 + amplitude * sum of a few smooth bumps.
TriMesh make_bumpy_blob(int subdivisions, double amplitude = 0.3, std::uint64_t seed = 1);
/// Unit disk (z = bump * (1-r^2)), `rings` concentric rings, noise in the plane.
TriMesh make_disk(int rings, double noise = 0.0, double bump = 0.0, std::uint64_t seed = 1);
/// Torus with radii R > r, n x m grid.
TriMesh make_torus(int n, int m, double R = 1.0, double r = 0.4, double noise = 0.0, std::uint64_t seed = 1);
/// Annulus (planar ring r in [r0, r1], n around x m across), optional bump in z.
TriMesh make_annulus(int n, int m, double r0 = 0.5, double r1 = 1.0, double noise = 0.0, std::uint64_t seed = 1);
/// Moebius band: n along x m across (non-orientable: faces stored with the orientation the
/// parametrisation gives them; one seam of inconsistently oriented edges).
TriMesh make_moebius(int n, int m, double noise = 0.0, std::uint64_t seed = 1);
/// Klein bottle (immersed figure-8 form; self-intersections do not matter): n x m grid.
TriMesh make_klein_bottle(int n, int m, double noise = 0.0, std::uint64_t seed = 1);
/// Real projective plane: a disk whose boundary is glued antipodally (crosscap), `rings` rings.
TriMesh make_projective_plane(int rings, double noise = 0.0, std::uint64_t seed = 1);

/// Builds a generator by name with parameters given as a flat key->number map; used by experiments.
/// Names: icosphere, icosphere_near, bumpy_blob, disk, torus, annulus, moebius, klein_bottle,
/// projective_plane. Throws InputError on unknown names.
const std::vector<std::string>& generator_names();

}  // namespace orb
