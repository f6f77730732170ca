// Point location modulo the group against brute force over every element and face.
#include <gtest/gtest.h>
#include <random>
#include "orbifold/analysis/point_location.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/groups/group_elements.h"
#include "../test_support.h"

using namespace orb;

namespace {

bool inside(const RowMat2d& uv, const RowMat3i& F, int f, const Eigen::Vector2d& q, double tol) {
  const Eigen::Vector2d a = uv.row(F(f, 0)), b = uv.row(F(f, 1)), c = uv.row(F(f, 2));
  auto cr = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d = cr(b - a, c - a);
  const double l1 = cr(q - a, c - a) / d, l2 = cr(b - a, q - a) / d;
  return l1 >= -tol && l2 >= -tol && 1 - l1 - l2 >= -tol;
}

TEST(PointLocation, MatchesBruteForceOnAnEmbeddingForSeveralGroups) {
  for (const char* name : {"442", "o", "*442", "2222"}) {
    const WallpaperGroup& g = find_group(name);
    const TriMesh m = test::mesh_of(g.topology, 2);
    const EmbedResult r = embed(m, g, suggest_marks(m, g));
    ASSERT_TRUE(r.usable()) << name;
    const double radius = 2.0 * std::sqrt(r.tile.area());
    const GroupPointLocator loc = group_point_locator(r.uv, r.cut.cut.F, r.tile, radius);
    const std::vector<Isometry> E = group_elements_near(r.tile, radius);
    ASSERT_EQ(loc.elements().size(), E.size());
    Eigen::Vector2d cen = Eigen::Vector2d::Zero();
    for (const auto& v : r.tile.vertices) cen += v.pos / static_cast<double>(r.tile.vertices.size());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> U(-1, 1);
    int found = 0;
    for (int i = 0; i < 300; ++i) {
      const Eigen::Vector2d p = cen + 0.8 * radius * Eigen::Vector2d(U(rng), U(rng));
      const PlaneLocation l = loc.locate(p);
      // Brute force: the first element (same order) with a face containing g^-1(p).
      int bf_e = -1, bf_f = -1;
      for (size_t k = 0; k < E.size() && bf_e < 0; ++k) {
        const Eigen::Vector2d q = E[k].inverse()(p);
        for (int f = 0; f < r.cut.cut.F.rows(); ++f)
          if (inside(r.uv, r.cut.cut.F, f, q, 1e-12)) { bf_e = static_cast<int>(k); bf_f = f; break; }
      }
      ASSERT_EQ(l.found, bf_e >= 0) << name << " point " << p.transpose();
      if (!l.found) continue;
      ++found;
      EXPECT_EQ(l.element, bf_e) << name;
      // Either the same face or another face containing the point (on a shared edge).
      if (l.face != bf_f) EXPECT_TRUE(inside(r.uv, r.cut.cut.F, l.face, E[l.element].inverse()(p), 1e-12));
      // Barycentric coordinates reproduce the point.
      const Eigen::Vector2d back = l.barycentric[0] * Eigen::Vector2d(r.uv.row(r.cut.cut.F(l.face, 0))) +
                                   l.barycentric[1] * Eigen::Vector2d(r.uv.row(r.cut.cut.F(l.face, 1))) +
                                   l.barycentric[2] * Eigen::Vector2d(r.uv.row(r.cut.cut.F(l.face, 2)));
      EXPECT_LT((l.g(back) - p).norm(), 1e-9);
      EXPECT_NEAR(l.barycentric.sum(), 1.0, 1e-12);
    }
    // The images tile the plane: every point near the tile is found.
    EXPECT_EQ(found, 300) << name;
  }
}

TEST(PointLocation, OutsideEveryImageAndBadInput) {
  RowMat2d uv(3, 2);
  uv << 0, 0, 1, 0, 0, 1;
  RowMat3i F(1, 3);
  F << 0, 1, 2;
  const GroupPointLocator loc(uv, F, {Isometry::identity(), Isometry::translation({5, 0})});
  EXPECT_FALSE(loc.locate({2, 2}).found);
  const PlaneLocation l = loc.locate({5.2, 0.2});
  ASSERT_TRUE(l.found);
  EXPECT_EQ(l.element, 1);
  EXPECT_EQ(l.face, 0);
  EXPECT_NEAR(l.barycentric[1], 0.2, 1e-12);
  EXPECT_THROW(GroupPointLocator(uv, F, {}), InputError);
  RowMat3i bad(1, 3);
  bad << 0, 1, 3;
  EXPECT_THROW(GroupPointLocator(uv, bad, {Isometry::identity()}), InputError);
}

}  // namespace
