// The plane pictures' rasterizer (analysis/plane_raster.h) and the PNG path built on it: a mesh
// covers every pixel centre inside it exactly once, stamps move a raster exactly where their map
// says, the new tile/tiling PNGs agree with the Cairo path fills they replace, and a tiling's
// images land where the group's isometries put them.
#include <gtest/gtest.h>

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "orbifold/analysis/image.h"
#include "orbifold/core/warped_grid.h"
#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/plane_raster.h"
#include "orbifold/analysis/png_encode.h"
#include "orbifold/analysis/render.h"
#include "orbifold/core/errors.h"
#include "orbifold/groups/group.h"
#include "orbifold/groups/group_elements.h"
#include "test_helpers.h"

namespace {

using orb::ClassRaster;

// n x n cells of [x0, x0 + n h]^2 (device units), two faces per cell, interior vertices jittered
// by up to `jitter` cells (0: vertices and diagonals through pixel centres and pixel corners).
void grid(int n, double x0, double h, double jitter, unsigned seed, std::vector<double>& P, orb::RowMat3i& F) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  P.assign(2 * (n + 1) * (n + 1), 0.0);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const bool inner = i > 0 && j > 0 && i < n && j < n;
      P[2 * (j * (n + 1) + i)] = x0 + h * (i + (inner ? u(rng) : 0.0));
      P[2 * (j * (n + 1) + i) + 1] = x0 + h * (j + (inner ? u(rng) : 0.0));
    }
  F.resize(2 * n * n, 3);
  int f = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      if ((i + j) % 2) {
        F.row(f++) << a, b, c;
        F.row(f++) << a, c, d;
      } else {  // the other diagonal, and the other orientation: both must tile
        F.row(f++) << a, d, b;
        F.row(f++) << b, d, c;
      }
    }
}

// Covers counts: every face rasterized alone into its own raster, the counts summed.
std::vector<int> coverage(const std::vector<double>& P, const orb::RowMat3i& F, int W, int H) {
  std::vector<int> count(static_cast<size_t>(W) * H, 0);
  const std::vector<std::int64_t> Q = orb::fixed_positions(P.data(), static_cast<Eigen::Index>(P.size() / 2));
  for (int f = 0; f < F.rows(); ++f) {
    ClassRaster r(0, 0, W, H);
    orb::rasterize_faces(r, Q, F, &f, 1, 0);
    for (size_t i = 0; i < count.size(); ++i) count[i] += r.cls[i] == 0;
  }
  return count;
}

}  // namespace

TEST(PlaneRaster, MeshCoversEveryInsideCentreExactlyOnce) {
  // Vertices on pixel centres and corners (jitter 0, cells of 2 and 1.5 pixels: diagonals pass
  // through centres), and jittered meshes with faces from several pixels down to below one.
  struct Case {
    int n;
    double x0, h, jitter;
  };
  for (const Case c : {Case{10, 4.5, 2.0, 0.0}, Case{12, 3.0, 1.5, 0.0}, Case{16, 3.25, 2.5, 0.3},
                       Case{40, 2.7, 0.9, 0.35}, Case{60, 5.1, 0.6, 0.4}}) {
    std::vector<double> P;
    orb::RowMat3i F;
    grid(c.n, c.x0, c.h, c.jitter, 7, P, F);
    const int W = 48, H = 48;
    const std::vector<int> count = coverage(P, F, W, H);
    const double lo = c.x0, hi = c.x0 + c.n * c.h;
    long inside = 0, wrong = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const double cx = x + 0.5, cy = y + 0.5;
        const bool strictly_in = cx > lo && cx < hi && cy > lo && cy < hi;
        const bool out = cx < lo || cx > hi || cy < lo || cy > hi;
        const int k = count[static_cast<size_t>(y) * W + x];
        if (strictly_in) {
          ++inside;
          wrong += k != 1;
        } else if (out) {
          wrong += k != 0;
        }
      }
    EXPECT_GT(inside, 100) << "n " << c.n;
    EXPECT_EQ(wrong, 0) << "n " << c.n << " h " << c.h << " jitter " << c.jitter;
  }
}

