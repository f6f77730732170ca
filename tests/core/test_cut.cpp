// Cutting primitives (core/cut.h): shortest paths, cutting along edges, homology cycles, the
// orientation double cover and boundary loops, checked by topology and by geometry.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <set>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/report.h"
#include "mesh_fixtures.h"

using namespace orb;

namespace {

int edge_between(const EdgeTopology& t, int a, int b) {
  for (int e = 0; e < t.num_edges(); ++e)
    if ((t.edge_v[e][0] == a && t.edge_v[e][1] == b) || (t.edge_v[e][0] == b && t.edge_v[e][1] == a)) return e;
  return -1;
}

TEST(Cut, ShortestPathIsAnEdgePathAsLongAsTheTreeSays) {
  const TriMesh m = test::mesh_of(SurfaceType::Sphere, 2);
  const EdgeTopology t(m);
  std::vector<char> target(m.num_vertices(), 0), blocked(m.num_vertices(), 0);
  const int src = 0, dst = m.num_vertices() / 2;
  target[dst] = 1;
  const std::vector<int> p = shortest_path(m, t, {src}, target, blocked);
  ASSERT_GE(p.size(), 2u);
  EXPECT_EQ(p.front(), src);
  EXPECT_EQ(p.back(), dst);
  double len = 0;
  for (size_t i = 0; i + 1 < p.size(); ++i) {
    ASSERT_GE(edge_between(t, p[i], p[i + 1]), 0) << "consecutive path vertices share no edge";
    len += (m.V.row(p[i]) - m.V.row(p[i + 1])).norm();
  }
  const ShortestPathTree tree = shortest_path_tree(m, t, {src});
  EXPECT_NEAR(len, tree.dist[dst], 1e-12);
  // Straight-line distance is a lower bound.
  EXPECT_GE(len, (m.V.row(src) - m.V.row(dst)).norm() - 1e-12);
  // Blocking the path's inner vertices forces a path that is no shorter and avoids them.
  for (size_t i = 1; i + 1 < p.size(); ++i) blocked[p[i]] = 1;
  const std::vector<int> q = shortest_path(m, t, {src}, target, blocked);
  ASSERT_GE(q.size(), 2u);
  for (size_t i = 1; i + 1 < q.size(); ++i) EXPECT_FALSE(blocked[q[i]]);
  double lq = 0;
  for (size_t i = 0; i + 1 < q.size(); ++i) lq += (m.V.row(q[i]) - m.V.row(q[i + 1])).norm();
  EXPECT_GE(lq, len - 1e-12);
}

TEST(Cut, HomologyCyclesCountTheGenerators) {
  struct Case { SurfaceType t; size_t cycles; };
  // 2g on a closed orientable surface, k on a closed surface with k crosscaps.
  for (const Case& c : {Case{SurfaceType::Sphere, 0}, Case{SurfaceType::Torus, 2}, Case{SurfaceType::KleinBottle, 2},
                        Case{SurfaceType::ProjectivePlane, 1}}) {
    const TriMesh m = test::mesh_of(c.t, 3);
    const EdgeTopology t(m);
    const auto cycles = homology_cycles(m, t, 0);
    EXPECT_EQ(cycles.size(), c.cycles) << to_string(c.t);
    for (const auto& cyc : cycles) {
      ASSERT_GE(cyc.size(), 3u);
      std::set<int> distinct(cyc.begin(), cyc.end());
      EXPECT_EQ(distinct.size(), cyc.size()) << "a cycle is not simple";
      for (size_t i = 0; i < cyc.size(); ++i) EXPECT_GE(edge_between(t, cyc[i], cyc[(i + 1) % cyc.size()]), 0);
    }
  }
}

TEST(Cut, CuttingATorusAlongItsCyclesGivesADisk) {
  const TriMesh m = test::mesh_of(SurfaceType::Torus, 1);
  const EdgeTopology t(m);
  std::vector<char> cut(t.num_edges(), 0);
  for (const auto& cyc : homology_cycles(m, t, 0))
    for (size_t i = 0; i < cyc.size(); ++i) cut[edge_between(t, cyc[i], cyc[(i + 1) % cyc.size()])] = 1;
  const CutMesh c = cut_along_edges(m, t, cut, true);
  EXPECT_EQ(c.euler_characteristic(), 1);
  ASSERT_EQ(c.boundary_loops.size(), 1u);
  const TriMesh d = to_trimesh(c, m);
  const MeshReport r = make_report(d);
  EXPECT_EQ(r.surface, SurfaceType::Disk);
  // Every face keeps its original vertices (in reversed order where flipped).
  for (int f = 0; f < m.num_faces(); ++f) {
    std::multiset<int> a, b;
    for (int k = 0; k < 3; ++k) {
      a.insert(m.F(f, k));
      b.insert(c.orig[c.F(f, k)]);
    }
    EXPECT_EQ(a, b);
  }
  // The disk's boundary runs once around the two cycles: each cut edge appears twice.
  int cut_edges = 0;
  for (char x : cut) cut_edges += x;
  EXPECT_EQ(static_cast<int>(c.boundary_loops[0].size()), 2 * cut_edges);
  // Cut-vertex positions are the original ones.
  for (int v = 0; v < c.num_vertices(); ++v) EXPECT_EQ(d.V.row(v), m.V.row(c.orig[v]));
}

TEST(Cut, CuttingNothingChangesNothing) {
  const TriMesh m = test::mesh_of(SurfaceType::Disk, 1);
  const EdgeTopology t(m);
  const CutMesh c = cut_along_edges(m, t, std::vector<char>(t.num_edges(), 0), true);
  EXPECT_EQ(c.num_vertices(), m.num_vertices());
  EXPECT_EQ(c.euler_characteristic(), 1);
  ASSERT_EQ(c.boundary_loops.size(), 1u);
  for (int v = 0; v < c.num_vertices(); ++v) EXPECT_EQ(c.orig[v], v);
}

TEST(Cut, OrientationDoubleCoverOfAMoebiusBandIsAnAnnulus) {
  const TriMesh m = test::mesh_of(SurfaceType::MobiusBand, 1);
  const EdgeTopology t(m);
  const DoubleCover dc = orientation_double_cover(m, t);
  EXPECT_EQ(dc.mesh.num_faces(), 2 * m.num_faces());
  EXPECT_EQ(dc.mesh.num_vertices(), 2 * m.num_vertices());
  const MeshReport r = make_report(dc.mesh);
  EXPECT_EQ(r.surface, SurfaceType::Annulus);
  EXPECT_TRUE(r.oriented);
  for (int v = 0; v < dc.mesh.num_vertices(); ++v) EXPECT_EQ(dc.mesh.V.row(v), m.V.row(dc.base_vertex[v]));
  // An orientable input gives two disjoint copies.
  const TriMesh d = test::mesh_of(SurfaceType::Disk, 1);
  EXPECT_EQ(make_report(orientation_double_cover(d, EdgeTopology(d)).mesh).components, 2);
}

TEST(Cut, BoundaryVertexSetsAreTheBoundaryLoops) {
  const TriMesh a = test::mesh_of(SurfaceType::Annulus, 1);
  const auto sets = boundary_vertex_sets(a, EdgeTopology(a));
  ASSERT_EQ(sets.size(), 2u);
  for (const auto& s : sets) EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
  // The two loops are the inner and outer circles: every vertex of a loop has the same radius.
  for (const auto& s : sets) {
    const double r0 = a.V.row(s.front()).head<2>().norm();
    for (int v : s) EXPECT_NEAR(a.V.row(v).head<2>().norm(), r0, 0.15) << v;
  }
  const TriMesh sph = test::mesh_of(SurfaceType::Sphere, 1);
  EXPECT_TRUE(boundary_vertex_sets(sph, EdgeTopology(sph)).empty());
}

// The copies of cut_along_edges against their definition: union-find of the corners at a vertex
// across every uncut interior edge, numbered by each class's first corner. Faces are compared
// before orientation (orient = false) and after it (same ids, rows reversed where flipped).
struct ReferenceCopies {
  std::vector<int> face_copy;  // 3 #F
  std::vector<int> orig;
};
ReferenceCopies reference_copies(const TriMesh& m, const EdgeTopology& t, const std::vector<char>& cut) {
  const int nc = 3 * m.num_faces();
  std::vector<int> p(nc);
  for (int c = 0; c < nc; ++c) p[c] = c;
  auto find = [&](int x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  };
  auto corner = [&](int f, int v) {
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) == v) return 3 * f + k;
    return -1;
  };
  for (int e = 0; e < t.num_edges(); ++e) {
    if (cut[e] || t.is_boundary(e)) continue;
    for (int v : t.edge_v[e]) p[find(corner(t.edge_face[e][0], v))] = find(corner(t.edge_face[e][1], v));
  }
  ReferenceCopies r;
  std::vector<int> id(nc, -1);
  r.face_copy.resize(nc);
  for (int c = 0; c < nc; ++c) {
    const int root = find(c);
    if (id[root] < 0) {
      id[root] = static_cast<int>(r.orig.size());
      r.orig.push_back(m.F(c / 3, c % 3));
    }
    r.face_copy[c] = id[root];
  }
  return r;
}

