#include "orbifold/analysis/symmetric_pattern.h"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include "orbifold/core/errors.h"
#include "orbifold/core/name_table.h"
#include "orbifold/groups/group_elements.h"

namespace orb {

namespace {
constexpr NameEntry<PatternKind> kPatternNames[] = {
    {PatternKind::Stripes, "stripes"},   {PatternKind::Squares, "squares"}, {PatternKind::Triangles, "triangles"},
    {PatternKind::Hexagons, "hexagons"}, {PatternKind::Checker, "checker"}, {PatternKind::Image, "image"}};
}  // namespace

ORB_DEFINE_NAME_TABLE(PatternKind, "pattern", kPatternNames, all_pattern_kinds)
PatternKind pattern_kind_from_string(const std::string& s) { return value_of<PatternKind>(s); }

GroupFrame group_frame(const WallpaperGroup& group, const Tile& tile) {
  GroupFrame fr;
  if (tile.vertices.empty()) throw ConfigError("pattern: the tile has no vertices");
  fr.origin = tile.vertices[0].pos;
  const std::vector<Role> marks = group.marks();
  if (!marks.empty())
    for (const TileVertex& v : tile.vertices)
      if (v.role == marks[0].name) {
        fr.origin = v.pos;
        break;
      }
  double diam = 0;
  for (const auto& a : tile.vertices)
    for (const auto& b : tile.vertices) diam = std::max(diam, (a.pos - b.pos).norm());
  const std::vector<Isometry> E = group_elements_near(tile, 4.0 * diam);
  std::vector<Eigen::Vector2d> translations;
  for (const Isometry& g : E) {
    if ((g.A - Eigen::Matrix2d::Identity()).norm() < 1e-9) {
      if (g.t.norm() > 1e-9 * diam) translations.push_back(g.t);
      continue;
    }
  }
  for (const Isometry& g : E) {
    bool have = false;
    for (const Isometry& c : fr.cosets) have = have || (c.A - g.A).norm() < 1e-9;
    if (!have) fr.cosets.push_back(g);
  }
  std::sort(translations.begin(), translations.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.squaredNorm() < b.squaredNorm(); });
  if (translations.empty()) throw ConfigError("pattern: the tile's side maps generate no translation");
  Eigen::Vector2d e1 = translations[0], e2 = Eigen::Vector2d::Zero();
  for (const auto& t : translations)
    if (std::abs(e1.x() * t.y() - e1.y() * t.x()) > 1e-9 * e1.squaredNorm()) {
      e2 = t;
      break;
    }
  if (e2.isZero()) throw ConfigError("pattern: the tile's translations do not span the plane");
  if (e1.dot(e2) < 0) e2 += e1;  // keeps the basis; angle at most 90 degrees
  if (e1.x() * e2.y() - e1.y() * e2.x() < 0) std::swap(e1, e2);
  fr.lattice.col(0) = e1;
  fr.lattice.col(1) = e2;
  return fr;
}

bool PatternOptions::valid(std::string* why) const {
  const auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (scale < 1 || scale > 1000) return fail("scale must be an integer from 1 to 1000, found " + std::to_string(scale));
  if (kind == PatternKind::Image && image.empty()) return fail("pattern image: no PNG file given");
  if (kind != PatternKind::Image && !image.empty()) return fail("an image file is given but the pattern is " + std::string(to_string(kind)));
  return true;
}

SymmetricPattern::SymmetricPattern(GroupFrame frame, const PatternOptions& options)
    : frame_(std::move(frame)), options_(options) {
  std::string why;
  if (!options_.valid(&why)) throw InputError("invalid pattern options: " + why);
  if (options_.kind == PatternKind::Image) image_ = read_png(options_.image);
  if (frame_.cosets.empty()) frame_.cosets.push_back(Isometry::identity());
}

Eigen::Vector2d SymmetricPattern::texture_coordinates(const Eigen::Vector2d& x) const {
  return frame_.lattice.inverse() * (x - frame_.origin);
}

namespace {
const Rgb kCream{0.96, 0.93, 0.84}, kBlue{0.16, 0.33, 0.58}, kRed{0.80, 0.32, 0.20}, kInk{0.10, 0.10, 0.14};
double frac(double v) { return v - std::floor(v); }
double border(double f) { return std::min(f, 1 - f); }
}  // namespace

Rgb SymmetricPattern::motif(const Eigen::Vector2d& x) const {
  const Eigen::Vector2d st = texture_coordinates(x) * static_cast<double>(options_.scale);
  const double a = st.x(), b = st.y(), fa = frac(a), fb = frac(b);
  switch (options_.kind) {
    case PatternKind::Stripes: {
      const double w = 0.5 + 0.5 * std::cos(2 * M_PI * a);
      return mix(kCream, kBlue, std::clamp((w - 0.5) * 4 + 0.5, 0.0, 1.0));
    }
    case PatternKind::Checker:  // two cells per period along each lattice direction: stays periodic
      return ((static_cast<long>(std::floor(2 * a)) + static_cast<long>(std::floor(2 * b))) & 1) ? kBlue : kCream;
    case PatternKind::Squares: {
      if (std::min(border(fa), border(fb)) < 0.05) return kInk;
      const double r = std::hypot(fa - 0.5, fb - 0.5) / std::sqrt(0.5);
      return mix(kRed, kCream, r);
    }
    case PatternKind::Triangles: {
      if (std::min({border(fa), border(fb), border(frac(a + b))}) < 0.04) return kInk;
      return fa + fb < 1 ? kBlue : kCream;
    }
    case PatternKind::Hexagons: {
      // Voronoi cells of the scaled lattice points: borders where the two nearest are equidistant.
      const Eigen::Matrix2d& L = frame_.lattice;
      const Eigen::Vector2d Y = L * st;
      double d1 = 1e300, d2 = 1e300;
      for (int i = -1; i <= 2; ++i)
        for (int j = -1; j <= 2; ++j) {
          const double d = (Y - L * Eigen::Vector2d(std::floor(a) + i, std::floor(b) + j)).norm();
          if (d < d1) {
            d2 = d1;
            d1 = d;
          } else if (d < d2) {
            d2 = d;
          }
        }
      const double unit = L.col(0).norm();
      if ((d2 - d1) / unit < 0.06) return kInk;
      return mix(kRed, kCream, std::clamp(d1 / (0.58 * unit), 0.0, 1.0));
    }
    case PatternKind::Image:
      return sample_repeating(image_, Eigen::Vector2d(fa, fb));
  }
  return kCream;
}

Rgb SymmetricPattern::colour(const Eigen::Vector2d& x) const {
  // Average over one element per coset of the translations: the motif is lattice periodic, so
  // the average is the same for any choice of representatives and is invariant under the group.
  Rgb sum{0, 0, 0};
  for (const Isometry& g : frame_.cosets) {
    const Rgb c = motif(g.inverse()(x));
    sum.r += c.r;
    sum.g += c.g;
    sum.b += c.b;
  }
  const double n = static_cast<double>(frame_.cosets.size());
  return {sum.r / n, sum.g / n, sum.b / n};
}

Image SymmetricPattern::texture(int width, int height) const {
  if (width <= 0 || height <= 0 || width > 16384 || height > 16384)
    throw InputError("pattern texture: size must be 1..16384 pixels, found " + std::to_string(width) + " x " +
                     std::to_string(height));
  Image r(width, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const Eigen::Vector2d tc((i + 0.5) / width, 1 - (j + 0.5) / height);
      r.set(i, j, colour(frame_.origin + frame_.lattice * tc));
    }
  return r;
}

}  // namespace orb
