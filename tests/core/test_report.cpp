// Mesh report and EdgeTopology: exact numbers on small meshes built here (every surface type,
// every kind of defect), and every mesh of the shared MANIFEST against its independently computed
// statistics.
#include <gtest/gtest.h>
#include "test_data.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/report.h"

namespace {

#define EXPECT_CONTAINS(haystack, needle)                                                            \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos)                                  \
      << "text: \"" << (haystack) << "\"\n does not contain: \"" << (needle) << "\""

orb::TriMesh mesh(const std::vector<std::array<double, 3>>& v, const std::vector<std::array<int, 3>>& f) {
  orb::TriMesh m;
  m.V.resize(static_cast<int>(v.size()), 3);
  for (size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) m.V(static_cast<int>(i), k) = v[i][static_cast<size_t>(k)];
  m.F.resize(static_cast<int>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i)
    for (int k = 0; k < 3; ++k) m.F(static_cast<int>(i), k) = f[i][static_cast<size_t>(k)];
  return m;
}

/// Outward-oriented tetrahedron.
orb::TriMesh tet() {
  return mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

/// Random distinct positions: every face of a combinatorial construction is non-degenerate.
orb::RowMat3d random_positions(int n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  orb::RowMat3d V(n, 3);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) V(i, k) = u(rng);
  return V;
}

enum class Glue { Torus, Klein, Annulus, Moebius };

/// n x m grid of quads split into triangles, glued into the given surface:
/// Torus/Klein: rows j mod m; Annulus/Moebius: rows 0..m (boundary); column n is column 0,
/// flipped (j -> -j or m-j) for Klein and Moebius.
orb::TriMesh grid(Glue g, int n, int m) {
  const bool closed_rows = g == Glue::Torus || g == Glue::Klein;
  const int rows = closed_rows ? m : m + 1;
  auto vid = [&](int i, int j) {
    if (closed_rows) j = ((j % m) + m) % m;
    if (i == n) {
      i = 0;
      if (g == Glue::Klein) j = (m - j) % m;
      if (g == Glue::Moebius) j = m - j;
    }
    return i * rows + j;
  };
  orb::TriMesh t;
  t.V = random_positions(n * rows);
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const int a = vid(i, j), b = vid(i + 1, j), c = vid(i + 1, j + 1), d = vid(i, j + 1);
      f.push_back({a, b, c});
      f.push_back({a, c, d});
    }
  t.F.resize(static_cast<int>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i)
    for (int k = 0; k < 3; ++k) t.F(static_cast<int>(i), k) = f[i][static_cast<size_t>(k)];
  return t;
}

/// Hemi-icosahedron: the icosahedron with antipodal points identified (6 vertices, 10 faces, RP^2).
orb::TriMesh projective_plane() {
  const double p = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> ico;
  for (double s : {-1.0, 1.0})
    for (double t : {-1.0, 1.0}) {
      ico.emplace_back(0, s, t * p);
      ico.emplace_back(s, t * p, 0);
      ico.emplace_back(t * p, 0, s);
    }
  std::vector<int> cls(12, -1);
  orb::TriMesh m;
  m.V.resize(6, 3);
  int next = 0;
  for (int i = 0; i < 12; ++i) {
    if (cls[static_cast<size_t>(i)] >= 0) continue;
    for (int j = 0; j < 12; ++j)
      if ((ico[static_cast<size_t>(j)] + ico[static_cast<size_t>(i)]).norm() < 1e-9) cls[static_cast<size_t>(j)] = next;
    cls[static_cast<size_t>(i)] = next;
    m.V.row(next++) = ico[static_cast<size_t>(i)].transpose();
  }
  std::set<std::set<int>> seen;
  std::vector<std::array<int, 3>> f;
  for (int a = 0; a < 12; ++a)
    for (int b = a + 1; b < 12; ++b)
      for (int c = b + 1; c < 12; ++c) {
        auto d = [&](int x, int y) { return (ico[static_cast<size_t>(x)] - ico[static_cast<size_t>(y)]).squaredNorm(); };
        if (std::abs(d(a, b) - 4) > 1e-9 || std::abs(d(b, c) - 4) > 1e-9 || std::abs(d(a, c) - 4) > 1e-9) continue;
        const std::set<int> key{cls[static_cast<size_t>(a)], cls[static_cast<size_t>(b)], cls[static_cast<size_t>(c)]};
        if (seen.insert(key).second)
          f.push_back({cls[static_cast<size_t>(a)], cls[static_cast<size_t>(b)], cls[static_cast<size_t>(c)]});
      }
  m.F.resize(static_cast<int>(f.size()), 3);
  for (size_t i = 0; i < f.size(); ++i)
    for (int k = 0; k < 3; ++k) m.F(static_cast<int>(i), k) = f[i][static_cast<size_t>(k)];
  return m;
}

