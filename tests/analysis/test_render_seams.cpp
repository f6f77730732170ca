// The tile picture's seams and mark colours: a seam polyline is drawn in its colour over the
// faces, on the embedding and on its copies; mark colours must match the marks.
#include <gtest/gtest.h>
#include <cairo.h>
#include <cmath>
#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/render.h"
#include "orbifold/core/errors.h"
#include "test_helpers.h"

using namespace orb;

namespace {
struct Png {
  int w = 0, h = 0;
  std::vector<std::uint32_t> px;
  Rgb at(int x, int y) const {
    const std::uint32_t p = px[static_cast<size_t>(y) * w + x];
    return {((p >> 16) & 255) / 255.0, ((p >> 8) & 255) / 255.0, (p & 255) / 255.0};
  }
};
Png read_png(const std::string& path) {
  Png out;
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  out.w = cairo_image_surface_get_width(s);
  out.h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* d = cairo_image_surface_get_data(s);
  for (int y = 0; y < out.h; ++y)
    for (int x = 0; x < out.w; ++x) out.px.push_back(reinterpret_cast<const std::uint32_t*>(d + y * stride)[x]);
  cairo_surface_destroy(s);
  return out;
}
double dist(const Rgb& a, const Rgb& b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); }
}  // namespace

TEST(RenderSeams, SeamIsDrawnInItsColourOverTheFaces) {
  RowMat2d uv(4, 2);
  uv << 0, 0, 1, 0, 1, 1, 0, 1;
  RowMat3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  Picture pic;
  pic.uv = &uv;
  pic.F = &F;
  pic.seams.push_back({{Eigen::Vector2d(0, 0.5), Eigen::Vector2d(1, 0.5)}, seam_colour(2)});
  PictureOptions po;
  po.width = 200;
  po.draw_edges = false;
  const test::TempDir d("orb_seams");
  write_picture(pic, po, d / "a.png", "");
  const Png img = read_png(d / "a.png");
  // The square fills the drawing area's width; the seam runs across its middle row.
  int seam_rows = 0;
  for (int y = 0; y < img.h; ++y) seam_rows += dist(img.at(img.w / 2, y), seam_colour(2)) < 0.05;
  EXPECT_GE(seam_rows, 1);
  EXPECT_LE(seam_rows, 8);
  // Away from the seam, the face colour.
  EXPECT_GT(dist(img.at(img.w / 2, img.h / 4), seam_colour(2)), 0.3);

  // One colour per mark, or none.
  pic.marks.push_back({Eigen::Vector2d(0, 0), "m"});
  pic.mark_colours = {mark_colour(0), mark_colour(1)};
  EXPECT_NE(test::message_of<InputError>([&] { write_picture(pic, po, d / "b.png", ""); }).find("2 mark colours for 1 marks"),
            std::string::npos);
  pic.mark_colours = {mark_colour(0)};
  EXPECT_NO_THROW(write_picture(pic, po, d / "b.png", ""));
  pic.seams[0].points[1].x() = std::nan("");
  EXPECT_NE(test::message_of<InputError>([&] { write_picture(pic, po, d / "c.png", ""); }).find("seam 0"), std::string::npos);
}
