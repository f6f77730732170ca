#pragma once
// Generated fixture meshes (core only): one small mesh per topology and a disk with boundary
// chords, shared by every test layer.
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>
#include "orbifold/core/generators.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/report.h"

namespace orb::test {

/// A small generated mesh of each topology (the fixture family of the group tests); an empty
/// mesh for a topology that is no wallpaper quotient (SurfaceType::Other).
inline TriMesh mesh_of(SurfaceType t, std::uint64_t seed) {
  switch (t) {
    case SurfaceType::Sphere: return make_bumpy_blob(3, 0.3, seed);
    case SurfaceType::Disk: return make_disk(10, 0.15, 0.3, seed);
    case SurfaceType::Torus: return make_torus(24, 12, 1.0, 0.4, 0.1, seed);
    case SurfaceType::Annulus: return make_annulus(32, 8, 0.5, 1.0, 0.1, seed);
    case SurfaceType::MobiusBand: return make_moebius(40, 6, 0.05, seed);
    case SurfaceType::KleinBottle: return make_klein_bottle(24, 16, 0.05, seed);
    case SurfaceType::ProjectivePlane: return make_projective_plane(10, 0.05, seed);
    default: return {};
  }
}

/// Number of interior edges whose two endpoints lie on the boundary.
inline int count_boundary_chords(const TriMesh& m) {
  const EdgeTopology topo(m);
  std::vector<char> on_boundary(m.num_vertices(), 0);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (topo.is_boundary(e)) on_boundary[topo.edge_v[e][0]] = on_boundary[topo.edge_v[e][1]] = 1;
  int chords = 0;
  for (int e = 0; e < topo.num_edges(); ++e)
    if (!topo.is_boundary(e) && on_boundary[topo.edge_v[e][0]] && on_boundary[topo.edge_v[e][1]]) ++chords;
  return chords;
}

/// A gently curved grid disk (nx by ny vertices, interior jittered by `seed`) whose four corner
/// quads are split along the diagonal that joins two boundary vertices: four boundary chords.
inline TriMesh disk_with_chords(std::uint64_t seed, int nx = 12, int ny = 9) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  TriMesh m;
  m.V.resize(nx * ny, 3);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool inner = i > 0 && j > 0 && i < nx - 1 && j < ny - 1;
      const double x = i + (inner ? jitter(rng) : 0.0), y = j + (inner ? jitter(rng) : 0.0);
      m.V.row(j * nx + i) << x, y, 0.1 * std::sin(0.7 * x) * std::cos(0.5 * y);
    }
  m.F.resize(2 * (nx - 1) * (ny - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const int v00 = j * nx + i, v10 = v00 + 1, v01 = v00 + nx, v11 = v01 + 1;
      const bool chord = (i == 0 && j == 0) || (i == nx - 2 && j == ny - 2);  // v10-v01 joins two boundary vertices
      if (chord) {
        m.F.row(f++) << v00, v10, v01;
        m.F.row(f++) << v10, v11, v01;
      } else {
        // in the other two corners the default diagonal v00-v11 is the chord
        m.F.row(f++) << v00, v10, v11;
        m.F.row(f++) << v00, v11, v01;
      }
    }
  return m;
}

/// A closed tube of radius 1 along z from 0 to `length` (n vertices per ring, rings about 0.8 of
/// the ring's edge apart, quads split along one diagonal, every angle acute or right), closed by a
/// fan at each end (apex vertices last: bottom at z = -0.5, top at z = length + 0.5). Vertex
/// j * n + i is at angle 2 pi i / n on ring j. Outward orientation. A genus-0 mesh with a long
/// protrusion: marks on ring 2 leave the far end exponentially small in a harmonic map.
inline TriMesh capsule(double length, int n = 12) {
  const double kPi = 3.14159265358979323846;
  const double h = 0.8 * 2 * std::sin(kPi / n);
  const int rings = static_cast<int>(std::ceil(length / h)) + 1;
  TriMesh m;
  m.V.resize(rings * n + 2, 3);
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < n; ++i)
      m.V.row(j * n + i) << std::cos(2 * kPi * i / n), std::sin(2 * kPi * i / n), length * j / (rings - 1);
  const int bottom = rings * n, top = bottom + 1;
  m.V.row(bottom) << 0, 0, -0.5;
  m.V.row(top) << 0, 0, length + 0.5;
  std::vector<Eigen::Vector3i> F;
  for (int j = 0; j + 1 < rings; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * n + i, b = j * n + (i + 1) % n, c = a + n, d = b + n;
      F.emplace_back(a, b, d);
      F.emplace_back(a, d, c);
    }
  for (int i = 0; i < n; ++i) {
    F.emplace_back(bottom, (i + 1) % n, i);
    F.emplace_back(top, (rings - 1) * n + i, (rings - 1) * n + (i + 1) % n);
  }
  m.F.resize(static_cast<int>(F.size()), 3);
  for (size_t f = 0; f < F.size(); ++f) m.F.row(static_cast<int>(f)) = F[f].transpose();
  return m;
}

}  // namespace orb::test