orb::PolyMesh cube_quads() {
  orb::PolyMesh p;
  p.V.resize(8, 3);
  p.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, 1, 0, 1, 1, 1, 1, 0, 1, 1;
  p.face_index = {0, 3, 2, 1, 4, 5, 6, 7, 0, 1, 5, 4, 1, 2, 6, 5, 2, 3, 7, 6, 3, 0, 4, 7};
  p.face_start = {0, 4, 8, 12, 16, 20, 24};
  p.source = "generated:cube";
  return p;
}

orb::PolyMesh to_poly(const orb::TriMesh& t) {
  orb::PolyMesh p;
  p.V = t.V;
  p.face_start.clear();
  for (int f = 0; f <= t.num_faces(); ++f) p.face_start.push_back(3 * f);
  p.face_index.assign(t.F.data(), t.F.data() + t.F.size());
  return p;
}

}  // namespace

// ---------------------------------------------------------------------------------- surfaces

TEST(Report, Tetrahedron) {
  const orb::MeshReport r = orb::make_report(tet());
  EXPECT_EQ(r.vertices, 4);
  EXPECT_EQ(r.faces, 4);
  EXPECT_EQ(r.edges, 6);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.boundary_loops, 0);
  EXPECT_EQ(r.boundary_edges, 0);
  EXPECT_TRUE(r.edge_manifold);
  EXPECT_TRUE(r.vertex_manifold);
  EXPECT_TRUE(r.oriented);
  EXPECT_TRUE(r.orientable);
  EXPECT_EQ(r.genus, 0);
  EXPECT_EQ(r.surface, orb::SurfaceType::Sphere);
  EXPECT_EQ(r.degenerate_faces + r.duplicate_faces + r.duplicate_vertices + r.unreferenced_vertices, 0);
  EXPECT_TRUE(r.clean());
  EXPECT_TRUE(r.problems().empty());
  EXPECT_EQ(r.topology_string(), "sphere (chi=2, 0 boundary loops)");
  EXPECT_CONTAINS(r.text(), "4 vertices, 4 faces, 6 edges");
  EXPECT_CONTAINS(r.text(), "clean");
  EXPECT_NO_THROW(orb::require_clean(r, "test"));
}

TEST(Report, SingleTriangleIsADisk) {
  const orb::MeshReport r = orb::make_report(mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}));
  EXPECT_EQ(r.edges, 3);
  EXPECT_EQ(r.boundary_edges, 3);
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_EQ(r.euler_characteristic, 1);
  EXPECT_EQ(r.surface, orb::SurfaceType::Disk);
  EXPECT_EQ(r.genus, 0);
  EXPECT_TRUE(r.clean());
}

