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
  ASSERT_GT(differ, 0) << group << ": the perturbed cut is the same cut";
  ASSERT_EQ(ra.distortion.size(), rb.distortion.size());
  double worst = 0;
  for (Eigen::Index f = 0; f < ra.distortion.size(); ++f)
    worst = std::max(worst, std::abs(ra.distortion[f] - rb.distortion[f]));
  EXPECT_LT(worst, 1e-8) << group << ": per-face distortion differs between cuts by " << worst;
  test::InvariantTolerances tol;
  tol.expect_no_flips = w != WeightType::Cotan;
  test::expect_orbifold_invariants(m, g, rb, w, tol);
}

// Groups whose cut has a path or loops: a new seed moves the cut (a cut along the mirrors alone,
// as for *442, has nothing to move).
std::vector<const WallpaperGroup*> groups_with_a_movable_cut(SurfaceType t) {
  std::vector<const WallpaperGroup*> v;
  for (const WallpaperGroup& g : builtin_groups())
    if (g.topology == t && (g.cut.path.size() >= 2 || g.cut.loops > 0)) v.push_back(&g);
  return v;
}

TEST(CutIndependence, SphereGroupsOnGeneratedMesh) {
  const TriMesh m = make_bumpy_blob(4, 0.3, 11);
  const auto groups = groups_with_a_movable_cut(SurfaceType::Sphere);
  ASSERT_FALSE(groups.empty());
  for (const WallpaperGroup* g : groups)
    for (WeightType w : {WeightType::Cotan, WeightType::MeanValue}) expect_cut_independent(m, g->conway, w);
}

TEST(CutIndependence, SphereGroupsOnRealMesh) {
  if (!test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  const TriMesh m = read_mesh(test::shared_dir() + "/meshes/my_man_maxp.off");
  for (const WallpaperGroup* g : groups_with_a_movable_cut(SurfaceType::Sphere))
    expect_cut_independent(m, g->conway, WeightType::Cotan);
}

TEST(CutIndependence, DiskGroups) {
  const TriMesh d = make_disk(14, 0.2, 0.3, 3);
  const auto groups = groups_with_a_movable_cut(SurfaceType::Disk);
  ASSERT_FALSE(groups.empty());
  for (const WallpaperGroup* g : groups) expect_cut_independent(d, g->conway, WeightType::Cotan);
}

}  // namespace
