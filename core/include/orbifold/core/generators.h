#pragma once
// Meshes generated in code, for tests, demos and benchmarks. All are clean, consistently
// oriented where the surface is orientable, and deterministic for a given seed.
#include <cstdint>
#include <map>
#include <string>
#include <vector>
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

/// Parameter names accepted by generator `name` (in declaration order; all optional, missing ones
/// take the defaults of the make_* function). Throws InputError on an unknown name.
const std::vector<std::string>& generator_parameters(const std::string& name);

/// Calls the generator `name` with `params` (see generator_parameters(); integer parameters and
/// "seed" must hold integral values). Throws InputError on an unknown name (listing the valid
/// ones), an unknown parameter (listing the valid ones for that generator), a non-integral value
/// for an integer parameter, or any value the make_* function rejects.
TriMesh make_generated(const std::string& name, const std::map<std::string, double>& params);

// Sizes and validity (every generator throws InputError naming the parameter and its allowed range;
// every output is a simplicial complex: no repeated vertex in a face, no two faces on the same
// three vertices, every edge in one or two faces, the link of every vertex one cycle or one path):
//  icosphere(s)          s in [0, 10]: V = 10*4^s + 2, F = 20*4^s; noise in [0, 0.5].
//  icosphere_near(t)     t in [1, 10*4^10+2]: the smallest level s with 10*4^s+2 >= t. The count
//                        is 10*4^s+2, NOT t (levels jump by x4; e.g. t = 1000 gives 2562).
//  bumpy_blob(s, a)      s as icosphere, amplitude a in [0, 2]; five Gaussian bumps (radius >= 1).
//  disk(rings)           rings in [1, 2000]: ring i has 6i vertices, V = 1 + 3 rings (rings+1),
//                        F = 6 rings^2; noise in [0, 0.25] of the ring spacing (boundary vertices
//                        move along the circle only); bump finite.
//  torus(n, m)           n, m >= 3 (n around the axis, m around the tube): V = n m, F = 2 n m;
//                        0 < r < R; noise in [0, 0.25] of the grid spacing.
//  annulus(n, m)         n >= 3 around, m >= 1 edge layers across: V = n (m+1), F = 2 n m;
//                        0 < r0 < r1; noise in [0, 0.25] (boundary vertices move along the circles).
//  moebius(n, m)         n >= 3 along, m >= 1 across: V = n (m+1), F = 2 n m, one boundary loop
//                        of 2n edges; noise in [0, 0.25].
//  klein_bottle(n, m)    n >= 3 (along u), m >= 3 (around the figure-8): V = n m, F = 2 n m;
//                        noise in [0, 0.25].
//  projective_plane(r)   rings r in [2, 2000]: V = 1 + 3 r^2, F = 6 r^2, chi = 1; coordinates from
//                        the Bryant-Kusner parametrisation of Boy's surface (an immersion).
// The minimum sizes are the smallest for which the grid is a simplicial complex (below them
// edges or faces would repeat). All sizes are additionally capped at 20M vertices. V, F are exact.

}  // namespace orb