TEST(Report, EverySurfaceTypeIsRecognised) {
  struct Case {
    const char* name;
    orb::TriMesh m;
    orb::SurfaceType type;
    int chi, loops, genus;
    bool orientable;
  };
  // A hexagonal fan: a disk with an interior vertex.
  orb::TriMesh fan;
  fan.V = random_positions(7);
  fan.F.resize(6, 3);
  for (int i = 0; i < 6; ++i) fan.F.row(i) << 0, 1 + i, 1 + (i + 1) % 6;
  const std::vector<Case> cases = {
      {"tet", tet(), orb::SurfaceType::Sphere, 2, 0, 0, true},
      {"fan", fan, orb::SurfaceType::Disk, 1, 1, 0, true},
      {"torus", grid(Glue::Torus, 6, 5), orb::SurfaceType::Torus, 0, 0, 1, true},
      {"annulus", grid(Glue::Annulus, 6, 2), orb::SurfaceType::Annulus, 0, 2, 0, true},
      {"moebius", grid(Glue::Moebius, 6, 1), orb::SurfaceType::MobiusBand, 0, 1, 1, false},
      {"klein", grid(Glue::Klein, 6, 5), orb::SurfaceType::KleinBottle, 0, 0, 2, false},
      {"rp2", projective_plane(), orb::SurfaceType::ProjectivePlane, 1, 0, 1, false},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const orb::MeshReport r = orb::make_report(c.m);
    EXPECT_TRUE(r.edge_manifold);
    EXPECT_TRUE(r.vertex_manifold);
    EXPECT_EQ(r.components, 1);
    EXPECT_EQ(r.euler_characteristic, c.chi);
    EXPECT_EQ(r.boundary_loops, c.loops);
    EXPECT_EQ(r.orientable, c.orientable);
    EXPECT_EQ(r.genus, c.genus);
    EXPECT_EQ(r.surface, c.type) << to_string(r.surface);
    EXPECT_EQ(r.degenerate_faces, 0);
    // Non-orientable surfaces cannot be oriented, and that is not a problem of the mesh.
    if (!c.orientable) {
      EXPECT_FALSE(r.oriented);
    }
    EXPECT_TRUE(r.clean()) << r.text();
    EXPECT_CONTAINS(r.topology_string(), to_string(c.type));
  }
  const orb::TriMesh rp2 = projective_plane();
  EXPECT_EQ(rp2.num_vertices(), 6);
  EXPECT_EQ(rp2.num_faces(), 10);
  // Outside the table: a torus with one face removed (chi = -1, 1 loop) is "other", genus 1.
  orb::TriMesh punctured = grid(Glue::Torus, 6, 5);
  punctured.F.conservativeResize(punctured.num_faces() - 1, 3);
  const orb::MeshReport r = orb::make_report(punctured);
  EXPECT_EQ(r.surface, orb::SurfaceType::Other);
  EXPECT_EQ(r.euler_characteristic, -1);
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_EQ(r.genus, 1);
  EXPECT_TRUE(r.clean());
  EXPECT_EQ(r.topology_string(), "other (chi=-1, 1 boundary loop, genus 1)");
}

TEST(Report, MoebiusStripOfTriangles) {
  // Width-one strip, 8 segments, the classic half-twist embedding in 3D.
  const int n = 8;
  orb::TriMesh m;
  m.V.resize(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    const double th = 2 * M_PI * i / n;
    for (int s = 0; s < 2; ++s) {
      const double w = s == 0 ? -0.3 : 0.3;
      m.V.row(2 * i + s) << (1 + w * std::cos(th / 2)) * std::cos(th), (1 + w * std::cos(th / 2)) * std::sin(th),
          w * std::sin(th / 2);
    }
  }
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    const int c = i + 1 < n ? 2 * (i + 1) : 1, d = i + 1 < n ? 2 * (i + 1) + 1 : 0;  // twist at the seam
    f.push_back({a, c, d});
    f.push_back({a, d, b});
  }
  m.F.resize(2 * n, 3);
  for (int i = 0; i < 2 * n; ++i) m.F.row(i) << f[static_cast<size_t>(i)][0], f[static_cast<size_t>(i)][1], f[static_cast<size_t>(i)][2];
  const orb::MeshReport r = orb::make_report(m);
  EXPECT_EQ(r.euler_characteristic, 0);
  EXPECT_EQ(r.boundary_loops, 1);
  EXPECT_EQ(r.boundary_edges, 2 * n);
  EXPECT_FALSE(r.orientable);
  EXPECT_FALSE(r.oriented);
  EXPECT_EQ(r.misoriented_edges, 1);  // the seam edge
  EXPECT_EQ(r.surface, orb::SurfaceType::MobiusBand);
  EXPECT_EQ(r.genus, 1);
  EXPECT_EQ(r.degenerate_faces, 0);
  EXPECT_EQ(r.topology_string(), "mobius band (chi=0, 1 boundary loop, non-orientable)");
}

// ---------------------------------------------------------------------------------- defects

TEST(Report, TwoComponents) {
  orb::TriMesh m = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 0, 0}, {6, 0, 0}, {5, 1, 0}}, {{0, 1, 2}, {3, 4, 5}});
  const orb::MeshReport r = orb::make_report(m);
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.boundary_loops, 2);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_EQ(r.surface, orb::SurfaceType::Other);
  EXPECT_EQ(r.genus, 0);  // sum over the two disks
  EXPECT_FALSE(r.clean());
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_EQ(r.problems()[0], "2 components");
  EXPECT_EQ(r.topology_string(), "other (chi=2, 2 boundary loops, 2 components, genus 0)");
}