TEST(PlaneRaster, ZeroAreaFaceCoversNothingAndLaterClassesWin) {
  const std::vector<double> P = {1, 1, 9, 1, 9, 9, 1, 9, 5, 5};
  orb::RowMat3i F(3, 3);
  F << 0, 1, 2, 0, 2, 3, 0, 4, 2;  // the last one is collinear (on the diagonal)
  const std::vector<std::int64_t> Q = orb::fixed_positions(P.data(), 5);
  ClassRaster r(0, 0, 10, 10);
  const int first[] = {0, 1};
  orb::rasterize_faces(r, Q, F, first, 2, 3);
  const int flat = 2;
  ClassRaster empty(0, 0, 10, 10);
  orb::rasterize_faces(empty, Q, F, &flat, 1, 5);
  for (auto c : empty.cls) EXPECT_EQ(c, ClassRaster::kEmpty);
  long three = 0;
  for (auto c : r.cls) three += c == 3;
  EXPECT_EQ(three, 64);  // centres 1.5 .. 8.5 on both axes
  const int second = 1;
  orb::rasterize_faces(r, Q, F, &second, 1, 4);  // upper-left half repainted
  EXPECT_EQ(r.at(2, 7), 4);
  EXPECT_EQ(r.at(7, 2), 3);
}

TEST(PlaneRaster, StampsMoveTheRasterByTheirMap) {
  // An asymmetric L shape of classes; integer translations and quarter turns about a pixel
  // corner map pixel centres onto pixel centres, so the stamp is exact there.
  ClassRaster src(10, 20, 6, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x)
      if (x == 0 || y == 3) src.cls[static_cast<size_t>(y) * 6 + x] = static_cast<std::uint16_t>(x + 6 * y);
  std::vector<std::uint32_t> palette(24);
  for (int i = 0; i < 24; ++i) palette[i] = 1000u + i;
  const int W = 64, H = 64;
  auto stamp = [&](const orb::DeviceMap& m) {
    std::vector<std::uint32_t> img(static_cast<size_t>(W) * H, 0);
    orb::stamp_raster(src, m, palette.data(), img.data(), W, W, H);
    return img;
  };
  // Translation by (7, -3).
  orb::DeviceMap shift;
  shift.t = Eigen::Vector2d(7, -3);
  // Quarter turn q -> (-q.y, q.x) + (40, 0): pixel (x, y) (centre x+.5, y+.5) goes to the pixel
  // whose centre is (40 - y - .5, x + .5), i.e. pixel (39 - y, x).
  orb::DeviceMap turn;
  turn.A << 0, -1, 1, 0;
  turn.t = Eigen::Vector2d(40, 0);
  const auto a = stamp(shift), b = stamp(turn);
  long drawn = 0;
  for (int y = src.y0; y < src.y0 + src.h; ++y)
    for (int x = src.x0; x < src.x0 + src.w; ++x) {
      const std::uint16_t c = src.at(x, y);
      const std::uint32_t want = c == ClassRaster::kEmpty ? 0u : palette[c];
      drawn += c != ClassRaster::kEmpty;
      EXPECT_EQ(a[static_cast<size_t>(y - 3) * W + (x + 7)], want) << x << "," << y;
      EXPECT_EQ(b[static_cast<size_t>(x) * W + (39 - y)], want) << x << "," << y;
    }
  EXPECT_EQ(drawn, 9);
  long na = 0, nb = 0;  // nothing else drawn
  for (auto p : a) na += p != 0;
  for (auto p : b) nb += p != 0;
  EXPECT_EQ(na, drawn);
  EXPECT_EQ(nb, drawn);
}

