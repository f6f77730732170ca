// Tile shapes (moduli), re-solves with a kept factorization, and user group files.
#include <gtest/gtest.h>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/groups/group_json.h"
#include "test_support.h"

using namespace orb;

namespace {

TriMesh mesh_of(SurfaceType t) { return test::mesh_of(t, 5); }

// For every group with moduli: the solution for the tile mapped by D is D times the solution for
// the reference tile (the reference's section 3.3), computed by a re-solve that reuses the
// factorization, and equal to a fresh solve with options.tile_shape = D.
TEST(TileShape, ResolveWithShapeEqualsMappedSolutionForEveryGroupWithModuli) {
  int groups = 0;
  for (const WallpaperGroup& g : builtin_groups()) {
    if (g.moduli == 0) continue;
    const TriMesh m = mesh_of(g.topology);
    const auto marks = suggest_marks(m, g);
    EmbedOptions opt;
    opt.shape_fix = false;
    OrbifoldSolver solver(m, g, marks, opt);
    const EmbedResult base = solver.solve();
    Eigen::Matrix2d D;
    if (g.moduli == 2) D << 1.7, 0.4, -0.2, 0.8; else D << 1.6, 0, 0, 0.7;
    const EmbedResult shaped = solver.solve_with_shape(D);
    const RowMat2d expect = base.uv * D.transpose();
    EXPECT_LT((shaped.uv - expect).cwiseAbs().maxCoeff(), 1e-9) << g.conway;
    test::InvariantTolerances tol;
    tol.expect_no_flips = false;
    test::expect_orbifold_invariants(m, g, shaped, WeightType::Cotan, tol);
    EmbedOptions o2 = opt;
    o2.tile_shape = D;
    const EmbedResult fresh = embed(m, g, marks, o2);
    EXPECT_LT((fresh.uv - shaped.uv).cwiseAbs().maxCoeff(), 1e-9) << g.conway;
    ++groups;
  }
  EXPECT_EQ(groups, 9);
}

TEST(TileShape, NonCommutingShapeIsRejected) {
  const TriMesh m = make_disk(8);
  const WallpaperGroup& g = find_group("*2222");
  EmbedOptions o;
  o.tile_shape << 1, 0.3, 0, 1;  // a shear does not commute with the mirrors
  EXPECT_THROW(embed(m, g, suggest_marks(m, g), o), InputError);
  const WallpaperGroup& r = find_group("442");
  EmbedOptions o2;
  o2.tile_shape << 2, 0, 0, 1;  // 442 is rigid: only similarities
  const TriMesh s = make_icosphere(2);
  EXPECT_THROW(embed(s, r, suggest_marks(s, r), o2), InputError);
}

TEST(GroupFile, HandWritten442WithAnotherTileGivesTheSameDistortion) {
  const WallpaperGroup user = load_group_file(std::string(ORB_SOURCE_DIR) + "/groups/data/442_alt_tile.json");
  const WallpaperGroup& builtin = find_group("442");
  const TriMesh m = make_bumpy_blob(3, 0.3, 9);
  const auto marks = suggest_marks(m, builtin);
  for (WeightType w : {WeightType::Cotan, WeightType::MeanValue}) {
    EmbedOptions o;
    o.weights = w;
    const EmbedResult a = embed(m, builtin, marks, o), b = embed(m, user, marks, o);
    ASSERT_EQ(a.distortion.size(), b.distortion.size());
    EXPECT_LT((a.distortion - b.distortion).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_NEAR(a.distortion_mean, b.distortion_mean, 1e-10);
    test::InvariantTolerances tol;
    tol.expect_no_flips = w != WeightType::Cotan;
    test::expect_orbifold_invariants(m, user, b, w, tol);
    // The two tiles differ (so the check is not trivial): some user tile vertex is far from
    // every built-in tile vertex, and so are the UVs.
    double far = 0;
    for (const auto& v : b.tile.vertices) {
      double nearest = 1e300;
      for (const auto& u : a.tile.vertices) nearest = std::min(nearest, (u.pos - v.pos).norm());
      far = std::max(far, nearest);
    }
    EXPECT_GT(far, 0.1);
  }
}

TEST(GroupFile, GroupJsonRoundTripEmbedsIdentically) {
  for (const char* name : {"*632", "22x", "o"}) {
    const WallpaperGroup& g = find_group(name);
    const WallpaperGroup back = group_from_json(group_to_json(g), "roundtrip");
    const TriMesh m = mesh_of(g.topology);
    const auto marks = suggest_marks(m, g);
    const EmbedResult a = embed(m, g, marks), b = embed(m, back, marks);
    EXPECT_LT((a.uv - b.uv).cwiseAbs().maxCoeff(), 1e-12) << name;
  }
}

}  // namespace
