// Pictures: PNG/SVG output, colour classes at face centres, atomic writes, input checks, tiling.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "orbifold/analysis/render.h"
#include "orbifold/core/errors.h"
#include "test_helpers.h"

namespace fs = std::filesystem;
using orb::Picture;
using orb::PictureOptions;

namespace {

// A fresh folder per test (tests/test_helpers.h), removed afterwards.
struct TempDir : orb::test::TempDir {
  TempDir() : orb::test::TempDir("orb_render") {}
  std::string file(const std::string& name) const { return *this / name; }
};

struct Rgb8 {
  int r, g, b;
};

struct Image {
  int w = 0, h = 0;
  std::vector<std::uint32_t> px;  // 0xAARRGGBB (Cairo native)
  Rgb8 at(int x, int y) const {
    const std::uint32_t p = px[static_cast<size_t>(y) * w + x];
    return {static_cast<int>((p >> 16) & 255), static_cast<int>((p >> 8) & 255), static_cast<int>(p & 255)};
  }
};

Image load_png(const std::string& path) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  Image img;
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    ADD_FAILURE() << "PNG does not decode: " << path;
    return img;
  }
  const cairo_format_t fmt = cairo_image_surface_get_format(s);
  EXPECT_TRUE(fmt == CAIRO_FORMAT_RGB24 || fmt == CAIRO_FORMAT_ARGB32);
  img.w = cairo_image_surface_get_width(s);
  img.h = cairo_image_surface_get_height(s);
  const int stride = cairo_image_surface_get_stride(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  img.px.resize(static_cast<size_t>(img.w) * img.h);
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x)
      img.px[static_cast<size_t>(y) * img.w + x] =
          reinterpret_cast<const std::uint32_t*>(data + static_cast<size_t>(y) * stride)[x];
  cairo_surface_destroy(s);
  return img;
}

bool near(const Rgb8& c, int r, int g, int b, int tol) {
  return std::abs(c.r - r) <= tol && std::abs(c.g - g) <= tol && std::abs(c.b - b) <= tol;
}
bool is_black(const Rgb8& c) { return c.r < 40 && c.g < 40 && c.b < 40; }
bool is_pale(const Rgb8& c) { return c.r > 225 && c.g > 215 && c.b > 190 && !(c.r == 255 && c.g == 255 && c.b == 255); }
bool is_dark_red(const Rgb8& c) { return c.r > 80 && c.r < 200 && c.g < c.r / 3 && c.b < c.r / 3; }
bool is_grey(const Rgb8& c) {
  return std::abs(c.r - c.g) < 8 && std::abs(c.g - c.b) < 8 && c.r > 90 && c.r < 200;
}
bool is_magenta(const Rgb8& c) { return c.r > 200 && c.b > 200 && c.g < 90; }
// Tile outline colour (a dark blue, used for nothing else).
bool is_tile(const Rgb8& c) { return near(c, 20, 51, 140, 12); }

// 3x3 vertices on [0,2]^2, two triangles per unit cell (cell (i,j) has faces 2*(2j+i), +1).
struct Grid {
  orb::RowMat2d uv;
  orb::RowMat3i F;
  Grid() {
    uv.resize(9, 2);
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) uv.row(3 * j + i) << i, j;
    F.resize(8, 3);
    int f = 0;
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) {
        const int a = 3 * j + i, b = a + 1, c = a + 4, d = a + 3;
        F.row(f++) << a, b, c;  // lower-right triangle of the cell
        F.row(f++) << a, c, d;  // upper-left triangle of the cell
      }
  }
  Eigen::Vector2d centroid(int f) const {
    return (uv.row(F(f, 0)) + uv.row(F(f, 1)) + uv.row(F(f, 2))).transpose() / 3.0;
  }
};

std::vector<Eigen::Vector2d> square_tile(double s = 2.0) {
  return {Eigen::Vector2d(0, 0), Eigen::Vector2d(s, 0), Eigen::Vector2d(s, s), Eigen::Vector2d(0, s)};
}