void expect_reference_copies(const TriMesh& m, const std::vector<char>& cut, bool orient, const char* what) {
  const EdgeTopology t(m);
  const ReferenceCopies ref = reference_copies(m, t, cut);
  const CutMesh c = cut_along_edges(m, t, cut, orient);
  EXPECT_EQ(c.orig, ref.orig) << what;
  ASSERT_EQ(c.flipped.size(), static_cast<size_t>(m.num_faces())) << what;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int j = c.flipped[f] ? (k == 0 ? 0 : 3 - k) : k;
      ASSERT_EQ(c.F(f, j), ref.face_copy[3 * f + k]) << what << ": face " << f << " corner " << k;
    }
  if (!orient) return;
  // Oriented: every uncut interior edge is used once in each direction by the cut faces.
  for (int e = 0; e < t.num_edges(); ++e) {
    if (cut[e] || t.is_boundary(e)) continue;
    int forward = 0;
    for (int f : t.edge_face[e])
      for (int k = 0; k < 3; ++k)
        forward += c.orig[c.F(f, k)] == t.edge_v[e][0] && c.orig[c.F(f, (k + 1) % 3)] == t.edge_v[e][1];
    EXPECT_EQ(forward, 1) << what << ": edge " << e;
  }
}

TEST(Cut, CopiesAreTheCornerClassesAcrossUncutEdges) {
  // A sphere cut along a path and a torus cut along its cycles, oriented inputs.
  const TriMesh s = test::mesh_of(SurfaceType::Sphere, 2);
  const EdgeTopology ts(s);
  std::vector<char> target(s.num_vertices(), 0), blocked(s.num_vertices(), 0);
  target[s.num_vertices() / 2] = 1;
  std::vector<char> cut_s(ts.num_edges(), 0);
  const std::vector<int> path = shortest_path(s, ts, {0}, target, blocked);
  ASSERT_GE(path.size(), 3u);
  for (size_t i = 0; i + 1 < path.size(); ++i) cut_s[edge_between(ts, path[i], path[i + 1])] = 1;
  for (bool orient : {false, true}) expect_reference_copies(s, cut_s, orient, "sphere");
  const TriMesh tor = test::mesh_of(SurfaceType::Torus, 1);
  const EdgeTopology tt(tor);
  std::vector<char> cut_t(tt.num_edges(), 0);
  for (const auto& cyc : homology_cycles(tor, tt, 0))
    for (size_t i = 0; i < cyc.size(); ++i) cut_t[edge_between(tt, cyc[i], cyc[(i + 1) % cyc.size()])] = 1;
  for (bool orient : {false, true}) expect_reference_copies(tor, cut_t, orient, "torus");
  // Every third face reversed: the orientation walk reverses them back (relative to face 0).
  TriMesh mixed = s;
  for (int f = 1; f < mixed.num_faces(); f += 3) std::swap(mixed.F(f, 1), mixed.F(f, 2));
  expect_reference_copies(mixed, cut_s, true, "sphere with reversed faces");
  const CutMesh cm = cut_along_edges(mixed, EdgeTopology(mixed), cut_s, true);
  for (int f = 0; f < mixed.num_faces(); ++f) EXPECT_EQ(cm.flipped[f], f % 3 == 1 ? 1 : 0) << f;
  // Two fans at one vertex (two squares sharing their centre vertex 0): two copies of vertex 0.
  TriMesh bow;
  bow.V.resize(9, 3);
  bow.V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, -1, -1, 0, 0, -1, 0, 0, 0, -1;
  bow.F.resize(6, 3);
  bow.F << 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 5, 6, 0, 6, 7, 0, 7, 8;
  const EdgeTopology tb(bow);
  for (bool orient : {false, true}) expect_reference_copies(bow, std::vector<char>(tb.num_edges(), 0), orient, "bowtie");
  const CutMesh cb = cut_along_edges(bow, tb, std::vector<char>(tb.num_edges(), 0), false);
  EXPECT_EQ(std::count(cb.orig.begin(), cb.orig.end(), 0), 2);
  // A Moebius band is one-sided: orienting it throws, cutting it without orientation works.
  const TriMesh mb = test::mesh_of(SurfaceType::MobiusBand, 1);
  const EdgeTopology tm(mb);
  EXPECT_THROW(cut_along_edges(mb, tm, std::vector<char>(tm.num_edges(), 0), true), MeshError);
  expect_reference_copies(mb, std::vector<char>(tm.num_edges(), 0), false, "moebius band");
}

}  // namespace
