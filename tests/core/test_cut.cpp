// Cutting primitives (core/cut.h): shortest paths, cutting along edges, homology cycles, the
// orientation double cover and boundary loops, checked by topology and by geometry.
#include <gtest/gtest.h>
#include <cmath>
#include <set>
#include "orbifold/core/cut.h"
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

}  // namespace