// Pixel box of the tile outline: maps the world square [0,2]^2 to pixels (y up in the world).
struct PixelFrame {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  long count = 0;
  Eigen::Vector2i to_px(const Eigen::Vector2d& w, double side = 2.0) const {
    const double fx = w.x() / side, fy = w.y() / side;
    return {static_cast<int>(std::lround(x0 + fx * (x1 - x0))), static_cast<int>(std::lround(y1 - fy * (y1 - y0)))};
  }
};

PixelFrame find_tile(const Image& img) {
  PixelFrame fr;
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x)
      if (is_tile(img.at(x, y))) {
        fr.x0 = std::min(fr.x0, x);
        fr.x1 = std::max(fr.x1, x);
        fr.y0 = std::min(fr.y0, y);
        fr.y1 = std::max(fr.y1, y);
        ++fr.count;
      }
  return fr;
}

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(Render, OptionsValid) {
  PictureOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why));
  EXPECT_TRUE(why.empty());
  o.width = 15;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("width"), std::string::npos);
  o.width = 20001;
  EXPECT_FALSE(o.valid(&why));
  o.width = 16;
  EXPECT_TRUE(o.valid(nullptr));
  o.distortion_cap = 1.0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("distortion_cap"), std::string::npos);
  o.distortion_cap = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(o.valid(nullptr));
  o.distortion_cap = 2.0;
  o.max_edge_faces = -1;
  EXPECT_FALSE(o.valid(&why));
}

TEST(Render, PngColourClassesAtFaceCentres) {
  TempDir dir;
  Grid g;
  // Cell (0,0): value 1 (pale); cell (1,0): above the cap (saturated dark red);
  // cell (1,1): NaN (grey); cell (0,1): one face flipped (black), the other value 1.
  // Cell (i,j) holds faces 2*(2j+i) and 2*(2j+i)+1.
  std::swap(g.F(4, 1), g.F(4, 2));  // flip one face of the top-left cell
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd val(8);
  val << 1.0, 1.0, 50.0, 50.0, 1.0, 1.0, nan, nan;

  Picture pic;
  pic.uv = &g.uv;
  pic.F = &g.F;
  pic.face_value = val;
  pic.tile = square_tile();
  pic.marks.push_back({Eigen::Vector2d(2, 2), "corner"});
  PictureOptions opt;
  opt.width = 600;
  opt.title = "render test";
  const std::string png = dir.file("grid.png");
  orb::write_picture(pic, opt, png, "");
  ASSERT_TRUE(fs::exists(png));
  EXPECT_FALSE(fs::exists(png + ".tmp"));

  const Image img = load_png(png);
  ASSERT_EQ(img.w, 600);
  // Square content plus title and colour-bar bands: taller than wide, but not absurdly.
  EXPECT_GT(img.h, 600);
  EXPECT_LT(img.h, 800);

  const PixelFrame fr = find_tile(img);
  ASSERT_GT(fr.count, 1000) << "tile outline not found";
  // The square maps to a square on the image.
  EXPECT_NEAR(fr.x1 - fr.x0, fr.y1 - fr.y0, 3);
  EXPECT_GT(fr.x1 - fr.x0, 400);

  auto colour_at = [&](int f) {
    const Eigen::Vector2i p = fr.to_px(g.centroid(f));
    return img.at(p.x(), p.y());
  };
  for (int f : {0, 1, 5}) {
    const Rgb8 c = colour_at(f);
    EXPECT_TRUE(is_pale(c)) << "face " << f << " rgb " << c.r << "," << c.g << "," << c.b;
  }
  for (int f : {2, 3}) {
    const Rgb8 c = colour_at(f);
    EXPECT_TRUE(is_dark_red(c)) << "face " << f << " rgb " << c.r << "," << c.g << "," << c.b;
  }
  // The flipped face is in the top-left cell: black there also checks that y points up.
  {
    const Rgb8 c = colour_at(4);
    EXPECT_TRUE(is_black(c)) << "flipped face rgb " << c.r << "," << c.g << "," << c.b;
  }
  for (int f : {6, 7}) {
    const Rgb8 c = colour_at(f);
    EXPECT_TRUE(is_grey(c)) << "NaN face " << f << " rgb " << c.r << "," << c.g << "," << c.b;
  }
  // Only the flipped face is black inside the square (sample the bottom row of cells).
  const Eigen::Vector2i low = fr.to_px(Eigen::Vector2d(1.0, 0.3));
  EXPECT_FALSE(is_black(img.at(low.x(), low.y())));
  // The colour bar below the drawing shows both ends of the map.
  bool bar_pale = false, bar_dark = false;
  for (int y = fr.y1 + 5; y < img.h; ++y)
    for (int x = 0; x < img.w / 2; ++x) {
      bar_pale |= is_pale(img.at(x, y));
      bar_dark |= is_dark_red(img.at(x, y));
    }
  EXPECT_TRUE(bar_pale);
  EXPECT_TRUE(bar_dark);
}