TEST(Report, NonManifoldEdge) {
  // Three triangles on edge 0-1.
  orb::TriMesh m = mesh({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}},
                        {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  const orb::MeshReport r = orb::make_report(m);
  EXPECT_FALSE(r.edge_manifold);
  EXPECT_EQ(r.nonmanifold_edges, 1);
  EXPECT_EQ(r.first_nonmanifold_edges_v, (std::vector<int>{0, 1}));
  EXPECT_FALSE(r.vertex_manifold);  // the faces around 0 (and 1) are not one fan
  EXPECT_EQ(r.nonmanifold_vertices, 2);
  EXPECT_FALSE(r.oriented);
  EXPECT_FALSE(r.orientable);
  EXPECT_EQ(r.genus, -1);
  EXPECT_EQ(r.surface, orb::SurfaceType::Other);
  EXPECT_EQ(r.edges, 7);
  EXPECT_EQ(r.boundary_edges, 6);
  const auto p = r.problems();
  ASSERT_GE(p.size(), 1u);
  EXPECT_EQ(p[0], "1 non-manifold edge (first: 0-1)");
  try {
    orb::require_clean(r, "embed");
    ADD_FAILURE() << "require_clean accepted a non-manifold mesh";
  } catch (const orb::MeshError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("embed: 1 non-manifold edge (first: 0-1); 2 non-manifold vertices", 0), 0u)
        << e.what();
  }
  // EdgeTopology refuses it, naming the edge.
  try {
    orb::EdgeTopology t(m);
    ADD_FAILURE() << "EdgeTopology accepted a non-manifold edge";
  } catch (const orb::MeshError& e) {
    EXPECT_CONTAINS(e.what(), "0-1");
    EXPECT_CONTAINS(e.what(), "3 faces");
  }
}

TEST(Report, ManyNonManifoldEdgesListFirstFive) {
  // A "book" of 3 pages on each of 6 edges of a path: 6 non-manifold edges, 5 listed.
  orb::TriMesh m;
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;
  for (int i = 0; i < 7; ++i) v.push_back({double(i), 0, 0});
  for (int e = 0; e < 6; ++e)
    for (int k = 0; k < 3; ++k) {
      v.push_back({e + 0.5, std::cos(2.0 * k), std::sin(2.0 * k)});
      f.push_back({e, e + 1, static_cast<int>(v.size()) - 1});
    }
  const orb::MeshReport r = orb::make_report(mesh(v, f));
  EXPECT_EQ(r.nonmanifold_edges, 6);
  EXPECT_EQ(r.first_nonmanifold_edges_v, (std::vector<int>{0, 1, 1, 2, 2, 3, 3, 4, 4, 5}));
  EXPECT_EQ(r.problems()[0], "6 non-manifold edges (first: 0-1, 1-2, 2-3, 3-4, 4-5, ...)");
}

TEST(Report, PinchedVertex) {
  // Two tetrahedra sharing vertex 0.
  orb::TriMesh m = mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},
                        {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}, {0, 5, 4}, {0, 4, 6}, {0, 6, 5}, {4, 5, 6}});
  const orb::MeshReport r = orb::make_report(m);
  EXPECT_TRUE(r.edge_manifold);
  EXPECT_FALSE(r.vertex_manifold);
  EXPECT_EQ(r.nonmanifold_vertices, 1);
  EXPECT_EQ(r.first_nonmanifold_vertices, (std::vector<int>{0}));
  EXPECT_EQ(r.components, 1);  // connected through the shared vertex
  EXPECT_EQ(r.euler_characteristic, 3);
  EXPECT_EQ(r.edges, 12);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.genus, -1);
  EXPECT_EQ(r.surface, orb::SurfaceType::Other);
  EXPECT_EQ(r.problems(), (std::vector<std::string>{"1 non-manifold vertex (first: 0)"}));
  // EdgeTopology takes it (every edge has two faces).
  EXPECT_EQ(orb::EdgeTopology(m).num_edges(), 12);
}

TEST(Report, FlippedFace) {
  orb::TriMesh m = tet();
  std::swap(m.F(3, 1), m.F(3, 2));
  const orb::MeshReport r = orb::make_report(m);
  EXPECT_FALSE(r.oriented);
  EXPECT_TRUE(r.orientable);
  EXPECT_EQ(r.misoriented_edges, 3);
  EXPECT_EQ(r.first_misoriented_edges_v, (std::vector<int>{1, 2, 1, 3, 2, 3}));
  EXPECT_EQ(r.surface, orb::SurfaceType::Sphere);
  EXPECT_EQ(r.genus, 0);
  EXPECT_FALSE(r.clean());
  EXPECT_EQ(r.problems(), (std::vector<std::string>{
                              "not consistently oriented: 3 edges are used twice in the same direction "
                              "(first: 1-2, 1-3, 2-3)"}));
}

