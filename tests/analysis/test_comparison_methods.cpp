// The comparison method table: every method maps the orbifold run's cut disk; fixed-square puts
// the tile's corners on the square's corners and distorts more than the orbifold map (Fig 8);
// the affine-fix method lowers the LSCM energy of an unfixed type (iv) map (Fig 11).
#include <gtest/gtest.h>
#include <set>
#include "orbifold/analysis/affine_fix.h"
#include "orbifold/analysis/comparison_methods.h"
#include "orbifold/analysis/map_statistics.h"
#include "orbifold/analysis/method_comparison.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "test_helpers.h"

using namespace orb;

namespace {

struct MethodRun {
  TriMesh mesh;
  const WallpaperGroup* g;
  std::vector<int> marks;
  EmbedOptions opt;
  EmbedResult orb;
  TriMesh cut;
};

MethodRun run_on(const TriMesh& m, const std::string& group, EmbedOptions opt = {}) {
  MethodRun r{m, &find_group(group), {}, opt, {}, {}};
  r.marks = suggest_marks(r.mesh, *r.g);
  r.orb = embed(r.mesh, *r.g, r.marks, r.opt);
  r.cut = cut_disk_mesh(r.mesh, r.orb);
  return r;
}

TEST(ComparisonMethods, TableNamesAreUniqueAndFound) {
  std::set<std::string> names;
  for (const auto& m : comparison_methods()) {
    EXPECT_TRUE(names.insert(m.name).second) << m.name;
    EXPECT_EQ(&find_comparison_method(m.name), &m);
    EXPECT_FALSE(m.description.empty());
    EXPECT_TRUE(static_cast<bool>(m.run));
  }
  const std::string msg = test::message_of<InputError>([] { find_comparison_method("lscm"); });
  EXPECT_NE(msg.find("orbifold, fixed-square, fixed-circle"), std::string::npos) << msg;
  // The default list (kind, verb, Python) is Fig 8's three methods of the table, each once.
  EXPECT_EQ(default_comparison_methods(), (std::vector<std::string>{"orbifold", "fixed-square", "fixed-circle"}));
  for (const std::string& d : default_comparison_methods()) EXPECT_EQ(find_comparison_method(d).name, d);
}

TEST(ComparisonMethods, FixedSquarePutsTheTileCornersOnTheSquareCornersAndDistortsMoreThanOrbifold) {
  for (std::uint64_t seed : {1, 2}) {
    const MethodRun r = run_on(make_bumpy_blob(3, 0.3, seed), "442");
    ASSERT_TRUE(r.orb.usable()) << r.orb.message;
    const MethodInput in{r.mesh, *r.g, r.marks, r.opt, r.orb, r.cut};
    const MethodResult sq_run = find_comparison_method("fixed-square").run(in);
    const ParameterizationResult& sq = *sq_run;
    ASSERT_TRUE(sq.usable()) << sq.message;
    ASSERT_EQ(sq.uv.rows(), r.cut.num_vertices());
    // 442's tile: c1, c3, c2, c3 (the order-2 cone twice on the cut disk) on the square's corners.
    const std::vector<int> corners = tile_corner_vertices(r.orb);
    ASSERT_EQ(corners.size(), 4u);
    const Eigen::Vector2d sq_corner[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
      EXPECT_LT((Eigen::Vector2d(sq.uv.row(corners[k])) - sq_corner[k]).norm(), 1e-14) << k;
      // The corner vertices are copies of the marks: c1 = mark 0, c2 = mark 1, c3 = mark 2.
      EXPECT_EQ(r.orb.cut.cut.orig[corners[k]], r.marks[k == 0 ? 0 : k == 2 ? 1 : 2]) << k;
    }
    // Every boundary vertex of the cut disk on the square.
    for (int c : r.orb.cut.cut.boundary_loops.front())
      EXPECT_NEAR(Eigen::Vector2d(sq.uv.row(c)).cwiseAbs().maxCoeff(), 1.0, 1e-14);
    // Same faces measured (the cut disk's), and the fixed boundary distorts more (Fig 8).
    const MapStatistics so = map_statistics(r.cut.V, r.cut.F, r.orb), ss = map_statistics(r.cut.V, r.cut.F, sq);
    EXPECT_GT(ss.K.weighted_mean, so.K.weighted_mean + 0.1) << "seed " << seed;
    EXPECT_GT(ss.K.p95, so.K.p95);
    const MethodResult ci_run = find_comparison_method("fixed-circle").run(in);
    const ParameterizationResult& ci = *ci_run;
    ASSERT_TRUE(ci.usable()) << ci.message;
    for (int c : r.orb.cut.cut.boundary_loops.front()) EXPECT_NEAR(Eigen::Vector2d(ci.uv.row(c)).norm(), 1.0, 1e-14);
    EXPECT_GT(map_statistics(r.cut.V, r.cut.F, ci).K.weighted_mean, so.K.weighted_mean);
  }
}

TEST(ComparisonMethods, OrbifoldMethodIsTheOrbifoldResult) {
  const MethodRun r = run_on(make_bumpy_blob(2, 0.3, 4), "333");
  const MethodInput in{r.mesh, *r.g, r.marks, r.opt, r.orb, r.cut};
  const MethodResult o_run = find_comparison_method("orbifold").run(in);
  const ParameterizationResult& o = *o_run;
  EXPECT_EQ(o.method, "orbifold-tutte");
  EXPECT_EQ((o.uv - r.orb.uv).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(o.uv_faces, r.cut.F);
}

// comparison_setup / run_compared_method (what the compare kind and orbifold.compare run): the
// setup is the orbifold run on its cut disk with the faces away from the marks; a method's
// statistics are those of its own map over the setup's faces and mask.
TEST(MethodComparison, SetupAndMethodsMeasureTheirOwnMapsOnTheCutDisk) {
  const TriMesh m = make_bumpy_blob(3, 0.3, 2);
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(m, g);
  EmbedOptions o;
  o.weights = WeightType::MeanValue;
  const ComparisonSetup s = comparison_setup(m, g, marks, o, 0.1);
  ASSERT_TRUE(s.orbifold.usable()) << s.orbifold.message;
  EXPECT_EQ(s.cut.F, s.orbifold.cut.cut.F);
  ASSERT_EQ(s.away.size(), static_cast<size_t>(m.num_faces()));
  double diag = (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
  EXPECT_NEAR(s.away_radius, 0.1 * diag, 1e-12 * diag);
  int away = 0, near_mark = 0;
  for (int f = 0; f < m.num_faces(); ++f) {
    away += s.away[static_cast<size_t>(f)];
    for (int k = 0; k < 3; ++k)
      for (int v : marks)
        if (m.F(f, k) == v) near_mark += s.away[static_cast<size_t>(f)];
  }
  EXPECT_GT(away, 0);
  EXPECT_LT(away, m.num_faces());
  EXPECT_EQ(near_mark, 0) << "a face at a mark is not away from it";
  const ComparedMethod orb = run_compared_method("orbifold", m, g, marks, o, s);
  EXPECT_EQ(orb.result.get(), &s.orbifold);  // the orbifold row is the setup's run itself, not a copy
  EXPECT_NEAR(orb.stats.K.weighted_mean, s.orbifold.distortion_mean, 1e-12 * s.orbifold.distortion_mean);
  EXPECT_GE(orb.seconds, s.orbifold_seconds);
  EXPECT_EQ(orb.stats.K_away.count, away);
  const ComparedMethod sq = run_compared_method("fixed-square", m, g, marks, o, s);
  EXPECT_EQ(sq.outline.size(), 4u);
  EXPECT_DOUBLE_EQ(sq.stats.K.weighted_mean, map_statistics(s.cut.V, s.cut.F, *sq.result).K.weighted_mean);
  EXPECT_GT(sq.stats.K.weighted_mean, orb.stats.K.weighted_mean);
  EXPECT_THROW(run_compared_method("fixed-hexagon", m, g, marks, o, s), InputError);
  EXPECT_THROW(comparison_setup(m, g, marks, o, -0.5), InputError);
}

TEST(AffineFix, LowersTheLscmEnergyOfAnUnfixedType4MapToItsMinimum) {
  EmbedOptions opt;
  opt.shape_fix = false;
  opt.tile_shape << 1.0, 0.7, 0.0, 1.6;  // a deliberately bad parallelogram
  const MethodRun r = run_on(make_bumpy_blob(3, 0.3, 2), "2222", opt);
  ASSERT_TRUE(r.orb.usable()) << r.orb.message;
  const AffineFixResult fix = lscm_affine_fix(r.cut.V, r.cut.F, r.orb.uv, r.orb.uv_faces);
  EXPECT_NEAR(fix.L.determinant(), 1.0, 1e-12);
  EXPECT_EQ(fix.L(1, 0), 0.0);
  EXPECT_LT(fix.lscm_after, 0.5 * fix.lscm_before);
  EXPECT_LT((fix.uv - r.orb.uv * fix.L.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  // The energy, recomputed from the definition sum_f A_f LSCM(M J_f) / |vec M|^2 (the quotient
  // the 4x4 eigenproblem minimizes), at L and at nearby maps: L is a minimum.
  const auto energy = [&](const Eigen::Matrix2d& M) {
    const RowMat2d uv = r.orb.uv * M.transpose();
    const FaceMeasures fm = face_measures(r.cut.V, r.cut.F, uv, r.orb.uv_faces);
    return fm.of("lscm").dot(fm.area3d) / (fm.area3d.sum() * M.squaredNorm());
  };
  const double at = energy(fix.L);
  for (double e : {-0.02, 0.02})
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix2d D = Eigen::Matrix2d::Identity();
      if (k == 0) D << 1 + e, 0, 0, 1;
      if (k == 1) D << 1, e, 0, 1;
      if (k == 2) D << 1, 0, e, 1;
      EXPECT_GT(energy(D * fix.L), at) << k << " " << e;
    }
  // K before / after: the mean moves towards 1 (Fig 11).
  EXPECT_LT(measure_stats(fix.after.of("conformal"), fix.after.area3d).weighted_mean,
            measure_stats(fix.before.of("conformal"), fix.before.area3d).weighted_mean);
  // The method of the table applies the same map.
  const MethodInput in{r.mesh, *r.g, r.marks, r.opt, r.orb, r.cut};
  const MethodResult m_run = find_comparison_method("orbifold-affine-fix").run(in);
  const ParameterizationResult& m = *m_run;
  EXPECT_LT((m.uv - fix.uv).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_NEAR(m.distortion_mean, measure_stats(fix.after.of("conformal"), fix.after.area3d).weighted_mean, 1e-12);
}

}  // namespace