TEST(Render, ValueMapIsMonotoneAndSaturates) {
  // One long strip of faces with increasing values; darker (lower luminance) to the right, and
  // everything at or above the cap identical.
  const int n = 12;
  orb::RowMat2d uv(2 * (n + 1), 2);
  orb::RowMat3i F(2 * n, 3);
  for (int i = 0; i <= n; ++i) {
    uv.row(2 * i) << i, 0;
    uv.row(2 * i + 1) << i, 4;
  }
  for (int i = 0; i < n; ++i) {
    F.row(2 * i) << 2 * i, 2 * i + 2, 2 * i + 3;
    F.row(2 * i + 1) << 2 * i, 2 * i + 3, 2 * i + 1;
  }
  Eigen::VectorXd val(2 * n);
  for (int i = 0; i < n; ++i) val(2 * i) = val(2 * i + 1) = 1.0 + 0.25 * i;  // cap 3 reached at i = 8
  Picture pic;
  pic.uv = &uv;
  pic.F = &F;
  pic.face_value = val;
  PictureOptions opt;
  opt.width = 800;
  opt.draw_edges = false;
  TempDir dir;
  const std::string png = dir.file("strip.png");
  orb::write_picture(pic, opt, png, "");
  const Image img = load_png(png);
  ASSERT_EQ(img.w, 800);
  // No title: the first non-white row is the top of the strip; its width there gives the scale
  // (the strip is three times as wide as high).
  auto white = [](const Rgb8& c) { return c.r == 255 && c.g == 255 && c.b == 255; };
  int ymin = -1;
  for (int y = 0; y < img.h && ymin < 0; ++y)
    for (int x = 0; x < img.w; ++x)
      if (!white(img.at(x, y))) {
        ymin = y;
        break;
      }
  ASSERT_GE(ymin, 0);
  int xmin = img.w, xmax = -1;
  for (int x = 0; x < img.w; ++x)
    if (!white(img.at(x, ymin + 5))) {
      xmin = std::min(xmin, x);
      xmax = std::max(xmax, x);
    }
  ASSERT_LT(xmin + 400, xmax);
  const int ym = ymin + (xmax - xmin) / 6;
  double prev = 1e9;
  std::vector<Rgb8> cells;
  for (int i = 0; i < n; ++i) {
    const int x = static_cast<int>(xmin + (i + 0.5) * (xmax - xmin) / n);
    const Rgb8 c = img.at(x, ym);
    cells.push_back(c);
    const double lum = 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
    if (i <= 8) {
      EXPECT_LT(lum, prev) << "cell " << i;
    }
    prev = lum;
  }
  for (int i = 9; i < n; ++i)
    EXPECT_TRUE(near(cells[i], cells[8].r, cells[8].g, cells[8].b, 1)) << "saturation at cell " << i;
  EXPECT_TRUE(is_pale(cells[0]));
  EXPECT_TRUE(is_dark_red(cells[8]));
}

TEST(Render, EdgesDrawnAndSkippedAboveLimit) {
  Grid g;
  Picture pic;
  pic.uv = &g.uv;
  pic.F = &g.F;
  pic.tile = square_tile();
  PictureOptions opt;
  opt.width = 600;
  TempDir dir;
  auto darkest_near_edge = [&](const std::string& path) {
    const Image img = load_png(path);
    const PixelFrame fr = find_tile(img);
    // Midpoint of the interior diagonal edge of cell (0,0).
    const Eigen::Vector2i p = fr.to_px(Eigen::Vector2d(0.5, 0.5));
    int dark = 255;
    for (int dy = -3; dy <= 3; ++dy)
      for (int dx = -3; dx <= 3; ++dx) dark = std::min(dark, img.at(p.x() + dx, p.y() + dy).g);
    return dark;
  };
  orb::write_picture(pic, opt, dir.file("edges.png"), "");
  opt.max_edge_faces = 7;  // 8 faces: edges skipped
  orb::write_picture(pic, opt, dir.file("noedges.png"), "");
  const int with = darkest_near_edge(dir.file("edges.png"));
  const int without = darkest_near_edge(dir.file("noedges.png"));
  // Flat colour green channel is about 209; an edge line darkens it clearly.
  EXPECT_NEAR(without, 209, 4);
  EXPECT_LT(with, without - 40);
}

