// Boundary chords (interior edges joining two boundary vertices) and the weights of the faces
// the splitter adds: one-ring-wide annuli and Moebius bands have a chord on every face.
#include <gtest/gtest.h>
#include "orbifold/core/generators.h"
#include "orbifold/core/refine.h"
#include "orbifold/core/report.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "test_support.h"

using namespace orb;

namespace {

using test::count_boundary_chords;

TEST(BoundaryChords, SplitterRemovesEveryChordAndKeepsTopology) {
  for (TriMesh m : {make_annulus(24, 1), make_moebius(30, 1)}) {
    const MeshReport before = make_report(m);
    ASSERT_GT(count_boundary_chords(m), 0);
    const int nv = m.num_vertices();
    const int added = split_boundary_chords(m);
    EXPECT_EQ(m.num_vertices(), nv + added);
    EXPECT_GT(added, 0);
    EXPECT_EQ(count_boundary_chords(m), 0);
    const MeshReport after = make_report(m);
    EXPECT_EQ(after.surface, before.surface);
    EXPECT_EQ(after.euler_characteristic, before.euler_characteristic);
  }
}

// Mean-value weights are symmetrized for the groups with pinned translations; the faces added
// by the chord splitter must be symmetrized too (they were not: '**' on this annulus failed
// with "not positive definite", '*x' on the Moebius band likewise).
TEST(BoundaryChords, MeanValueWeightsOnSplitMeshesEmbedWithoutFlips) {
  struct Case { const char* group; TriMesh mesh; };
  for (const Case& c : {Case{"**", make_annulus(24, 1)}, Case{"*x", make_moebius(30, 1)}}) {
    const WallpaperGroup& g = find_group(c.group);
    EmbedOptions o;
    o.weights = WeightType::MeanValue;
    const EmbedResult r = embed(c.mesh, g, suggest_marks(c.mesh, g), o);
    EXPECT_GT(r.added_vertices, 0) << c.group;
    EXPECT_TRUE(r.weights_symmetrized) << c.group;
    EXPECT_EQ(r.flipped_faces, 0) << c.group;
    EXPECT_EQ(r.status, EmbedStatus::Ok) << c.group << ": " << r.message;
    test::expect_orbifold_invariants(r.mesh(c.mesh), g, r, o.weights);
  }
}

}  // namespace
