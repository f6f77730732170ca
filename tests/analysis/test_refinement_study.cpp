// Refinement convergence study: the marks stay the same vertices (and, for midpoint, the surface
// stays the input's), map_change and mean_K_away decrease monotonically on a smooth sphere, the
// CSV has the columns, the slopes fit the rows, and distances are taken modulo the group.
#include <gtest/gtest.h>
#include <cmath>
#include <Eigen/Geometry>
#include <sstream>
#include "orbifold/analysis/refinement_study.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/groups/group_elements.h"

using namespace orb;

namespace {

TEST(RefinementStudy, MidpointKeepsMarksAndSurfaceAndTheMapConverges) {
  const TriMesh m = make_icosphere(2);  // smooth sphere, 320 faces
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(m, g);
  RefinementOptions ro;
  ro.levels = 3;
  std::vector<TriMesh> cuts;
  int calls = 0;
  const RefinementStudyResult res =
      refinement_study(m, g, marks, {}, ro, [&](int level, const TriMesh& cut, const EmbedResult& r, const MapStatistics&) {
        EXPECT_EQ(level, calls++);
        ASSERT_TRUE(r.usable()) << r.message;
        EXPECT_EQ(r.cut.cut.F.rows(), m.num_faces() << (2 * level));
        // The marks are the same vertices at the same places, pinned to their tile points.
        for (size_t k = 0; k < marks.size(); ++k) {
          const int ref = r.cut.reference_copy[marks[k]];
          EXPECT_EQ(Eigen::RowVector3d(cut.V.row(ref)), Eigen::RowVector3d(m.V.row(marks[k]))) << level;
        }
        EXPECT_LT(r.residuals.fixed, 1e-12);
        // Midpoint refinement keeps the surface: every vertex lies in the plane of an input face
        // whose area the level's faces tile (total area equal).
        double a0 = 0, a1 = 0;
        for (int f = 0; f < m.num_faces(); ++f)
          a0 += 0.5 * (m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0))).cross(m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0))).norm();
        for (int f = 0; f < cut.num_faces(); ++f)
          a1 += 0.5 * (cut.V.row(cut.F(f, 1)) - cut.V.row(cut.F(f, 0))).cross(cut.V.row(cut.F(f, 2)) - cut.V.row(cut.F(f, 0))).norm();
        EXPECT_NEAR(a1, a0, 1e-12 * a0) << level;
      });
  EXPECT_EQ(calls, 4);
  ASSERT_EQ(res.levels.size(), 4u);
  for (size_t i = 1; i < res.levels.size(); ++i) {
    const RefinementLevel &a = res.levels[i - 1], &b = res.levels[i];
    EXPECT_NEAR(b.h, a.h / 2, 1e-12 * a.h);  // midpoint halves every edge
    EXPECT_LT(b.stats.K_away.weighted_mean, a.stats.K_away.weighted_mean) << i;
    EXPECT_GT(b.stats.K_away.count, 0);
    if (i + 1 < res.levels.size()) EXPECT_LT(b.map_change_L2, a.map_change_L2) << i;
  }
  EXPECT_EQ(res.levels.back().map_change_L2, 0.0);
  EXPECT_GT(res.levels.front().map_change_L2, 0.0);
  // Max K stays at the cones: the worst face touches a mark's 1-ring at every level (not "away").
  for (const RefinementLevel& l : res.levels) EXPECT_LT(l.stats.K_away.max, l.stats.K.max);
  EXPECT_GT(res.slope_map_change, 0.5);  // the map converges at least like h^0.5
  const std::string csv = res.levels_csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "level,vertices,faces,h,mean_K,median_K,p95_K,max_K,mean_K_away,map_change_L2,map_change_Linf,seconds");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_TRUE(res.to_json()["slopes"]["map_change_L2"].is_number());
}

TEST(RefinementStudy, LoopSmoothsAndKeepsTheMarks) {
  const TriMesh m = make_icosphere(1, 0.0);
  const WallpaperGroup& g = find_group("333");
  const std::vector<int> marks = suggest_marks(m, g);
  RefinementOptions ro;
  ro.levels = 2;
  ro.subdivision = Subdivision::Loop;
  const RefinementStudyResult res = refinement_study(m, g, marks, {}, ro);
  ASSERT_EQ(res.levels.size(), 3u);
  for (const auto& l : res.levels) EXPECT_EQ(l.status, "ok");
  EXPECT_LT(res.levels[1].map_change_L2, res.levels[0].map_change_L2 + 1e-15);
  EXPECT_LT(res.levels[2].stats.K_away.weighted_mean, res.levels[0].stats.K_away.weighted_mean);
}

TEST(RefinementStudy, DistanceIsTakenModuloTheGroup) {
  const Tile& t = find_group("442").tiles.front();
  const std::vector<Isometry> el = group_elements_near(t, 3.0);
  const Eigen::Vector2d p(0.3, 0.2);
  for (const Isometry& h : el) EXPECT_LT(distance_modulo(h(p), p, el), 1e-14);  // every image is at distance 0
  EXPECT_NEAR(distance_modulo(p + Eigen::Vector2d(0.01, 0), p, el), 0.01, 1e-14);
  RefinementOptions ro;
  ro.levels = 0;
  EXPECT_THROW(refinement_study(make_icosphere(1), find_group("442"), {0, 1, 2}, {}, ro), InputError);
}

}  // namespace