TEST(Render, DegenerateFaceIsMagenta) {
  Grid g;
  orb::RowMat2d uv = g.uv;
  orb::RowMat3i F(g.F.rows() + 1, 3);
  F.topRows(g.F.rows()) = g.F;
  F.row(g.F.rows()) << 0, 1, 2;  // collinear: bottom edge of the square
  Picture pic;
  pic.uv = &uv;
  pic.F = &F;
  PictureOptions opt;
  opt.width = 400;
  TempDir dir;
  orb::write_picture(pic, opt, dir.file("deg.png"), "");
  const Image img = load_png(dir.file("deg.png"));
  long magenta = 0;
  for (int y = 0; y < img.h; ++y)
    for (int x = 0; x < img.w; ++x) magenta += is_magenta(img.at(x, y));
  EXPECT_GT(magenta, 100);  // a line across the whole square
}

TEST(Render, FlippedFacesStayVisibleInDenseMesh) {
  // 320k faces on a 400 pixel picture (faces well below a pixel, edges skipped): every face in a
  // disk is flipped; the disk must still show black, and nothing outside it.
  const int n = 400;
  orb::RowMat2d uv((n + 1) * (n + 1), 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) uv.row(j * (n + 1) + i) << double(i) / n, double(j) / n;
  orb::RowMat3i F(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      const double x = (i + 0.5) / n - 0.25, y = (j + 0.5) / n - 0.75;
      const bool flip = x * x + y * y < 0.1 * 0.1;
      if (flip) {
        F.row(f++) << a, c, b;
        F.row(f++) << a, d, c;
      } else {
        F.row(f++) << a, b, c;
        F.row(f++) << a, c, d;
      }
    }
  Picture pic;
  pic.uv = &uv;
  pic.F = &F;
  pic.tile = square_tile(1.0);
  PictureOptions opt;
  opt.width = 400;
  TempDir dir;
  orb::write_picture(pic, opt, dir.file("dense.png"), "");
  const Image img = load_png(dir.file("dense.png"));
  const PixelFrame fr = find_tile(img);
  ASSERT_GT(fr.count, 500);
  auto black_fraction = [&](double cx, double cy, double r) {
    long black = 0, total = 0;
    for (double y = cy - r; y <= cy + r; y += 0.01)
      for (double x = cx - r; x <= cx + r; x += 0.01) {
        const Eigen::Vector2i p = fr.to_px(Eigen::Vector2d(x, y), 1.0);
        ++total;
        black += is_black(img.at(p.x(), p.y()));
      }
    return static_cast<double>(black) / total;
  };
  EXPECT_GT(black_fraction(0.25, 0.75, 0.05), 0.95);  // inside the flipped disk (top left)
  EXPECT_EQ(black_fraction(0.75, 0.25, 0.1), 0.0);    // bottom right: none
  EXPECT_EQ(black_fraction(0.25, 0.25, 0.1), 0.0);    // bottom left: none (y points up)
}

