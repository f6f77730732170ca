// preload_picture_fonts (run on another thread while a solve runs) changes no picture: a picture
// with a title and a colour bar drawn while it runs on two other threads equals the one drawn
// before.
#include <gtest/gtest.h>
#include <thread>
#include <vector>
#include "orbifold/analysis/image.h"
#include "orbifold/analysis/render.h"
#include "test_helpers.h"

using namespace orb;

TEST(PictureFonts, PreloadingOnOtherThreadsChangesNoPixel) {
  RowMat2d uv(4, 2);
  uv << 0, 0, 1, 0, 1, 1, 0, 1;
  RowMat3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  Picture pic;
  pic.uv = &uv;
  pic.F = &F;
  pic.face_value = Eigen::Vector2d(1.2, 2.5);
  pic.tile = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  pic.marks = {{Eigen::Vector2d(0, 0), "4"}, {Eigen::Vector2d(1, 1), "2"}};
  PictureOptions po;
  po.width = 240;
  po.title = "text 0123456789";
  const test::TempDir d("orb_fonts");
  write_picture(pic, po, (d.path() / "before.png").string(), "");
  std::vector<std::thread> preload;
  for (int t = 0; t < 2; ++t) preload.emplace_back([] { preload_picture_fonts(); });
  write_picture(pic, po, (d.path() / "during.png").string(), "");
  for (auto& t : preload) t.join();
  preload_picture_fonts();
  write_picture(pic, po, (d.path() / "after.png").string(), "");
  const Image before = read_png((d.path() / "before.png").string());
  ASSERT_GT(before.width, 0);
  EXPECT_TRUE(before.rgb == read_png((d.path() / "during.png").string()).rgb);
  EXPECT_TRUE(before.rgb == read_png((d.path() / "after.png").string()).rgb);
  // The title was drawn: the picture is not only white, blue and the tile's colours up there.
  int dark = 0;
  for (int y = 0; y < 30 && y < before.height; ++y)
    for (int x = 0; x < before.width; ++x) {
      const size_t o = 3 * (static_cast<size_t>(y) * before.width + x);
      dark += before.rgb[o] < 100 && before.rgb[o + 1] < 100 && before.rgb[o + 2] < 100;
    }
  EXPECT_GT(dark, 5);
}