TEST(Report, QuadsAndTriangulation) {
  const orb::PolyMesh cube = cube_quads();
  const orb::MeshReport r = orb::make_report(cube);
  EXPECT_EQ(r.source, "generated:cube");
  EXPECT_EQ(r.non_triangle_faces, 6);
  EXPECT_EQ(r.first_non_triangle_faces, (std::vector<int>{0, 1, 2, 3, 4}));
  EXPECT_EQ(r.edges, 12);
  EXPECT_EQ(r.euler_characteristic, 2);
  EXPECT_TRUE(r.oriented);
  EXPECT_EQ(r.surface, orb::SurfaceType::Sphere);
  EXPECT_FALSE(r.clean());
  EXPECT_EQ(r.problems(), (std::vector<std::string>{"6 non-triangle faces (first: 0, 1, 2, 3, 4, ...)"}));
  EXPECT_CONTAINS(r.text(), "generated:cube");
  const orb::MeshReport t = orb::make_report(orb::triangulate_polygons(cube));
  EXPECT_EQ(t.faces, 12);
  EXPECT_EQ(t.edges, 18);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_TRUE(t.clean()) << t.text();
}

TEST(Report, DegenerateDuplicateUnreferencedNonFinite) {
  orb::TriMesh m = tet();
  // A repeated index, a zero-area (collinear) face, a tiny but well-shaped face (not degenerate:
  // the threshold is relative to the face's own size), a duplicate of face 0 reversed.
  m.V.conservativeResize(10, 3);
  m.V.row(4) << 5, 0, 0;
  m.V.row(5) << 6, 0, 0;
  m.V.row(6) << 7, 0, 0;                  // 4, 5, 6 collinear
  m.V.row(7) << 9, 9, 9;                  // unreferenced
  m.V.row(8) << 1e-9, 0, 0;               // tiny triangle 0-8-9
  m.V.row(9) << 0, 1e-9, 0;
  m.F.conservativeResize(8, 3);
  m.F.row(4) << 4, 4, 5;
  m.F.row(5) << 4, 5, 6;
  m.F.row(6) << 0, 8, 9;
  m.F.row(7) << 1, 0, 2;  // same vertex set as face 0
  orb::MeshReport r = orb::make_report(m);
  EXPECT_EQ(r.degenerate_faces, 2);
  EXPECT_EQ(r.first_degenerate_faces, (std::vector<int>{4, 5}));
  EXPECT_EQ(r.duplicate_faces, 1);
  EXPECT_EQ(r.first_duplicate_faces, (std::vector<int>{7}));
  EXPECT_EQ(r.unreferenced_vertices, 1);
  EXPECT_EQ(r.first_unreferenced_vertices, (std::vector<int>{7}));
  const auto p = r.problems();
  EXPECT_NE(std::find(p.begin(), p.end(), "2 degenerate faces (first: 4, 5)"), p.end());
  EXPECT_NE(std::find(p.begin(), p.end(), "1 duplicate face (first: 7)"), p.end());
  EXPECT_NE(std::find(p.begin(), p.end(), "mesh has 1 unreferenced vertex (first: 7)"), p.end());
  // Duplicate positions and non-finite coordinates.
  orb::TriMesh d = tet();
  d.V.conservativeResize(7, 3);
  d.V.row(4) = d.V.row(1);
  d.V.row(5) = d.V.row(1);
  d.V.row(6) << std::nan(""), 0, 0;
  d.F.conservativeResize(6, 3);
  d.F.row(4) << 4, 5, 6;
  d.F.row(5) << 0, 1, 6;
  r = orb::make_report(d);
  EXPECT_EQ(r.duplicate_vertices, 2);
  EXPECT_EQ(r.nonfinite_vertices, 1);
  EXPECT_EQ(r.first_nonfinite_vertices, (std::vector<int>{6}));
  EXPECT_EQ(r.problems()[0], "1 vertex with NaN/Inf coordinates (first: 6)");
  EXPECT_FALSE(r.clean());
}