// ---------------------------------------------------------------------------------------------
// The PNG path against the Cairo path fills (PictureOptions::cairo_reference).

namespace {

struct Png {
  int w = 0, h = 0;
  std::vector<std::uint32_t> px;  // 0xRRGGBB
  std::uint32_t at(int x, int y) const { return px[static_cast<size_t>(y) * w + x]; }
};

/// The PNG as 0xRRGGBB pixels, read by the library's read_png (throws IOError if unreadable).
Png load(const std::string& path) {
  const orb::Image im = orb::read_png(path);
  Png p;
  p.w = im.width;
  p.h = im.height;
  p.px.reserve(im.rgb.size() / 3);
  for (size_t i = 0; i + 2 < im.rgb.size(); i += 3)
    p.px.push_back(std::uint32_t(im.rgb[i]) << 16 | std::uint32_t(im.rgb[i + 1]) << 8 | im.rgb[i + 2]);
  return p;
}

struct Agreement {
  double equal = 0;      // fraction of pixels with the same colour
  double near = 0;       // fraction whose new colour is that of a sample of the old one within `r` pixels
};

Agreement compare(const Png& old_png, const Png& new_png, int r) {
  Agreement out;
  EXPECT_EQ(old_png.w, new_png.w);
  EXPECT_EQ(old_png.h, new_png.h);
  if (old_png.w != new_png.w || old_png.h != new_png.h || old_png.px.empty()) return out;
  long equal = 0, near = 0;
  for (int y = 0; y < new_png.h; ++y)
    for (int x = 0; x < new_png.w; ++x) {
      const std::uint32_t c = new_png.at(x, y);
      if (old_png.at(x, y) == c) {
        ++equal;
        ++near;
        continue;
      }
      // Each channel within the range of the old picture's channel over the neighbourhood
      // (+-1 for rounding): the colour of a sample taken within r pixels of the centre.
      int lo[3] = {255, 255, 255}, hi[3] = {0, 0, 0};
      for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
          const int xx = x + dx, yy = y + dy;
          if (xx < 0 || yy < 0 || xx >= new_png.w || yy >= new_png.h) continue;
          const std::uint32_t o = old_png.at(xx, yy);
          for (int k = 0; k < 3; ++k) {
            const int v = static_cast<int>(o >> (16 - 8 * k) & 255);
            lo[k] = std::min(lo[k], v);
            hi[k] = std::max(hi[k], v);
          }
        }
      bool inside = true;
      for (int k = 0; k < 3; ++k) {
        const int v = static_cast<int>(c >> (16 - 8 * k) & 255);
        inside = inside && v >= lo[k] - 1 && v <= hi[k] + 1;
      }
      near += inside;
    }
  const double n = static_cast<double>(new_png.px.size());
  out.equal = equal / n;
  out.near = near / n;
  return out;
}

// A warped n x n grid of the unit square (no flips), values varying across it.
struct Warped {
  orb::RowMat2d uv;
  orb::RowMat3i F;
  Eigen::VectorXd val;
  enum Values { kRough, kSmooth, kQuadrant };
  explicit Warped(int n, Values values = kRough) {
    orb::make_warped_grid(n, uv, F);
    val.resize(F.rows());
    for (int f = 0; f < F.rows(); ++f) {
      const Eigen::Vector2d c = orb::warped_grid_cell_centre(n, f);
      const double x = c.x(), y = c.y();
      val[f] = values == kQuadrant ? (x < 0.5 && y < 0.5 ? 50.0 : 1.0)
               : values == kSmooth ? 1.0 + 0.8 * (x + y)
                                   : 1.0 + 2.2 * std::abs(std::sin(3 * x) * std::cos(5 * y));
    }
  }
};

const orb::Tile& tile442() { return orb::find_group("442").tiles[0]; }

std::vector<orb::Isometry> elements442() {
  return orb::group_elements_near(tile442(), 1.25 * std::sqrt(2.0));
}

