// The embedding is a map to the orbifold, independent of where the mesh was cut (paper Fig. 4).
#include <gtest/gtest.h>
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "test_support.h"

using namespace orb;

namespace {

void expect_cut_independent(const TriMesh& m, const std::string& group, WeightType w) {
  const WallpaperGroup& g = find_group(group);
  const auto marks = suggest_marks(m, g);
  EmbedOptions a, b;
  a.weights = b.weights = w;
  b.cut_seed = 12345;
  const EmbedResult ra = embed(m, g, marks, a), rb = embed(m, g, marks, b);
  // The two cuts really differ.
  int differ = 0;
  for (size_t e = 0; e < ra.cut.is_cut_edge.size(); ++e) differ += ra.cut.is_cut_edge[e] != rb.cut.is_cut_edge[e];
  ASSERT_GT(differ, 0) << "the perturbed cut is the same cut";
  ASSERT_EQ(ra.distortion.size(), rb.distortion.size());
  double worst = 0;
  for (Eigen::Index f = 0; f < ra.distortion.size(); ++f)
    worst = std::max(worst, std::abs(ra.distortion[f] - rb.distortion[f]));
  EXPECT_LT(worst, 1e-8) << group << ": per-face distortion differs between cuts by " << worst;
  test::InvariantTolerances tol;
  tol.expect_no_flips = w != WeightType::Cotan;
  test::expect_orbifold_invariants(m, g, rb, w, tol);
}

TEST(CutIndependence, SphereGroupsOnGeneratedMesh) {
  const TriMesh m = make_bumpy_blob(4, 0.3, 11);
  for (const char* g : {"442", "333", "632"})
    for (WeightType w : {WeightType::Cotan, WeightType::MeanValue}) expect_cut_independent(m, g, w);
}

TEST(CutIndependence, SphereGroupsOnRealMesh) {
  if (!test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  const TriMesh m = read_mesh(test::shared_dir() + "/meshes/my_man_maxp.off");
  for (const char* g : {"442", "333", "632"}) expect_cut_independent(m, g, WeightType::Cotan);
}

TEST(CutIndependence, DiskAndTorusGroups) {
  const TriMesh d = make_disk(14, 0.2, 0.3, 3);
  for (const char* g : {"22*", "2*22", "4*2", "3*3"}) expect_cut_independent(d, g, WeightType::Cotan);
}

}  // namespace