TEST(Report, RejectsBrokenIndexArrays) {
  orb::TriMesh m = tet();
  m.F(2, 1) = 9;
  EXPECT_THROW(orb::make_report(m), orb::MeshError);
  orb::PolyMesh p = cube_quads();
  p.face_start.back() = 99;
  EXPECT_THROW(orb::make_report(p), orb::MeshError);
  EXPECT_THROW(orb::to_trimesh(p), orb::MeshError);
}

TEST(Report, PolyAndTriReportsAgree) {
  const orb::TriMesh m = grid(Glue::Klein, 7, 5);
  const orb::MeshReport a = orb::make_report(m), b = orb::make_report(to_poly(m));
  EXPECT_EQ(a.text(), b.text());
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.genus, b.genus);
}

TEST(Report, SurfaceTypeTable) {
  const auto& all = orb::all_surface_types();
  ASSERT_EQ(all.size(), 8u);
  std::set<std::string> names;
  for (orb::SurfaceType t : all) names.insert(orb::to_string(t));
  EXPECT_EQ(names.size(), all.size());
  EXPECT_EQ(std::string(orb::to_string(orb::SurfaceType::Sphere)), "sphere");
  EXPECT_EQ(std::string(orb::to_string(orb::SurfaceType::MobiusBand)), "mobius band");
  EXPECT_EQ(std::string(orb::to_string(orb::SurfaceType::ProjectivePlane)), "projective plane");
  EXPECT_EQ(std::string(orb::to_string(orb::SurfaceType::Other)), "other");
  EXPECT_EQ(all.back(), orb::SurfaceType::Other);
}

// ---------------------------------------------------------------------------------- EdgeTopology

TEST(EdgeTopology, TetrahedronAndDisk) {
  const orb::TriMesh m = tet();
  const orb::EdgeTopology t(m);
  ASSERT_EQ(t.num_edges(), 6);
  for (int e = 0; e < t.num_edges(); ++e) {
    EXPECT_LT(t.edge_v[e][0], t.edge_v[e][1]);
    if (e > 0) {
      EXPECT_LT(t.edge_v[e - 1], t.edge_v[e]);  // ids by sorted endpoint pair
    }
    EXPECT_FALSE(t.is_boundary(e));
    EXPECT_EQ(t.find_edge(t.edge_v[e][0], t.edge_v[e][1]), e);
    EXPECT_EQ(t.find_edge(t.edge_v[e][1], t.edge_v[e][0]), e);
  }
  for (int f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) {
      const int e = t.face_edge[3 * f + k];
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      EXPECT_EQ(t.edge_v[e][0], std::min(a, b));
      EXPECT_EQ(t.edge_v[e][1], std::max(a, b));
      EXPECT_TRUE(t.edge_face[e][0] == f || t.edge_face[e][1] == f);
    }
  ASSERT_EQ(t.vert_edge_start.size(), 5u);
  for (int v = 0; v < 4; ++v) {
    EXPECT_EQ(t.vert_edge_start[v + 1] - t.vert_edge_start[v], 3);
    for (int i = t.vert_edge_start[v]; i < t.vert_edge_start[v + 1]; ++i) {
      const int e = t.vert_edge[i];
      EXPECT_TRUE(t.edge_v[e][0] == v || t.edge_v[e][1] == v);
      if (i > t.vert_edge_start[v]) {
        EXPECT_LT(t.vert_edge[i - 1], e);
      }
    }
  }
  EXPECT_EQ(t.find_edge(0, 0), -1);
  EXPECT_EQ(t.find_edge(0, 7), -1);
  EXPECT_EQ(t.find_edge(-1, 2), -1);
  // A two-triangle square: one interior edge, four boundary edges.
  const orb::TriMesh sq = mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
  const orb::EdgeTopology s(sq);
  ASSERT_EQ(s.num_edges(), 5);
  int boundary = 0;
  for (int e = 0; e < 5; ++e) boundary += s.is_boundary(e);
  EXPECT_EQ(boundary, 4);
  const int diag = s.find_edge(2, 0);
  ASSERT_GE(diag, 0);
  EXPECT_EQ(s.edge_face[diag], (std::array<int, 2>{0, 1}));
  EXPECT_EQ(s.find_edge(1, 3), -1);
}

