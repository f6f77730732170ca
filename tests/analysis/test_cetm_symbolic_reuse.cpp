// CETM Newton on one symbolic analysis: the Hessian's pattern is the mesh's edges at every step,
// so every factorization after the first reuses it, and the iterates are the ones a fresh
// analysis per step gives.
#include <gtest/gtest.h>
#include "orbifold/analysis/cetm.h"
#include "orbifold/embeddings/auto_marks.h"
#include "mesh_fixtures.h"

using namespace orb;
using orb::test::mesh_of;

namespace {

TEST(CetmSymbolicReuse, EveryStepAfterTheFirstReusesTheAnalysisAndTheIteratesAreUnchanged) {
  const TriMesh mesh = mesh_of(SurfaceType::Sphere, 3);
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(mesh, g);
  CetmOptions fresh;
  fresh.reuse_symbolic = false;
  const CetmResult a = cetm(mesh, g, marks), b = cetm(mesh, g, marks, fresh);
  ASSERT_EQ(a.status, MapStatus::Ok) << a.message;
  ASSERT_TRUE(a.converged);
  ASSERT_GT(a.iterations, 2);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.symbolic_reused, a.iterations - 1 + a.regularized);  // one analysis in all
  EXPECT_EQ(b.symbolic_reused, 0);
  EXPECT_EQ(a.error_history.size(), b.error_history.size());
  // Same ordering, same numeric factorization: the same iterates up to rounding.
  EXPECT_LT((a.u - b.u).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE(a.max_angle_error, 1e-10);
  EXPECT_GT(a.factor_seconds, 0.0);
  EXPECT_EQ(to_json(CetmOptions())["reuse_symbolic"], true);
}

}  // namespace