struct Pictures {
  Png old_png, new_png;
};

Pictures draw_both(const Warped& m, const std::vector<orb::Isometry>& elements, int width, bool edges,
                   const std::string& dir) {
  orb::Picture pic;
  pic.uv = &m.uv;
  pic.F = &m.F;
  pic.face_value = m.val;
  pic.elements = elements;  // no tile outlines: only the fills are compared
  orb::PictureOptions po;
  po.width = width;
  po.draw_edges = edges;
  orb::write_picture(pic, po, dir + "/new.png", "");
  po.cairo_reference = true;
  orb::write_picture(pic, po, dir + "/old.png", "");
  return {load(dir + "/old.png"), load(dir + "/new.png")};
}

}  // namespace

TEST(PlaneRaster, TilePngMatchesCairoFills) {
  // Both sample the faces at the pixel centres; Cairo rounds each edge's crossing of a pixel row
  // to 1/256 pixel, so a centre within that of an edge can go to the other face: the pixels that
  // differ are on a boundary between two faces and take the neighbour's colour. Measured 0.9998
  // equal at 1800 faces, 0.9985 at 20K faces on a 1200-pixel picture.
  orb::test::TempDir dir("orb_plane_raster");
  for (int n : {12, 60}) {
    const Warped m(n);
    const Pictures p = draw_both(m, {}, 600, false, dir.path().string());
    const Agreement a = compare(p.old_png, p.new_png, 1);
    EXPECT_GT(a.equal, 0.998) << "n " << n;
    EXPECT_GT(a.near, 0.99999) << "n " << n;
  }
}

TEST(PlaneRaster, TilingPngMatchesCairoFills) {
  orb::test::TempDir dir("orb_plane_raster");
  const std::vector<orb::Isometry> elements = elements442();
  ASSERT_GT(elements.size(), 20u);
  // Coarse faces (several pixels each): every image is rasterized itself, as exact as the tile.
  {
    const Warped m(12);
    const Pictures p = draw_both(m, elements, 800, false, dir.path().string());
    const Agreement a = compare(p.old_png, p.new_png, 1);
    EXPECT_GT(a.equal, 0.997);
    EXPECT_GT(a.near, 0.99999);
  }
  // Faces below a pixel in the tiling (80K faces, about 100 pixels per tile): the images are
  // stamped from one raster, each pixel taking the class of the raster pixel nearest its
  // preimage (at most 0.71 pixel away), so class boundaries move by up to a pixel. With values
  // varying smoothly (about 1.5 colour bins per pixel) each pixel is then a sample within a
  // pixel of its centre; the images' borders (a value jump: the test field is not seamless)
  // are where the rest differs.
  {
    const Warped m(200, Warped::kSmooth);
    const Pictures p = draw_both(m, elements, 800, false, dir.path().string());
    const Agreement a = compare(p.old_png, p.new_png, 1);
    EXPECT_GT(a.equal, 0.6);
    EXPECT_GT(a.near, 0.999);
  }
}