TEST(EdgeTopology, RejectsRepeatedVerticesAndBadIndices) {
  orb::TriMesh m = tet();
  m.F(1, 2) = m.F(1, 0);
  EXPECT_THROW(orb::EdgeTopology{m}, orb::MeshError);
  m = tet();
  m.F(0, 0) = 4;
  EXPECT_THROW(orb::EdgeTopology{m}, orb::MeshError);
}

TEST(EdgeTopology, AgreesWithReportOnLargerMeshes) {
  for (const orb::TriMesh& m : {grid(Glue::Torus, 60, 40), grid(Glue::Moebius, 50, 8)}) {
    const orb::EdgeTopology t(m);
    const orb::MeshReport r = orb::make_report(m);
    EXPECT_EQ(t.num_edges(), r.edges);
    int boundary = 0;
    for (int e = 0; e < t.num_edges(); ++e) boundary += t.is_boundary(e);
    EXPECT_EQ(boundary, r.boundary_edges);
    EXPECT_EQ(t.vert_edge.size(), 2u * static_cast<size_t>(t.num_edges()));
  }
}

TEST(EdgeTopology, FromTheReportEqualsItsOwn) {
  // make_report(m, &t) builds t from the report's sort: the same arrays as EdgeTopology(m).
  orb::TriMesh pinched = mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 0, 0}, {-1, -1, 0}, {0, -1, 0}},
                              {{0, 1, 2}, {0, 2, 3}, {0, 4, 5}, {0, 5, 6}});
  for (const orb::TriMesh& m : {tet(), grid(Glue::Torus, 30, 20), grid(Glue::Moebius, 25, 6), pinched}) {
    const orb::EdgeTopology own(m);
    orb::EdgeTopology t;
    const orb::MeshReport r = orb::make_report(m, &t);
    EXPECT_EQ(r.edges, own.num_edges());
    EXPECT_EQ(t.edge_v, own.edge_v);
    EXPECT_EQ(t.edge_face, own.edge_face);
    EXPECT_EQ(t.face_edge, own.face_edge);
    EXPECT_EQ(t.vert_edge_start, own.vert_edge_start);
    EXPECT_EQ(t.vert_edge, own.vert_edge);
    const orb::MeshReport plain = orb::make_report(m);
    EXPECT_EQ(r.text(), plain.text());
  }
  // Where EdgeTopology(m) would throw (a non-manifold edge, a repeated vertex), t stays empty and
  // the report is the same as without it.
  orb::TriMesh book = mesh({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
  orb::TriMesh repeated = tet();
  repeated.F(1, 2) = repeated.F(1, 0);
  for (const orb::TriMesh& m : {book, repeated}) {
    EXPECT_THROW(orb::EdgeTopology{m}, orb::MeshError);
    orb::EdgeTopology t;
    const orb::MeshReport r = orb::make_report(m, &t);
    EXPECT_EQ(t.num_edges(), 0);
    EXPECT_TRUE(t.face_edge.empty());
    EXPECT_EQ(r.text(), orb::make_report(m).text());
  }
}

// ---------------------------------------------------------------------------------- shared meshes

namespace {

std::string shared_dir() { return orb::test::shared_dir(); }  // test_data.h: environment, then CMake

struct ManifestRow {
  std::map<std::string, std::string> col;
  const std::string& operator[](const std::string& k) const {
    static const std::string none;
    auto it = col.find(k);
    return it == col.end() ? none : it->second;
  }
};

std::vector<ManifestRow> read_manifest(const std::string& path) {
  std::ifstream in(path);
  std::vector<ManifestRow> rows;
  std::string line;
  std::vector<std::string> header;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : s) {
      if (c == '\t') {
        out.push_back(cur);
        cur.clear();
      } else if (c != '\r') {
        cur += c;
      }
    }
    out.push_back(cur);
    return out;
  };
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto cells = split(line);
    if (header.empty()) {
      header = cells;
      continue;
    }
    ManifestRow r;
    for (size_t i = 0; i < header.size() && i < cells.size(); ++i) r.col[header[i]] = cells[i];
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace

TEST(SharedMeshes, ReportMatchesManifest) {
  const std::filesystem::path dir = std::filesystem::path(shared_dir()) / "meshes";
  const std::filesystem::path manifest = dir / "MANIFEST.tsv";
  if (!std::filesystem::exists(manifest)) GTEST_SKIP() << "no " << manifest.string();
  const auto rows = read_manifest(manifest.string());
  ASSERT_GT(rows.size(), 0u);
  int checked = 0;
  for (const ManifestRow& row : rows) {
    const std::string file = row["file"];
    SCOPED_TRACE(file);
    const orb::PolyMesh m = orb::read_poly_mesh((dir / file).string());
    const orb::MeshReport r = orb::make_report(m);
    auto num = [&](const char* k) { return std::stoi(row[k]); };
    auto yes = [&](const char* k) {
      EXPECT_TRUE(row[k] == "yes" || row[k] == "no") << k << " = " << row[k];
      return row[k] == "yes";
    };
    EXPECT_EQ(r.vertices, num("vertices"));
    EXPECT_EQ(r.faces, num("faces"));
    EXPECT_EQ(r.boundary_loops, num("boundary_loops"));
    EXPECT_EQ(r.euler_characteristic, num("euler_char"));
    EXPECT_EQ(r.components, num("components"));
    EXPECT_EQ(r.edge_manifold, yes("edge_manifold"));
    EXPECT_EQ(r.vertex_manifold, yes("vertex_manifold"));
    EXPECT_EQ(r.oriented, yes("oriented"));
    EXPECT_EQ(r.orientable, yes("orientable"));
    EXPECT_EQ(r.non_triangle_faces, num("non_tri_faces"));
    EXPECT_EQ(r.duplicate_vertices, num("dup_vertices"));
    EXPECT_EQ(r.unreferenced_vertices, num("unref_vertices"));
    EXPECT_EQ(r.boundary_edges, num("boundary_edges"));
    EXPECT_EQ(r.nonmanifold_edges, num("nonmanifold_edges"));
    EXPECT_EQ(r.duplicate_faces, num("dup_faces"));
    EXPECT_EQ(r.degenerate_faces, num("degenerate_faces"));
    EXPECT_EQ(r.clean(), yes("clean")) << r.text();
    EXPECT_EQ(r.boundary_loops == 0, yes("closed"));
    const std::string g = row["genus"];
    if (g == "NA") {
      EXPECT_EQ(r.genus, -1);
    } else if (g.rfind("nonorientable(k=", 0) == 0) {
      EXPECT_EQ(r.genus, std::stoi(g.substr(16)));
    } else {
      EXPECT_EQ(r.genus, std::stoi(g));
    }
    const std::string topo = row["topology"];
    if (topo == "sphere") {
      EXPECT_EQ(r.surface, orb::SurfaceType::Sphere);
    }
    if (topo == "disk") {
      EXPECT_EQ(r.surface, orb::SurfaceType::Disk);
    }
    if (topo == "torus") {
      EXPECT_EQ(r.surface, orb::SurfaceType::Torus);
    }
    if (topo == "annulus") {
      EXPECT_EQ(r.surface, orb::SurfaceType::Annulus);
    }
    if (topo == "Moebius strip") {
      EXPECT_EQ(r.surface, orb::SurfaceType::MobiusBand);
    }
    if (r.clean()) {
      // Clean meshes go through to_trimesh and EdgeTopology without complaint.
      const orb::TriMesh t = orb::to_trimesh(m);
      const orb::EdgeTopology topo_e(t);
      EXPECT_EQ(topo_e.num_edges(), r.edges);
    }
    ++checked;
  }
  EXPECT_EQ(checked, static_cast<int>(rows.size()));
}

TEST(SharedMeshes, SpotPlyAndObjAgree) {
  const std::filesystem::path dir = std::filesystem::path(shared_dir()) / "meshes";
  if (!std::filesystem::exists(dir / "spot.ply") || !std::filesystem::exists(dir / "spot.obj"))
    GTEST_SKIP() << "no spot.ply / spot.obj in " << dir.string();
  const orb::PolyMesh ply = orb::read_poly_mesh((dir / "spot.ply").string());
  const orb::PolyMesh obj = orb::read_poly_mesh((dir / "spot.obj").string());
  const orb::MeshReport a = orb::make_report(ply), b = orb::make_report(obj);
  EXPECT_EQ(a.vertices, b.vertices);
  EXPECT_EQ(a.faces, b.faces);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.euler_characteristic, b.euler_characteristic);
  EXPECT_EQ(a.boundary_loops, b.boundary_loops);
  EXPECT_EQ(a.surface, b.surface);
  EXPECT_EQ(a.surface, orb::SurfaceType::Sphere);
  EXPECT_EQ(a.clean(), b.clean());
}
