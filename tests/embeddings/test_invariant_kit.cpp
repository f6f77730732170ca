// The invariant kit must be able to fail: broken results are caught, family by family.
#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/measure.h"
#include "mesh_fixtures.h"
#include "test_support.h"

using namespace orb;

namespace {

EmbedResult solved(const TriMesh& m, const WallpaperGroup& g) {
  EmbedOptions o;
  o.weights = WeightType::MeanValue;
  return embed(m, g, suggest_marks(m, g), o);
}

/// Runs the kit on r and expects at least one failure whose message contains `what`.
void expect_kit_catches(const TriMesh& m, const WallpaperGroup& g, const EmbedResult& r, const std::string& what,
                        const test::InvariantTolerances& tol = {}) {
  testing::TestPartResultArray results;
  {
    testing::ScopedFakeTestPartResultReporter capture(testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    test::expect_orbifold_invariants(m, g, r, WeightType::MeanValue, tol);
  }
  bool found = false;
  for (int i = 0; i < results.size(); ++i) found = found || std::string(results.GetTestPartResult(i).message()).find(what) != std::string::npos;
  EXPECT_TRUE(found) << "the kit did not report '" << what << "' (" << results.size() << " other failures)";
}

TEST(InvariantKit, PassesOnAnUnbrokenResult) {
  const TriMesh m = test::mesh_of(SurfaceType::Sphere, 3);
  const WallpaperGroup& g = find_group("442");
  test::expect_orbifold_invariants(m, g, solved(m, g), WeightType::MeanValue);
}


TEST(InvariantKit, CatchesAMovedSeamCopy) {
  const TriMesh m = test::mesh_of(SurfaceType::Sphere, 3);
  const WallpaperGroup& g = find_group("442");
  EmbedResult r = solved(m, g);
  ASSERT_FALSE(r.cut.seams.empty());
  const auto& sp = r.cut.seams.front();
  r.uv(sp.b[sp.b.size() / 2], 0) += 1e-3;  // break u(b) = g(u(a)) for one twin pair
  expect_kit_catches(m, g, r, "twin mismatch");
}

TEST(InvariantKit, CatchesAConeOffItsTilePoint) {
  const TriMesh m = test::mesh_of(SurfaceType::Sphere, 3);
  const WallpaperGroup& g = find_group("632");
  EmbedResult r = solved(m, g);
  const int v = r.cut.role_vertex.at(g.marks().front().name);
  for (int c = 0; c < r.cut.cut.num_vertices(); ++c)
    if (r.cut.cut.orig[c] == v) r.uv(c, 1) += 1e-4;
  expect_kit_catches(m, g, r, "not at a tile point");
}

TEST(InvariantKit, CatchesAMirrorVertexOffItsLine) {
  const TriMesh m = test::mesh_of(SurfaceType::Disk, 3);
  const WallpaperGroup& g = find_group("*442");
  EmbedResult r = solved(m, g);
  ASSERT_FALSE(r.cut.mirrors.empty());
  const auto& ms = r.cut.mirrors.front();
  const int c = ms.vertices[ms.vertices.size() / 2];
  r.uv.row(c) += 1e-4 * Eigen::Vector2d(-ms.dir.y(), ms.dir.x()).transpose();
  expect_kit_catches(m, g, r, "off every mirror line");
}

TEST(InvariantKit, CatchesANonHarmonicInteriorVertex) {
  const TriMesh m = test::mesh_of(SurfaceType::Torus, 3);
  const WallpaperGroup& g = find_group("o");
  EmbedResult r = solved(m, g);
  // An interior (single-copy, free) vertex moved a little: only the harmonic equations notice.
  int c = -1;
  std::vector<int> copies(m.num_vertices(), 0);
  for (int x = 0; x < r.cut.cut.num_vertices(); ++x) ++copies[r.cut.cut.orig[x]];
  for (int x = 0; x < r.cut.cut.num_vertices() && c < 0; ++x)
    if (copies[r.cut.cut.orig[x]] == 1 && r.cut.kind[r.cut.cut.orig[x]] == VertexKind::Free) c = x;
  ASSERT_GE(c, 0);
  r.uv(c, 0) += 1e-5;
  expect_kit_catches(m, g, r, "glued harmonic residual");
}

TEST(InvariantKit, CatchesAFlippedFace) {
  const TriMesh m = test::mesh_of(SurfaceType::Disk, 3);
  const WallpaperGroup& g = find_group("*2222");
  EmbedResult r = solved(m, g);
  // Throw a vertex of face 0 across the opposite side of that face: its image turns over.
  const Eigen::Vector2d a = r.uv.row(r.cut.cut.F(0, 0)), b = r.uv.row(r.cut.cut.F(0, 1)), c = r.uv.row(r.cut.cut.F(0, 2));
  r.uv.row(r.cut.cut.F(0, 0)) = (b + c - a).transpose();
  expect_kit_catches(m, g, r, "flipped faces");
}

// A face of negative exact orientation fails the kit however small, also where collapsed faces
// are allowed: collapsed means exactly positive. A capsule long enough that the solve's rounding
// turns faces at its far end over (positive weights, marks near the other end) gives such faces,
// all below the collapse bound (a check "no flip above the resolution" lets them pass).
TEST(InvariantKit, CatchesAFlipBelowTheResolutionWhereCollapseIsAllowed) {
  const TriMesh m = test::capsule(40);
  const WallpaperGroup& g = find_group("442");
  EmbedOptions o;
  o.weights = WeightType::MeanValue;
  const int n = 12;
  const EmbedResult r = embed(m, g, {2 * n, 2 * n + n / 3, 2 * n + 2 * n / 3}, o);
  ASSERT_GT(r.flipped_faces, 0) << r.brief_report();
  EXPECT_EQ(r.status, EmbedStatus::FlippedFaces);
  const double bound = collapsed_area_bound(tile_diameter(r.tile));
  for (int f = 0; f < r.uv_faces.rows(); ++f) {
    const Eigen::Vector2d a = r.uv.row(r.uv_faces(f, 0)), b = r.uv.row(r.uv_faces(f, 1)), c = r.uv.row(r.uv_faces(f, 2));
    const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    if (orient2d_sign(a, b, c) < 0) EXPECT_LE(-det, bound) << "face " << f << " is flipped above the resolution";
  }
  test::InvariantTolerances tol;
  tol.allow_collapsed = true;
  expect_kit_catches(m, g, r, "negative exact orientation", tol);
}

}  // namespace