namespace {

// World -> pixel map of a picture of Warped(n, kQuadrant) without outlines: x = ox + s wx,
// y = oy - s wy.
struct Frame {
  double s = 0, ox = 0, oy = 0;
  Eigen::Vector2i px(const Eigen::Vector2d& w) const {
    return {static_cast<int>(std::floor(ox + s * w.x())), static_cast<int>(std::floor(oy - s * w.y()))};
  }
};

Frame red_frame(const Png& img) {
  // The world -> pixel map from the embedding's own red quadrant: the warp keeps the lines
  // x = 0.5 and y = 0.5, so the full-colour red pixels are those with centres in [0, 0.5]^2.
  // Its colour is the top colour bin's; the colour bar (below the drawing) ends in it too, so
  // the quadrant is the connected region of it met first from the top.
  const orb::Rgb top = orb::ColourMap::distortion().bin_colour(255);
  auto ch = [](double d) { return static_cast<std::uint32_t>(static_cast<std::uint16_t>(d * 65535.0 + 0.5) >> 8); };
  const std::uint32_t red_px = ch(top.r) << 16 | ch(top.g) << 8 | ch(top.b);
  long first = -1;
  for (size_t i = 0; i < img.px.size() && first < 0; ++i)
    if (img.px[i] == red_px) first = static_cast<long>(i);
  EXPECT_GE(first, 0) << "no pixel of the top colour bin";
  int x0 = 1 << 30, x1 = -1, y0 = 1 << 30, y1 = -1;
  long red_count = 0;
  if (first >= 0) {
    std::vector<char> seen(img.px.size(), 0);
    std::vector<long> stack = {first};
    seen[first] = 1;
    while (!stack.empty()) {
      const long i = stack.back();
      stack.pop_back();
      const int x = static_cast<int>(i % img.w), y = static_cast<int>(i / img.w);
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
      ++red_count;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= img.w || ny[k] >= img.h) continue;
        const long j = static_cast<long>(ny[k]) * img.w + nx[k];
        if (!seen[j] && img.px[j] == red_px) {
          seen[j] = 1;
          stack.push_back(j);
        }
      }
    }
  }
  EXPECT_GT(x1 - x0, 30);
  // A solid square: every pixel of its box is red.
  EXPECT_EQ(red_count, static_cast<long>(x1 - x0 + 1) * (y1 - y0 + 1));
  EXPECT_NEAR(x1 - x0, y1 - y0, 1);
  Frame f;
  f.s = (x1 - x0 + 1) / 0.5;  // pixels per unit
  f.ox = x0;
  f.oy = y1 + 1;
  return f;
}

orb::Picture quadrant_picture(const Warped& m, const std::vector<orb::Isometry>& elements) {
  orb::Picture pic;
  pic.uv = &m.uv;
  pic.F = &m.F;
  pic.face_value = m.val;
  pic.elements = elements;  // no tile outlines: nothing drawn over the faces
  return pic;
}

}  // namespace

TEST(PlaneRaster, TilingImagesLandWhereTheIsometriesPutThem) {
  // Faces far below a pixel (stamped images); the value marks one quadrant of the tile (dark
  // red), which no rotation of the 442 group maps onto itself. At the centre of each quadrant
  // and under every element g, the pixel at g(p) has the quadrant's colour (full on the
  // embedding itself, lighter on the other images).
  orb::test::TempDir dir("orb_plane_raster");
  const Warped m(300, Warped::kQuadrant);
  const std::vector<orb::Isometry> elements = elements442();
  const orb::Picture pic = quadrant_picture(m, elements);
  orb::PictureOptions po;
  po.width = 900;
  orb::write_picture(pic, po, dir.path().string() + "/tiling.png", "");
  const Png img = load(dir.path().string() + "/tiling.png");
  const Frame fr = red_frame(img);
  ASSERT_GT(fr.s, 60);
  auto colour_at = [&](const Eigen::Vector2d& w) {
    const Eigen::Vector2i p = fr.px(w);
    return img.at(p.x(), p.y());
  };
  // Reference colours from the embedding itself.
  const std::uint32_t red = colour_at({0.25, 0.25}), pale = colour_at({0.75, 0.75});
  ASSERT_NE(red, pale);
  ASSERT_EQ(colour_at({0.75, 0.25}), pale);
  ASSERT_EQ(colour_at({0.25, 0.75}), pale);
  std::uint32_t light_red = 0, light_pale = 0;
  long checked = 0;
  for (const orb::Isometry& g : elements) {
    if (g.distance(orb::Isometry::identity()) < 1e-12) continue;
    for (const Eigen::Vector2d q : {Eigen::Vector2d(0.25, 0.25), Eigen::Vector2d(0.75, 0.25),
                                    Eigen::Vector2d(0.25, 0.75), Eigen::Vector2d(0.75, 0.75)}) {
      const bool is_red = q.x() < 0.5 && q.y() < 0.5;
      const std::uint32_t c = colour_at(g(q));
      std::uint32_t& want = is_red ? light_red : light_pale;
      if (want == 0) want = c;  // the first image fixes the lighter colour
      EXPECT_EQ(c, want) << "image of (" << q.transpose() << ") under A = " << g.A.row(0) << "; "
                         << g.A.row(1) << ", t = " << g.t.transpose();
      ++checked;
    }
  }
  EXPECT_EQ(checked, 4 * static_cast<long>(elements.size() - 1));
  EXPECT_NE(light_red, light_pale);
  EXPECT_NE(light_red, red);  // lighter, not the embedding's own colour
  // The lighter red is the full red a quarter of the way to white.
  const int rr = red >> 16 & 255, lr = light_red >> 16 & 255, rg = red >> 8 & 255, lg = light_red >> 8 & 255;
  EXPECT_NEAR(lr, rr + 0.25 * (255 - rr), 1.5);
  EXPECT_NEAR(lg, rg + 0.25 * (255 - rg), 1.5);
}

