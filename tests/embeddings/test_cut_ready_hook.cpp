// embed()'s CutReadyHook: called once, after the cut and before the weights and the solve, with
// the mesh the result refers to and a cut equal to the result's (what the 3D render's raster,
// drawn while the system is solved, relies on).
#include <gtest/gtest.h>
#include <algorithm>
#include <string>
#include <vector>
#include "orbifold/core/generators.h"
#include "orbifold/core/progress.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"

using namespace orb;

namespace {

struct Seen {
  int calls = 0;
  TriMesh mesh;
  const TriMesh* address = nullptr;
  OrbifoldCut cut;
  std::vector<std::string> stages_done;  // the stages finished when the hook ran
};

CutReadyHook recorder(Seen& s, const ProgressReporter* progress = nullptr) {
  return [&s, progress](const TriMesh& m, const OrbifoldCut& c) {
    ++s.calls;
    s.mesh = m;
    s.address = &m;
    s.cut = c;
    if (progress)
      for (const ProgressStage& st : progress->stages()) s.stages_done.push_back(st.name);
  };
}

void expect_same_cut(const OrbifoldCut& a, const OrbifoldCut& b) {
  EXPECT_EQ(a.cut.F, b.cut.F);
  EXPECT_EQ(a.cut.orig, b.cut.orig);
  EXPECT_EQ(a.role_vertex, b.role_vertex);
  EXPECT_EQ(a.mark_roles, b.mark_roles);
  EXPECT_EQ(a.tile_index, b.tile_index);
  ASSERT_EQ(a.seams.size(), b.seams.size());
  for (size_t i = 0; i < a.seams.size(); ++i) {
    EXPECT_EQ(a.seams[i].a, b.seams[i].a);
    EXPECT_EQ(a.seams[i].b, b.seams[i].b);
  }
  ASSERT_EQ(a.mirrors.size(), b.mirrors.size());
  for (size_t i = 0; i < a.mirrors.size(); ++i) EXPECT_EQ(a.mirrors[i].vertices, b.mirrors[i].vertices);
}

TEST(CutReadyHook, OnceBeforeTheWeightsWithTheInputAndTheResultsCut) {
  const TriMesh m = make_icosphere(3);
  const WallpaperGroup& g = find_group("442");
  ProgressOptions po;
  po.quiet = true;
  ProgressReporter progress(po, [](const std::string&) {});
  ProgressScope scope(&progress);
  Seen s;
  const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{}, recorder(s, &progress));
  ASSERT_EQ(s.calls, 1);
  EXPECT_EQ(s.address, &m);  // no vertex added: the caller's mesh itself
  EXPECT_EQ(r.added_vertices, 0);
  expect_same_cut(s.cut, r.cut);
  // The cut is made (its stage is the running one); the weights, the assembly and the solve are not.
  ASSERT_FALSE(s.stages_done.empty());
  EXPECT_EQ(s.stages_done.back(), "check");
  for (const std::string& later : {"weights", "assemble", "factor", "solve"})
    EXPECT_EQ(std::count(s.stages_done.begin(), s.stages_done.end(), later), 0) << later;
}

// Mirror groups split boundary chords first: the hook gets the refined mesh in the input's
// units, equal to the result's refined mesh (not the solver's normalized copy).
TEST(CutReadyHook, RefinedMeshInTheInputsUnits) {
  TriMesh m = make_annulus(24, 1);
  m.V *= 7.5;  // not the normalized scale
  const WallpaperGroup& g = find_group("**");
  Seen s;
  const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{}, recorder(s));
  ASSERT_GT(r.added_vertices, 0);
  ASSERT_EQ(s.calls, 1);
  EXPECT_NE(s.address, &m);
  EXPECT_EQ(s.mesh.F, r.refined_mesh.F);
  EXPECT_EQ(s.mesh.V, r.refined_mesh.V);  // bit for bit
  EXPECT_LT((s.mesh.V.topRows(m.num_vertices()) - m.V).cwiseAbs().maxCoeff(), 1e-12 * 7.5);
  expect_same_cut(s.cut, r.cut);
}

// The flip fall-back rebuilds the system on the same cut: the hook is not called again.
TEST(CutReadyHook, NotCalledAgainByTheFlipFallback) {
  TriMesh stretched = make_icosphere(3);
  stretched.V.col(0) *= 20.0;
  const WallpaperGroup& g = find_group("442");
  Seen s;
  const EmbedResult r = embed(stretched, g, suggest_marks(stretched, g), EmbedOptions{}, recorder(s));
  ASSERT_FALSE(r.weight_fallback.empty()) << "the case must fall back";
  EXPECT_EQ(s.calls, 1);
  expect_same_cut(s.cut, r.cut);
}

}  // namespace
