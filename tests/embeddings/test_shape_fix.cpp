// The type (iv) shape fix: its face weights (area, as the paper; uniform, as the authors' code)
// and the LSCM energy reported whether or not a fix is applied.
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include "orbifold/core/distortion.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/measure.h"
#include "orbifold/embeddings/shape_fix.h"
#include "test_support.h"

using namespace orb;

namespace {

TEST(ShapeFixWeights, EveryValueHasOneNameThatReadsBack) {
  for (ShapeFixWeights w : all_shape_fix_weights())
    EXPECT_EQ(shape_fix_weights_from_string(to_string(w)), w);
  EXPECT_EQ(all_shape_fix_weights().size(), 2u);
  const std::string m = test::message_of<InputError>([] { shape_fix_weights_from_string("volume"); });
  EXPECT_NE(m.find("volume"), std::string::npos) << m;
  EXPECT_NE(m.find("uniform"), std::string::npos) << m;
}

// The fix with weights w is the minimizer of the w-weighted LSCM energy over unit-norm linear maps
// (the 4x4 eigenproblem; the diagonal one for one-modulus groups), computed here from the
// energy's own definition on the unfixed map; the other weighting's minimizer is different (the
// generated torus has faces of very different areas), so the option really changes the map.
double lscm_of(const Eigen::Matrix2d& A) { return std::pow(A(0, 0) - A(1, 1), 2) + std::pow(A(0, 1) + A(1, 0), 2); }

TEST(ShapeFixWeights, TheFixMinimizesTheEnergyOfItsOwnWeights) {
  for (const char* name : {"o", "**", "*2222"}) {
    const WallpaperGroup& g = find_group(name);
    const TriMesh m = test::mesh_of(g.topology, 3);
    const bool affine = g.shape_fix == ShapeFix::Affine;
    for (ShapeFixWeights w : all_shape_fix_weights()) {
      EmbedOptions o;
      o.weights = WeightType::MeanValue;
      o.shape_fix_weights = w;
      const EmbedResult r = embed(m, g, suggest_marks(m, g), o);
      ASSERT_EQ(r.status, EmbedStatus::Ok) << name << ": " << r.message;
      test::expect_orbifold_invariants(m, g, r, WeightType::MeanValue);
      const Eigen::Matrix2d L = r.shape_map;
      ASSERT_GT((L - Eigen::Matrix2d::Identity()).norm(), 1e-6) << name << ": the fix did nothing";
      // The unfixed map and its per-face Jacobians.
      const RowMat2d uv0 = r.uv * L.transpose().inverse();
      const RowMat3i F3 = faces_in_mesh_ids(r.cut.cut);
      const Eigen::VectorXd area = face_areas(m.V, F3);
      auto energy_form = [&](ShapeFixWeights ww) {
        // Q(vec M) = sum_f w_f LSCM(M J_f), by polarization of the energy itself.
        auto E = [&](const Eigen::Vector4d& v) {
          Eigen::Matrix2d M;
          M << v[0], v[1], v[2], v[3];
          double e = 0;
          for (int f = 0; f < F3.rows(); ++f)
            e += (ww == ShapeFixWeights::Area ? area[f] : 1.0) *
                 lscm_of(M * face_jacobian(m.V, F3, uv0, r.cut.cut.F, f));
          return e;
        };
        Eigen::Matrix4d Q;
        for (int i = 0; i < 4; ++i)
          for (int j = 0; j < 4; ++j) {
            const Eigen::Vector4d ei = Eigen::Vector4d::Unit(i), ej = Eigen::Vector4d::Unit(j);
            Q(i, j) = 0.5 * (E(ei + ej) - E(ei) - E(ej));
          }
        if (!affine) {  // diag(s1, s2) only
          for (int i : {1, 2})
            for (int j = 0; j < 4; ++j) Q(i, j) = Q(j, i) = 0;
        }
        return Q;
      };
      auto rayleigh_gap = [&](const Eigen::Matrix4d& Q) {
        const Eigen::Vector4d l(L(0, 0), L(0, 1), L(1, 0), L(1, 1));
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(Q);
        // Smallest eigenvalue among the admissible maps (diagonal: entries 0 and 3).
        double lmin = std::numeric_limits<double>::infinity();
        for (int k = 0; k < 4; ++k) {
          const Eigen::Vector4d v = es.eigenvectors().col(k);
          if (affine || std::abs(v[1]) + std::abs(v[2]) < 1e-12) lmin = std::min(lmin, es.eigenvalues()[k]);
        }
        return l.dot(Q * l) / l.squaredNorm() / lmin - 1;
      };
      const ShapeFixWeights w2 = w == ShapeFixWeights::Area ? ShapeFixWeights::Uniform : ShapeFixWeights::Area;
      EXPECT_LT(rayleigh_gap(energy_form(w)), 1e-10) << name << " " << to_string(w);
      EXPECT_GT(rayleigh_gap(energy_form(w2)), 1e-7) << name << " " << to_string(w);
    }
  }
}

// --no-shape-fix (and groups without a fix) still report the result's energy: equal before and
// after, and equal to the energy the fix starts from when it is on (the solve is the same).
TEST(ShapeFixWeights, EnergyIsReportedWithoutAFix) {
  const TriMesh m = test::mesh_of(SurfaceType::Torus, 5);
  const WallpaperGroup& g = find_group("o");
  const auto marks = suggest_marks(m, g);
  EmbedOptions on, off;
  on.weights = off.weights = WeightType::MeanValue;
  off.shape_fix = false;
  const EmbedResult a = embed(m, g, marks, on), b = embed(m, g, marks, off);
  EXPECT_GT(b.lscm_before, 0);
  EXPECT_DOUBLE_EQ(b.lscm_before, b.lscm_after);
  EXPECT_NEAR(b.lscm_before, a.lscm_before, 1e-9 * a.lscm_before);
  EXPECT_LT(a.lscm_after, a.lscm_before);
  EXPECT_TRUE(b.shape_map.isApprox(Eigen::Matrix2d::Identity()));

  const TriMesh s = test::mesh_of(SurfaceType::Sphere, 2);
  const WallpaperGroup& g442 = find_group("442");
  const EmbedResult c = embed(s, g442, suggest_marks(s, g442));
  EXPECT_GT(c.lscm_after, 0);
  EXPECT_DOUBLE_EQ(c.lscm_before, c.lscm_after);
}

// shape_fix.applied says whether the fix ran on this result: true for solve() with the fix on and
// a group that has one (the map is then not the identity), false for a re-solve with a given
// shape (solve_with_shape never fixes: the result's map is the D asked for), with the fix off,
// and for groups without one; summary.json's shape_fix.applied is the same flag.
TEST(ShapeFixApplied, IsTrueOnlyWhenTheFixRan) {
  const TriMesh m = test::mesh_of(SurfaceType::Torus, 4);
  const WallpaperGroup& g = find_group("o");
  const auto marks = suggest_marks(m, g);
  EmbedOptions o;
  o.weights = WeightType::MeanValue;
  OrbifoldSolver s(m, g, marks, o);
  const EmbedResult fixed = s.solve();
  ASSERT_TRUE(fixed.usable()) << fixed.message;
  EXPECT_TRUE(fixed.shape_fix_applied);
  EXPECT_GT((fixed.shape_map - Eigen::Matrix2d::Identity()).norm(), 1e-6) << "the fix should change the map here";
  EXPECT_TRUE(fixed.to_json()["shape_fix"]["applied"].get<bool>());

  Eigen::Matrix2d D;
  D << 1.5, 0.25, 0, 0.8;
  const EmbedResult given = s.solve_with_shape(D);
  ASSERT_TRUE(given.usable()) << given.message;
  EXPECT_TRUE(given.shape_map.isApprox(D, 1e-12)) << "a re-solve with a given shape keeps that shape";
  EXPECT_DOUBLE_EQ(given.lscm_before, given.lscm_after);
  EXPECT_FALSE(given.shape_fix_applied);
  EXPECT_FALSE(given.to_json()["shape_fix"]["applied"].get<bool>());

  EmbedOptions off = o;
  off.shape_fix = false;
  EXPECT_FALSE(embed(m, g, marks, off).shape_fix_applied);
  const TriMesh sphere = test::mesh_of(SurfaceType::Sphere, 2);
  const WallpaperGroup& g442 = find_group("442");
  EXPECT_FALSE(embed(sphere, g442, suggest_marks(sphere, g442)).shape_fix_applied);
}

}  // namespace