TEST(PlaneRaster, StampedImagesLeaveNoCrackAlongTheirSeams) {
  // Six translated copies of the unit square (faces below a pixel: stamped) fill [0, 3] x [0, 2]:
  // every pixel inside it is painted, none left white along the seams between the copies (the
  // seam x = 2 is between two copies both moved by a fraction of a pixel).
  orb::test::TempDir dir("orb_plane_raster");
  const Warped m(300, Warped::kQuadrant);
  std::vector<orb::Isometry> elements = {orb::Isometry::identity()};
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 3; ++i)
      if (i || j) elements.push_back(orb::Isometry::translation(Eigen::Vector2d(i, j)));
  const orb::Picture pic = quadrant_picture(m, elements);
  // Widths at which the copies are not a whole number of pixels apart (at 424 and 601 the
  // nearest-pixel stamps alone left cracks one pixel wide along x = 2).
  for (int width : {406, 424, 601, 733}) {
    orb::PictureOptions po;
    po.width = width;
    orb::write_picture(pic, po, dir.path().string() + "/four.png", "");
    const Png img = load(dir.path().string() + "/four.png");
    const Frame fr = red_frame(img);
    ASSERT_GT(fr.s, 100);
    const Eigen::Vector2i lo = fr.px({0, 2}), hi = fr.px({3, 0});
    long white = 0, inside = 0;
    // The frame is read off a quadrant to a pixel, so 3 units away it is good to a few pixels:
    // the outer border (where stamps may erode by half a pixel) is left out by 8 pixels.
    for (int y = lo.y() + 8; y <= hi.y() - 8; ++y)
      for (int x = lo.x() + 8; x <= hi.x() - 8; ++x) {
        ++inside;
        white += img.at(x, y) == 0xffffffu;
      }
    EXPECT_GT(inside, 50000);
    EXPECT_EQ(white, 0) << "width " << width;
  }
}

