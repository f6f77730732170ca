// Boundary-chord splitting (core/refine.h): one midpoint per chord, nothing else moves, the
// surface (area vector, topology) is unchanged and no chord is left.
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include "orbifold/core/refine.h"
#include "orbifold/core/report.h"
#include "mesh_fixtures.h"

using namespace orb;

namespace {

Eigen::Vector3d area_vector(const TriMesh& m) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d p = m.V.row(m.F(f, 0)), q = m.V.row(m.F(f, 1)), r = m.V.row(m.F(f, 2));
    a += 0.5 * (q - p).cross(r - p);
  }
  return a;
}

TEST(Refine, EveryChordGetsItsMidpointAndNothingElseChanges) {
  for (const TriMesh& m0 : {test::disk_with_chords(2), make_annulus(16, 1), make_moebius(20, 1)}) {
    const int chords = test::count_boundary_chords(m0);
    ASSERT_GT(chords, 0);
    TriMesh m = m0;
    const int added = split_boundary_chords(m);
    EXPECT_EQ(added, chords);
    EXPECT_EQ(m.num_vertices(), m0.num_vertices() + added);
    EXPECT_EQ(m.num_faces(), m0.num_faces() + 2 * added);  // each chord has two faces, each split in two
    EXPECT_EQ(test::count_boundary_chords(m), 0);
    // Old vertices keep their positions; each new one is the midpoint of one old chord.
    EXPECT_EQ(m.V.topRows(m0.num_vertices()), m0.V);
    const EdgeTopology t0(m0);
    std::vector<char> onb(m0.num_vertices(), 0);
    for (int e = 0; e < t0.num_edges(); ++e)
      if (t0.is_boundary(e)) onb[t0.edge_v[e][0]] = onb[t0.edge_v[e][1]] = 1;
    std::vector<char> hit(t0.num_edges(), 0);
    for (int v = m0.num_vertices(); v < m.num_vertices(); ++v) {
      int found = -1;
      for (int e = 0; e < t0.num_edges() && found < 0; ++e) {
        const int a = t0.edge_v[e][0], b = t0.edge_v[e][1];
        if (!t0.is_boundary(e) && onb[a] && onb[b] && !hit[e] &&
            (m.V.row(v) - 0.5 * (m0.V.row(a) + m0.V.row(b))).norm() < 1e-15)
          found = e;
      }
      ASSERT_GE(found, 0) << "vertex " << v << " is no chord's midpoint";
      hit[found] = 1;
    }
    // Same oriented surface: area vector (orientation) and topology.
    EXPECT_LT((area_vector(m) - area_vector(m0)).norm(), 1e-12);
    const MeshReport a = make_report(m0), b = make_report(m);
    EXPECT_EQ(b.surface, a.surface);
    EXPECT_EQ(b.euler_characteristic, a.euler_characteristic);
    EXPECT_EQ(b.boundary_loops, a.boundary_loops);
    EXPECT_EQ(b.oriented, a.oriented);
    EXPECT_TRUE(b.clean()) << b.text();
  }
}

TEST(Refine, AMeshWithoutChordsIsLeftAlone) {
  TriMesh m = test::mesh_of(SurfaceType::Disk, 4);
  ASSERT_EQ(test::count_boundary_chords(m), 0);
  const TriMesh before = m;
  EXPECT_EQ(split_boundary_chords(m), 0);
  EXPECT_EQ(m.V, before.V);
  EXPECT_EQ(m.F, before.F);
}

}  // namespace