TEST(Render, SvgIsWellFormed) {
  Grid g;
  Picture pic;
  pic.uv = &g.uv;
  pic.F = &g.F;
  pic.face_value = Eigen::VectorXd::Constant(8, 2.0);
  pic.tile = square_tile();
  pic.marks.push_back({Eigen::Vector2d(1, 1), "c"});
  PictureOptions opt;
  opt.width = 500;
  opt.title = "svg";
  TempDir dir;
  const std::string png = dir.file("both.png"), svg = dir.file("both.svg");
  orb::write_picture(pic, opt, png, svg);
  ASSERT_TRUE(fs::exists(svg));
  EXPECT_FALSE(fs::exists(svg + ".tmp"));
  const std::string text = read_all(svg);
  ASSERT_GT(text.size(), 200u);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("width=\"500"), std::string::npos);
  EXPECT_NE(text.find("<path"), std::string::npos);
  const auto last = text.find_last_not_of(" \n\r\t");
  ASSERT_NE(last, std::string::npos);
  EXPECT_EQ(text.substr(last + 1 - 6, 6), "</svg>");
  // The PNG written alongside has the same size in pixels as the SVG in points.
  const Image img = load_png(png);
  EXPECT_EQ(img.w, 500);
  EXPECT_NE(text.find("height=\"" + std::to_string(img.h)), std::string::npos);
}

TEST(Render, BadInputThrowsInputError) {
  Grid g;
  TempDir dir;
  const std::string png = dir.file("bad.png");
  PictureOptions opt;
  Picture pic;
  pic.uv = &g.uv;
  pic.F = &g.F;

  pic.face_value = Eigen::VectorXd::Ones(7);  // 8 faces
  EXPECT_THROW(orb::write_picture(pic, opt, png, ""), orb::InputError);
  pic.face_value.resize(0);

  orb::RowMat3i Fbad = g.F;
  Fbad(3, 1) = 9;  // 9 vertices
  pic.F = &Fbad;
  EXPECT_THROW(orb::write_picture(pic, opt, png, ""), orb::InputError);
  Fbad(3, 1) = -1;
  EXPECT_THROW(orb::write_picture(pic, opt, png, ""), orb::InputError);
  pic.F = &g.F;

  orb::RowMat2d uvbad = g.uv;
  uvbad(4, 0) = std::numeric_limits<double>::quiet_NaN();
  pic.uv = &uvbad;
  EXPECT_THROW(orb::write_picture(pic, opt, png, ""), orb::InputError);
  pic.uv = nullptr;  // F without uv
  EXPECT_THROW(orb::write_picture(pic, opt, png, ""), orb::InputError);
  pic.uv = &g.uv;

  PictureOptions small;
  small.width = 8;
  EXPECT_THROW(orb::write_picture(pic, small, png, ""), orb::InputError);

  EXPECT_TRUE(dir.entries().empty());
  // And the good input does write.
  orb::write_picture(pic, opt, png, "");
  EXPECT_TRUE(fs::exists(png));
}

TEST(Render, MissingFolderThrowsIOErrorAndWritesNothing) {
  Grid g;
  Picture pic;
  pic.uv = &g.uv;
  pic.F = &g.F;
  PictureOptions opt;
  opt.width = 200;
  TempDir dir;
  const std::string missing = dir.file("no_such_folder/pic.png");
  EXPECT_THROW(orb::write_picture(pic, opt, missing, ""), orb::IOError);
  EXPECT_THROW(orb::write_picture(pic, opt, "", dir.file("no_such_folder/pic.svg")), orb::IOError);
  // A good PNG path with a bad SVG path: neither file appears.
  const std::string good = dir.file("good.png");
  EXPECT_THROW(orb::write_picture(pic, opt, good, dir.file("no_such_folder/pic.svg")), orb::IOError);
  EXPECT_FALSE(fs::exists(good));
  EXPECT_TRUE(dir.entries().empty());
  // A path that is a folder.
  fs::create_directories(dir.file("sub.png"));
  EXPECT_THROW(orb::write_picture(pic, opt, dir.file("sub.png"), ""), orb::IOError);
}

TEST(Render, FailedWriteLeavesOldFileAndNoTemp) {
  Grid g;
  Picture pic;
  pic.uv = &g.uv;
  pic.F = &g.F;
  PictureOptions opt;
  opt.width = 200;
  TempDir dir;
  const std::string png = dir.file("keep.png");
  orb::write_picture(pic, opt, png, "");
  const std::string before = read_all(png);
  // The temp name is taken by a folder, so the write fails; the old picture must survive.
  fs::create_directories(png + ".tmp");
  opt.width = 300;
  EXPECT_THROW(orb::write_picture(pic, opt, png, ""), orb::IOError);
  EXPECT_EQ(read_all(png), before);
  EXPECT_TRUE(fs::is_directory(png + ".tmp"));  // not ours to delete
  fs::remove(png + ".tmp");
  // A stale temporary file (say from a crash) is simply replaced, and gone afterwards.
  { std::ofstream(png + ".tmp") << "stale"; }
  orb::write_picture(pic, opt, png, "");
  EXPECT_FALSE(fs::exists(png + ".tmp"));
  EXPECT_EQ(load_png(png).w, 300);
}