TEST(PngEncode, DecodesToTheSamePixels) {
  // Random colours, runs and a one-pixel-wide image: Cairo's (libpng's) decoder reads back
  // every pixel; a file that cannot be written is an IOError naming the final name.
  orb::test::TempDir dir("orb_png_encode");
  std::mt19937 rng(3);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{37, 21}, {1, 5}, {300, 2}}) {
    const int stride = w + 3;
    std::vector<std::uint32_t> px(static_cast<size_t>(stride) * h);
    for (auto& p : px) p = rng() % 4 == 0 ? 0xff102030u : (0xff000000u | (rng() & 0xffffffu));
    const std::string path = dir.path().string() + "/e.png";
    orb::detail::write_png_rgb(path, "e.png", px.data(), stride, w, h);
    const Png back = load(path);
    ASSERT_EQ(back.w, w);
    ASSERT_EQ(back.h, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) ASSERT_EQ(back.at(x, y), px[static_cast<size_t>(y) * stride + x] & 0xffffffu) << x << "," << y;
  }
  const std::vector<std::uint32_t> one(4, 0);
  const std::string msg = orb::test::message_of<orb::IOError>(
      [&] { orb::detail::write_png_rgb(dir.path().string() + "/no/such/dir/x.png", "x.png", one.data(), 2, 2, 2); });
  EXPECT_NE(msg.find("x.png"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------------------------
// Edges drawn into the pixels (draw_segments) against Cairo's stroke of them.

namespace {

// Darkness of a white image after drawing: sum over pixels and channels of (255 - v) / 255 / 3.
double ink(const std::vector<std::uint32_t>& px) {
  double s = 0;
  for (std::uint32_t p : px)
    for (int k = 0; k < 3; ++k) s += (255 - static_cast<int>(p >> (8 * k) & 255)) / 255.0 / 3;
  return s;
}

// Per-pixel channel difference statistics of two pictures of the same size.
struct Difference {
  double mean = 0;   // mean |difference| per channel, in 1/255
  double within = 0; // fraction of pixels whose channels all differ by at most `tol`
  int max = 0;
};

Difference difference(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b, int tol) {
  Difference d;
  EXPECT_EQ(a.size(), b.size());
  if (a.size() != b.size() || a.empty()) return d;
  long within = 0;
  double sum = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    int m = 0;
    for (int k = 0; k < 3; ++k) {
      const int e = std::abs(static_cast<int>(a[i] >> (8 * k) & 255) - static_cast<int>(b[i] >> (8 * k) & 255));
      sum += e;
      m = std::max(m, e);
    }
    within += m <= tol;
    d.max = std::max(d.max, m);
  }
  d.mean = sum / (3.0 * a.size());
  d.within = static_cast<double>(within) / a.size();
  return d;
}

// Segments stroked by Cairo as one path (butt caps), on a white RGB24 surface.
std::vector<std::uint32_t> cairo_segments(const std::vector<double>& P, const std::vector<std::uint64_t>& seg,
                                          double width, double alpha, int W, int H) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H);
  cairo_t* cr = cairo_create(s);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_new_path(cr);
  for (std::uint64_t e : seg) {
    const size_t a = e >> 32, b = e & 0xffffffffu;
    cairo_move_to(cr, P[2 * a], P[2 * a + 1]);
    cairo_line_to(cr, P[2 * b], P[2 * b + 1]);
  }
  cairo_set_line_width(cr, width);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  cairo_set_source_rgba(cr, 0, 0, 0, alpha);
  cairo_stroke(cr);
  cairo_destroy(cr);
  cairo_surface_flush(s);
  std::vector<std::uint32_t> out;
  const int stride = cairo_image_surface_get_stride(s) / 4;
  const auto* d = reinterpret_cast<const std::uint32_t*>(cairo_image_surface_get_data(s));
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) out.push_back(d[static_cast<size_t>(y) * stride + x] & 0xffffffu);
  cairo_surface_destroy(s);
  return out;
}

std::vector<std::uint32_t> raster_segments(const std::vector<double>& P, const std::vector<std::uint64_t>& seg,
                                           double width, double alpha, int W, int H) {
  std::vector<std::uint32_t> px(static_cast<size_t>(W) * H, 0xffffffu);
  orb::draw_segments(P.data(), seg.data(), seg.size(), width, 0x000000u, alpha, px.data(), W, W, H);
  return px;
}

std::vector<std::uint64_t> grid_edges(const orb::RowMat3i& F) {
  std::vector<std::uint64_t> e;
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t u = F(f, k), v = F(f, (k + 1) % 3);
      e.push_back(std::min(u, v) << 32 | std::max(u, v));
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  return e;
}

}  // namespace

