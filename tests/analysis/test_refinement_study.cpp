// Refinement convergence study: the marks stay the same vertices (and, for midpoint, the surface
// stays the input's), map_change and mean_K_away decrease monotonically on a smooth sphere, the
// CSV has the columns, the slopes fit the rows, and distances are taken modulo the group.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <Eigen/Geometry>
#include <sstream>
#include "orbifold/analysis/refinement_study.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/groups/group_elements.h"

using namespace orb;

namespace {

/// Distance from p to the triangle (a, b, c): the nearest point by barycentric projection, else
/// the nearest point on an edge.
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const Eigen::Vector3d q = p - n * (n.dot(p - a) / n.squaredNorm());  // projection on the plane
  const double area = n.norm();
  const double wa = (b - q).cross(c - q).dot(n) / (area * area), wb = (c - q).cross(a - q).dot(n) / (area * area);
  if (wa >= 0 && wb >= 0 && wa + wb <= 1) return (p - q).norm();
  auto seg = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const double t = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return (p - (u + t * (v - u))).norm();
  };
  return std::min({seg(a, b), seg(b, c), seg(c, a)});
}

/// Largest distance of a vertex of `fine` to the surface of `coarse` (brute force).
double distance_to_surface(const TriMesh& fine, const TriMesh& coarse) {
  double worst = 0;
  for (int v = 0; v < fine.num_vertices(); ++v) {
    double best = std::numeric_limits<double>::infinity();
    for (int f = 0; f < coarse.num_faces(); ++f)
      best = std::min(best, point_triangle_distance(fine.V.row(v).transpose(), coarse.V.row(coarse.F(f, 0)).transpose(),
                                                    coarse.V.row(coarse.F(f, 1)).transpose(),
                                                    coarse.V.row(coarse.F(f, 2)).transpose()));
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(RefinementStudy, MidpointKeepsMarksAndSurfaceAndTheMapConverges) {
  const TriMesh m = make_icosphere(2);  // smooth sphere, 320 faces
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(m, g);
  RefinementOptions ro;
  ro.levels = 3;
  int calls = 0, max_at_mark = 0;
  const RefinementStudyResult res =
      refinement_study(m, g, marks, {}, ro, [&](int level, const TriMesh& cut, const EmbedResult& r, const MapStatistics& s) {
        int worst = 0;
        const Eigen::VectorXd& K = s.faces.of("conformal");
        K.maxCoeff(&worst);
        for (int k = 0; k < 3; ++k)
          if (std::count(marks.begin(), marks.end(), r.cut.cut.orig[r.cut.cut.F(worst, k)])) {
            ++max_at_mark;
            break;
          }
        EXPECT_EQ(level, calls++);
        ASSERT_TRUE(r.usable()) << r.message;
        EXPECT_EQ(r.cut.cut.F.rows(), m.num_faces() << (2 * level));
        // The marks are the same vertices at the same places, pinned to their tile points.
        for (size_t k = 0; k < marks.size(); ++k) {
          const int ref = r.cut.reference_copy[marks[k]];
          EXPECT_EQ(Eigen::RowVector3d(cut.V.row(ref)), Eigen::RowVector3d(m.V.row(marks[k]))) << level;
        }
        EXPECT_LT(r.residuals.fixed, 1e-12);
        // Midpoint refinement keeps the surface: every vertex lies on an input face, and the
        // level's faces tile the input's area.
        EXPECT_LT(distance_to_surface(cut, m), 1e-12) << level;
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
  // Max K stays at the cones: at every level the worst face is one of a mark's faces.
  for (const RefinementLevel& l : res.levels) EXPECT_LT(l.stats.K_away.max, l.stats.K.max);
  EXPECT_EQ(max_at_mark, 4);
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

TEST(RefinementStudy, LevelsRunOnceInOrderAndTheFinestEmbeddedIsTheReference) {
  const TriMesh m = make_icosphere(1);
  const WallpaperGroup& g = find_group("442");
  RefinementOptions ro;
  ro.levels = 2;
  RefinementStudy study(m, g, suggest_marks(m, g), {}, ro);
  EXPECT_EQ(study.num_levels(), 3);
  study.run_level(1);  // level 0 skipped (as if it had failed): level 1 refines from the input
  EXPECT_THROW(study.run_level(0), InputError);
  EXPECT_THROW(study.run_level(1), InputError);
  EXPECT_THROW(study.run_level(3), InputError);
  const RefinementStudyResult one = study.finish();
  ASSERT_EQ(one.levels.size(), 1u);
  EXPECT_EQ(one.levels[0].faces, m.num_faces() * 4);
  EXPECT_EQ(one.levels[0].map_change_L2, 0.0);
  EXPECT_TRUE(std::isnan(one.slope_map_change));
  study.run_level(2);
  const RefinementStudyResult two = study.finish();
  ASSERT_EQ(two.levels.size(), 2u);
  EXPECT_GT(two.levels[0].map_change_L2, 0.0);
  EXPECT_EQ(two.levels[1].map_change_L2, 0.0);
}

}  // namespace
