// Group-invariant patterns: P(g x) = P(x) for every side map and nearby element of every group's
// tile and every motif, the lattice and cosets of the frame, the symmetrized image and its texture.
#include <gtest/gtest.h>
#include <random>
#include "orbifold/analysis/symmetric_pattern.h"
#include "orbifold/core/errors.h"
#include "orbifold/groups/group_elements.h"
#include "../test_helpers.h"

using namespace orb;

namespace {

double diff(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}

std::vector<Eigen::Vector2d> points_near(const Tile& t, int n, unsigned seed) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  double r = 0;
  for (const auto& v : t.vertices) c += v.pos / static_cast<double>(t.vertices.size());
  for (const auto& v : t.vertices) r = std::max(r, (v.pos - c).norm());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < n; ++i) out.push_back(c + 1.5 * r * Eigen::Vector2d(U(rng), U(rng)));
  return out;
}

}  // namespace

TEST(SymmetricPattern, KindNamesRoundTrip) {
  for (PatternKind k : all_pattern_kinds()) EXPECT_EQ(pattern_kind_from_string(to_string(k)), k);
  EXPECT_THROW(pattern_kind_from_string("zigzag"), InputError);
  PatternOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why));
  o.scale = 0;
  EXPECT_FALSE(o.valid(&why));
  o.scale = 2;
  o.kind = PatternKind::Image;
  EXPECT_FALSE(o.valid(&why));  // no file
}

TEST(SymmetricPattern, FrameHasTheGroupsLatticeAndPointGroup) {
  for (const WallpaperGroup& g : builtin_groups()) {
    const Tile& t = g.tiles[0];
    const GroupFrame fr = group_frame(g, t);
    EXPECT_EQ(static_cast<int>(fr.cosets.size()), g.point_group_order) << g.conway;
    EXPECT_GT(fr.lattice.determinant(), 0) << g.conway;
    EXPECT_GE(fr.lattice.col(0).dot(fr.lattice.col(1)), -1e-12) << g.conway;
    // Both basis vectors are translations of the group: found among its elements.
    const std::vector<Isometry> E = group_elements_near(t, 4.0 * fr.lattice.norm());
    for (int c = 0; c < 2; ++c) {
      bool found = false;
      for (const Isometry& e : E)
        found = found || ((e.A - Eigen::Matrix2d::Identity()).norm() < 1e-9 && (e.t - fr.lattice.col(c)).norm() < 1e-9);
      EXPECT_TRUE(found) << g.conway << " basis vector " << c;
    }
    // No shorter translation exists (the basis is reduced).
    for (const Isometry& e : E)
      if ((e.A - Eigen::Matrix2d::Identity()).norm() < 1e-9 && e.t.norm() > 1e-9)
        EXPECT_GE(e.t.norm(), fr.lattice.col(0).norm() - 1e-9) << g.conway;
  }
}

TEST(SymmetricPattern, EveryMotifIsInvariantUnderEveryGroup) {
  for (const WallpaperGroup& g : builtin_groups()) {
    const Tile& t = g.tiles[0];
    const GroupFrame fr = group_frame(g, t);
    std::vector<Isometry> maps;
    for (const TileSide& s : t.sides) maps.push_back(s.g);
    const std::vector<Isometry> E = group_elements_near(t, 1.0);
    for (size_t i = 0; i < E.size() && i < 12; ++i) maps.push_back(E[i]);
    for (PatternKind k : all_pattern_kinds()) {
      if (k == PatternKind::Image) continue;
      PatternOptions o;
      o.kind = k;
      o.scale = 3;
      const SymmetricPattern p(fr, o);
      double worst = 0;
      for (const Eigen::Vector2d& x : points_near(t, 150, 7))
        for (const Isometry& m : maps) worst = std::max(worst, diff(p.colour(x), p.colour(m(x))));
      EXPECT_LT(worst, 1e-9) << g.conway << " " << to_string(k);
      // Lattice periodic: the texture's unit square tiles the plane.
      double periodic = 0;
      for (const Eigen::Vector2d& x : points_near(t, 50, 8))
        periodic = std::max({periodic, diff(p.colour(x), p.colour(x + fr.lattice.col(0))),
                             diff(p.colour(x), p.colour(x + fr.lattice.col(1)))});
      EXPECT_LT(periodic, 1e-9) << g.conway << " " << to_string(k);
    }
  }
}

TEST(SymmetricPattern, ImageIsSymmetrizedAndItsTextureTilesUnderTheGroup) {
  test::TempDir dir("orb_pattern_image");
  // A smooth, asymmetric image: a colour gradient with one bump.
  Image img;
  img.width = 64;
  img.height = 48;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const double u = (x + 0.5) / img.width, v = (y + 0.5) / img.height;
      const double bump = std::exp(-20 * ((u - 0.3) * (u - 0.3) + (v - 0.6) * (v - 0.6)));
      img.rgb.push_back(static_cast<std::uint8_t>(255 * (0.5 + 0.5 * std::sin(2 * M_PI * u))));
      img.rgb.push_back(static_cast<std::uint8_t>(255 * (0.5 + 0.4 * std::cos(2 * M_PI * v))));
      img.rgb.push_back(static_cast<std::uint8_t>(255 * bump));
    }
  const std::string path = (dir.path() / "motif.png").string();
  write_png(img, path);
  const Image back = read_png(path);
  ASSERT_EQ(back.width, 64);
  ASSERT_EQ(back.height, 48);
  EXPECT_EQ(back.rgb, img.rgb);
  for (const char* name : {"442", "632", "333", "*632", "2222"}) {
    const WallpaperGroup& g = find_group(name);
    PatternOptions o;
    o.kind = PatternKind::Image;
    o.image = path;
    o.scale = 1;
    const SymmetricPattern p(group_frame(g, g.tiles[0]), o);
    const Image tex = p.texture(256, 256);
    double worst = 0, tex_worst = 0;
    for (const Eigen::Vector2d& x : points_near(g.tiles[0], 200, 3))
      for (const TileSide& s : g.tiles[0].sides) {
        worst = std::max(worst, diff(p.colour(x), p.colour(s.g(x))));
        // Sampled through the texture (bilinear, period 1): equal up to the texture's resolution.
        const auto tex_at = [&](const Eigen::Vector2d& y) {
          Eigen::Vector2d uv = p.texture_coordinates(y);
          uv = uv.array() - uv.array().floor();
          const double px = uv.x() * tex.width - 0.5, py = (1 - uv.y()) * tex.height - 0.5;
          const int x0 = std::clamp(static_cast<int>(std::lround(px)), 0, tex.width - 1);
          const int y0 = std::clamp(static_cast<int>(std::lround(py)), 0, tex.height - 1);
          return tex.at(x0, y0);
        };
        tex_worst = std::max(tex_worst, diff(tex_at(x), tex_at(s.g(x))));
      }
    EXPECT_LT(worst, 1e-9) << name;
    EXPECT_LT(tex_worst, 0.1) << name;  // nearest texel of a smooth image, 256 texels per period
  }
  EXPECT_THROW(read_png((dir.path() / "missing.png").string()), IOError);
}
