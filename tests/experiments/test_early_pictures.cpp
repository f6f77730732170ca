// render.png / render_uv.png drawn from the raster started during the solve (EarlyPictures, fed by
// embed()'s CutReadyHook) are the pictures drawn after it, pixel for pixel; a raster made for
// another mesh or cut is not used; a failing picture leaves no file half-written.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include "orbifold/analysis/image.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/early_pictures.h"
#include "orbifold/experiments/outputs.h"
#include "test_helpers.h"

using namespace orb;
namespace fs = std::filesystem;

namespace {

OutputOptions small_pictures() {
  OutputOptions oo;
  oo.svg = false;
  oo.image_width = 200;
  return oo;
}

void expect_same_png(const fs::path& a, const fs::path& b) {
  const Image x = read_png(a.string()), y = read_png(b.string());
  ASSERT_EQ(x.width, y.width) << a;
  ASSERT_EQ(x.height, y.height) << a;
  EXPECT_TRUE(x.rgb == y.rgb) << a << " and " << b << " differ";
}

// Writes the outputs with `early` and without, and compares the renders.
void expect_same_renders(const TriMesh& m, const WallpaperGroup& g, const EmbedResult& r, const OutputOptions& oo,
                         EarlyPictures& early) {
  const test::TempDir with("orb_early_with", false), without("orb_early_without", false);
  write_embedding_outputs(with.path().string(), m, g, r, EmbedOptions{}, oo, {}, &early);
  write_embedding_outputs(without.path().string(), m, g, r, EmbedOptions{}, oo);
  for (const char* f : {"render.png", "render_uv.png", "tile.png"}) expect_same_png(with.path() / f, without.path() / f);
}

TEST(EarlyPictures, TheRasterDrawnDuringTheSolveGivesTheSamePictures) {
  const TriMesh m = make_bumpy_blob(2, 0.3);
  const WallpaperGroup& g = find_group("442");
  const OutputOptions oo = small_pictures();
  EarlyPictures early(m, g, oo, true);
  const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{}, early.hook());
  const EmbeddingRenderSetup* setup = nullptr;
  const SceneRaster* raster = nullptr;
  ASSERT_TRUE(early.take(m, r.cut, &setup, &raster));
  EXPECT_EQ(setup->scene.V, &m.V);  // the caller's mesh, not a copy
  EXPECT_EQ(setup->scene.spheres.size(), r.cut.mark_roles.size());
  expect_same_renders(m, g, r, oo, early);
}

// Mirror groups refine the mesh: the raster is drawn on a copy of the refined mesh, equal to the
// result's.
TEST(EarlyPictures, RefinedMeshGivesTheSamePictures) {
  const TriMesh m = make_annulus(24, 1);
  const WallpaperGroup& g = find_group("**");
  const OutputOptions oo = small_pictures();
  EarlyPictures early(m, g, oo, true);
  const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{}, early.hook());
  ASSERT_GT(r.added_vertices, 0);
  const EmbeddingRenderSetup* setup = nullptr;
  const SceneRaster* raster = nullptr;
  ASSERT_TRUE(early.take(r.mesh(m), r.cut, &setup, &raster));
  EXPECT_NE(setup->scene.V, &r.refined_mesh.V);
  EXPECT_EQ(*setup->scene.V, r.refined_mesh.V);
  expect_same_renders(m, g, r, oo, early);
}

// A raster of another cut (or mesh) is not taken; the pictures are those of the result's cut.
TEST(EarlyPictures, ARasterOfAnotherCutIsNotUsed) {
  const TriMesh m = make_bumpy_blob(2, 0.3);
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(m, g);
  const OutputOptions oo = small_pictures();
  EarlyPictures early(m, g, oo, true);
  (void)embed(m, g, marks, EmbedOptions{}, early.hook());
  EmbedOptions other;
  other.cut_seed = 7;
  const EmbedResult r = embed(m, g, marks, other);
  const EmbeddingRenderSetup* setup = nullptr;
  const SceneRaster* raster = nullptr;
  EXPECT_FALSE(early.take(r.mesh(m), r.cut, &setup, &raster)) << "the seeded cut must differ from the default one";
  const TriMesh moved = [&] {
    TriMesh t = m;
    t.V(0, 0) += 1e-3;
    return t;
  }();
  EXPECT_FALSE(early.take(moved, r.cut, &setup, &raster));
  expect_same_renders(m, g, r, oo, early);
}

TEST(EarlyPictures, NoRasterWhenAskedForNone) {
  const TriMesh m = make_bumpy_blob(2, 0.3);
  const WallpaperGroup& g = find_group("442");
  const OutputOptions oo = small_pictures();
  EarlyPictures early(m, g, oo, false);
  const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{}, early.hook());
  const EmbeddingRenderSetup* setup = nullptr;
  const SceneRaster* raster = nullptr;
  EXPECT_FALSE(early.take(m, r.cut, &setup, &raster));
  expect_same_renders(m, g, r, oo, early);
}

TEST(EarlyPictures, NothingStartedWhenNoRenderIsDrawn) {
  const TriMesh m = make_icosphere(2);
  const WallpaperGroup& g = find_group("442");
  for (int variant = 0; variant < 3; ++variant) {
    OutputOptions oo = small_pictures();
    if (variant == 0) oo.render = false;
    if (variant == 1) oo.png = false;
    if (variant == 2) oo.render_face_budget = m.num_faces() - 1;
    EXPECT_FALSE(draws_render(oo, m.num_faces())) << variant;
    EarlyPictures early(m, g, oo, true);
    const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{}, early.hook());
    const EmbeddingRenderSetup* setup = nullptr;
    const SceneRaster* raster = nullptr;
    EXPECT_FALSE(early.take(m, r.cut, &setup, &raster)) << variant;
  }
}

// The pictures are drawn on two threads and the OBJ on a third: a picture that cannot be written
// throws, every thread is joined and no temporary or partial file is left.
TEST(EarlyPictures, AFailingPictureLeavesNoPartialFile) {
  const TriMesh m = make_bumpy_blob(2, 0.3);
  const WallpaperGroup& g = find_group("442");
  const OutputOptions oo = small_pictures();
  for (const char* blocked : {"tile.png", "render.png", "render_uv.png"}) {
    EarlyPictures early(m, g, oo, true);
    const EmbedResult r = embed(m, g, suggest_marks(m, g), EmbedOptions{}, early.hook());
    const test::TempDir d("orb_early_fail");
    fs::create_directories(d.path() / blocked);  // a folder where the picture goes
    EXPECT_THROW(write_embedding_outputs(d.path().string(), m, g, r, EmbedOptions{}, oo, {}, &early), IOError)
        << blocked;
    for (const auto& e : fs::directory_iterator(d.path())) {
      const std::string name = e.path().filename().string();
      EXPECT_EQ(name.find(".tmp"), std::string::npos) << blocked << ": " << name;
      EXPECT_NE(name, "summary.json") << blocked;
    }
  }
}

}  // namespace