TEST(PlaneRaster, SegmentsGetTheirWidthTimesLengthOfInk) {
  const int W = 64, H = 64;
  // Horizontal, vertical, diagonal and steep segments, ends off the pixel grid; alpha 1.
  const std::vector<std::array<double, 4>> cases = {
      {5.3, 20.5, 50.7, 20.5}, {30.25, 4.1, 30.25, 60.3}, {6.2, 7.9, 55.1, 57.3}, {40.4, 3.3, 47.9, 61.2}, {8, 8, 9.5, 9}};
  for (const auto& c : cases)
    for (double w : {0.6, 1.0, 1.7}) {
      const std::vector<double> P = {c[0], c[1], c[2], c[3]};
      const std::vector<std::uint64_t> seg = {1};  // vertices 0 -> 1
      const double len = std::hypot(c[2] - c[0], c[3] - c[1]);
      const double got = ink(raster_segments(P, seg, w, 1.0, W, H));
      // Each pixel rounds to 1/255: up to half of that per touched pixel (about 3 (w + 1) per unit length).
      EXPECT_NEAR(got, w * len, 0.02 * w * len + 3 * (w + 1) * (len + 2) / 510) << c[0] << "," << c[1] << " w " << w;
      const double cairo_ink = ink(cairo_segments(P, seg, w, 1.0, W, H));
      EXPECT_NEAR(got, cairo_ink, 0.05 * cairo_ink) << c[0] << "," << c[1] << " w " << w;
    }
}

TEST(PlaneRaster, MeshEdgesLookLikeCairosStroke) {
  // The edges of a jittered grid (cells of 3 to 12 pixels: the picture draws edges from 2 pixels
  // on) at the picture's line width and its alpha for that edge length (0.08 per pixel, at most
  // 0.6): about the same ink as Cairo's antialiased stroke of the same path, and per pixel close
  // to it. Coverages of overlapping segments combine as independent ones (1 - prod (1 - c)),
  // near the union Cairo fills. Measured: ink -4 .. -1 %, mean difference 0.5-1.4 / 255, max 12-28.
  for (double h : {3.0, 6.0, 12.0}) {
    const int n = static_cast<int>(180 / h), W = 200, H = 200;
    std::vector<double> P;
    orb::RowMat3i F;
    grid(n, 10, h, 0.3, 7, P, F);
    const std::vector<std::uint64_t> seg = grid_edges(F);
    const double alpha = std::min(0.6, 0.08 * h);
    const std::vector<std::uint32_t> a = cairo_segments(P, seg, 0.6, alpha, W, H);
    const std::vector<std::uint32_t> b = raster_segments(P, seg, 0.6, alpha, W, H);
    const Difference d = difference(a, b, 16);
    EXPECT_NEAR(ink(b), ink(a), 0.05 * ink(a)) << "h " << h;
    EXPECT_LT(d.mean, 1.5) << "h " << h;
    EXPECT_GT(d.within, 0.995) << "h " << h;
    EXPECT_LE(d.max, 40) << "h " << h;
  }
}

TEST(PlaneRaster, TilePngWithEdgesLooksLikeTheCairoPicture) {
  // The whole tile picture with its edges (the default below max_edge_faces when they are 2
  // pixels and longer) against the Cairo picture (cairo_reference: antialiased fills and strokes),
  // in one flat colour so that the fills agree but along the mesh border and only the edges
  // differ: by a fraction of the edge's alpha. Measured: mean 0.3-1.0 / 255, max 16-17.
  orb::test::TempDir dir("orb_plane_raster");
  for (int n : {30, 100}) {
    Warped m(n);
    m.val.resize(0);
    const Pictures p = draw_both(m, {}, 600, true, dir.path().string());
    const Difference d = difference(p.old_png.px, p.new_png.px, 16);
    EXPECT_LT(d.mean, 1.5) << "n " << n;
    EXPECT_GT(d.within, 0.999) << "n " << n;
  }
}