TEST(Render, TilingDrawsLighterCopiesAroundTheEmbedding) {
  Grid g;
  Picture pic;
  pic.uv = &g.uv;
  pic.F = &g.F;
  pic.tile = square_tile();
  PictureOptions opt;
  opt.width = 800;
  opt.draw_edges = false;
  TempDir dir;

  // Full flat colour 0.74,0.82,0.92 -> (189,209,235); lighter copies are half way to white.
  auto count = [](const Image& img, int r, int gg, int b, double* cx, double* cy) {
    long n = 0;
    double sx = 0, sy = 0;
    for (int y = 0; y < img.h; ++y)
      for (int x = 0; x < img.w; ++x)
        if (near(img.at(x, y), r, gg, b, 3)) {
          ++n;
          sx += x;
          sy += y;
        }
    if (cx) *cx = n ? sx / n : 0;
    if (cy) *cy = n ? sy / n : 0;
    return n;
  };

  orb::write_picture(pic, opt, dir.file("one.png"), "");
  const Image one = load_png(dir.file("one.png"));
  const long one_full = count(one, 189, 209, 235, nullptr, nullptr);
  // Copies are the flat colour a quarter of the way to white (half way made them vanish on
  // nearly conformal torus and Klein-bottle tilings): still 3/4 as far from the white background.
  EXPECT_EQ(count(one, 205, 221, 240, nullptr, nullptr), 0);
  ASSERT_GT(one_full, 100000);

  // Translations by the square's side: the embedding is the bottom-left copy of a 2x2 block.
  auto shift = [](double x, double y) {
    orb::Isometry t;  // identity rotation part
    t.t = Eigen::Vector2d(x, y);
    return t;
  };
  pic.elements = {shift(2, 0), orb::Isometry::identity(), shift(0, 2), shift(2, 2)};
  orb::write_picture(pic, opt, dir.file("four.png"), "");
  const Image four = load_png(dir.file("four.png"));
  ASSERT_EQ(four.w, 800);
  double fx, fy, lx, ly;
  const long full = count(four, 189, 209, 235, &fx, &fy);
  const long light = count(four, 205, 221, 240, &lx, &ly);
  ASSERT_GT(full, 10000);
  // Three lighter copies around one full-colour copy: the tiling covers about four times the
  // area of the embedding alone (outlines eat a little of each copy).
  EXPECT_NEAR(static_cast<double>(light) / full, 3.0, 0.3);
  EXPECT_GT(light + full, 3.5 * full);
  // Same picture width, four copies side by side: each copy is drawn at half the scale.
  EXPECT_NEAR(static_cast<double>(full) / one_full, 0.25, 0.04);
  // The embedding is the bottom-left copy (y up: larger image rows are lower).
  EXPECT_LT(fx, lx);
  EXPECT_GT(fy, ly);
  // Its tile outline is drawn in full colour, the others lighter.
  const PixelFrame fr = find_tile(four);
  ASSERT_GT(fr.count, 500);
  EXPECT_LT(fr.x1, four.w / 2 + 10);
  EXPECT_GT(fr.y0, four.h / 2 - 10);
}

namespace {
// Cairo keeps font caches (through fontconfig) for the life of the process; release them at the
// end so leak checkers (ORB_SANITIZE builds) report only real leaks.
class CairoStaticData : public ::testing::Environment {
public:
  void TearDown() override { cairo_debug_reset_static_data(); }
};
const auto* const kCairoEnv = ::testing::AddGlobalTestEnvironment(new CairoStaticData);
}  // namespace

// Fontconfig (used by Cairo's text) leaks a few hundred bytes of its own once per process; tell
// LeakSanitizer, when present, not to count them. Without a sanitizer this hook is never called.
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
