// The sequential colour map of the pictures and the colour arithmetic around it.
#include "orbifold/analysis/colour_map.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "orbifold/core/errors.h"

namespace orb {

Rgb lab_to_srgb(double L, double a, double b) {
  const double fy = (L + 16.0) / 116.0, fx = fy + a / 500.0, fz = fy - b / 200.0;
  auto finv = [](double f) {
    const double d = 6.0 / 29.0;
    return f > d ? f * f * f : 3.0 * d * d * (f - 4.0 / 29.0);
  };
  const double X = 0.95047 * finv(fx), Y = finv(fy), Z = 1.08883 * finv(fz);
  const double lin[3] = {3.2404542 * X - 1.5371385 * Y - 0.4985314 * Z,
                         -0.9692660 * X + 1.8760108 * Y + 0.0415560 * Z,
                         0.0556434 * X - 0.2040259 * Y + 1.0572252 * Z};
  double out[3];
  for (int k = 0; k < 3; ++k) {
    const double c = std::clamp(lin[k], 0.0, 1.0);
    out[k] = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  }
  return {std::clamp(out[0], 0.0, 1.0), std::clamp(out[1], 0.0, 1.0), std::clamp(out[2], 0.0, 1.0)};
}

double luminance(const Rgb& c) {
  auto lin = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
}

Rgb mix(const Rgb& a, const Rgb& b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b)};
}

double normalized(double v, double lo, double hi) {
  if (std::isnan(v)) return 0.0;
  return std::clamp((v - lo) / (hi - lo), 0.0, 1.0);
}

// Built in CIE LCh: lightness falls linearly (equal steps of the value look like equal steps),
// the hue turns from a pale cream through orange to a dark red and the chroma rises from almost
// grey to strong over the first part of the range.
ColourMap::ColourMap(int bins) : bins_(bins) {
  if (bins < 2 || bins > 65536) throw InputError("colour map: bins must be in [2, 65536], got " + std::to_string(bins));
  const double pi = 3.14159265358979323846;
  table_.resize(bins);
  for (int i = 0; i < bins; ++i) {
    const double s = static_cast<double>(i) / (bins - 1);
    const double L = 97.0 - 72.0 * s;
    const double C = 7.0 + 55.0 * std::sin(0.5 * pi * std::min(1.0, s / 0.55));
    const double h = (88.0 - 52.0 * s) * pi / 180.0;
    table_[i] = lab_to_srgb(L, C * std::cos(h), C * std::sin(h));
  }
}

int ColourMap::bin(double t) const {
  if (std::isnan(t)) return 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::min(bins_ - 1, static_cast<int>(t * (bins_ - 1) + 0.5));
}

Rgb ColourMap::at(double t) const { return table_[bin(t)]; }

Rgb ColourMap::bin_colour(int i) const { return table_[std::clamp(i, 0, bins_ - 1)]; }

const ColourMap& ColourMap::distortion() {
  static const ColourMap m(256);
  return m;
}

namespace {
const Rgb kSeams[] = {{0.12, 0.40, 0.80}, {0.10, 0.62, 0.25}, {0.55, 0.30, 0.78}, {0.00, 0.70, 0.78},
                      {0.88, 0.30, 0.72}, {0.45, 0.55, 0.05}, {0.30, 0.22, 0.55}, {0.05, 0.45, 0.45}};
const Rgb kMarks[] = {{0.98, 0.82, 0.10}, {0.10, 0.85, 0.95}, {0.60, 0.95, 0.20},
                      {1.00, 0.45, 0.85}, {1.00, 1.00, 1.00}, {0.35, 0.35, 0.35}};
}  // namespace

int seam_colour_count() { return static_cast<int>(std::size(kSeams)); }
int mark_colour_count() { return static_cast<int>(std::size(kMarks)); }
Rgb seam_colour(int i) { return kSeams[std::max(0, i) % seam_colour_count()]; }
Rgb mirror_colour() { return {0.15, 0.15, 0.15}; }
Rgb mark_colour(int k) { return kMarks[std::max(0, k) % mark_colour_count()]; }

}  // namespace orb
