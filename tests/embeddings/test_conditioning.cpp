// The conditioning estimate of an embedding (options.conditioning): the extreme eigenvalues of
// the glued system actually solved. The map does not change; the estimate follows the h^-2
// growth of a Laplacian's condition number under refinement; non-symmetric systems say why not.
#include <gtest/gtest.h>
#include "orbifold/core/generators.h"
#include "orbifold/core/subdivision.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"

using namespace orb;

namespace {

EmbedOptions with_conditioning() {
  EmbedOptions o;
  o.conditioning = true;
  return o;
}

TEST(Conditioning, EstimatedWithoutChangingTheMapAndGrowsLikeHToTheMinus2) {
  const TriMesh m = make_icosphere(2, 0.1);
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(m, g);
  const EmbedResult plain = embed(m, g, marks), r = embed(m, g, marks, with_conditioning());
  EXPECT_FALSE(plain.conditioning.computed);
  EXPECT_FALSE(plain.to_json().contains("conditioning"));
  ASSERT_TRUE(r.conditioning.computed) << r.conditioning.message;
  EXPECT_TRUE(r.conditioning.converged) << r.conditioning.message;
  EXPECT_EQ((r.uv - plain.uv).cwiseAbs().maxCoeff(), 0.0);  // the estimate runs after the solve's factor, apart from it
  EXPECT_GT(r.conditioning.lambda_min, 0.0);
  EXPECT_NEAR(r.conditioning.condition, r.conditioning.lambda_max / r.conditioning.lambda_min, 1e-9 * r.conditioning.condition);
  EXPECT_GT(r.conditioning.solves, 0);
  EXPECT_DOUBLE_EQ(r.to_json()["conditioning"]["lambda_max"].get<double>(), r.conditioning.lambda_max);
  // One 1-to-4 refinement halves h. The cotan Laplacian is about the mass matrix (~h^2) times
  // the smooth Laplacian: its smallest eigenvalue (the smoothest mode) drops about 4x, its
  // largest (cotan weights are scale-free) stays, so the condition number grows about 4x (h^-2).
  const TriMesh fine = subdivide(m, Subdivision::Midpoint).mesh;
  const EmbedResult rf = embed(fine, g, marks, with_conditioning());
  ASSERT_TRUE(rf.conditioning.converged) << rf.conditioning.message;
  EXPECT_GT(rf.conditioning.lambda_min / r.conditioning.lambda_min, 0.18);
  EXPECT_LT(rf.conditioning.lambda_min / r.conditioning.lambda_min, 0.35);
  EXPECT_GT(rf.conditioning.lambda_max / r.conditioning.lambda_max, 0.7);
  EXPECT_LT(rf.conditioning.lambda_max / r.conditioning.lambda_max, 1.4);
  const double growth = rf.conditioning.condition / r.conditioning.condition;
  EXPECT_GT(growth, 3.0);
  EXPECT_LT(growth, 5.0);
}

TEST(Conditioning, EveryFormOfTheGluedSystemAndMeanValueWeights) {
  // The rotation groups solve a complex system, 2222 decoupled x/y systems (one factor for both).
  for (const char* name : {"442", "2222", "333"}) {
    const WallpaperGroup& g = find_group(name);
    const TriMesh m = make_icosphere(2, 0.1);
    const EmbedResult r = embed(m, g, suggest_marks(m, g), with_conditioning());
    EXPECT_TRUE(r.conditioning.converged) << name << ": " << r.conditioning.message;
    EXPECT_GT(r.conditioning.lambda_min, 0.0) << name;
    EXPECT_GT(r.conditioning.condition, 1.0) << name;
  }
  EmbedOptions mvc = with_conditioning();
  mvc.weights = WeightType::MeanValue;
  const TriMesh m = make_icosphere(2, 0.1);
  const WallpaperGroup& g = find_group("442");
  const EmbedResult r = embed(m, g, suggest_marks(m, g), mvc);
  EXPECT_FALSE(r.conditioning.computed);
  EXPECT_NE(r.conditioning.message.find("not symmetric"), std::string::npos) << r.conditioning.message;
  EXPECT_TRUE(r.to_json().contains("conditioning"));
}

}  // namespace
