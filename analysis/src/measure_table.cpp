#include "orbifold/analysis/measure_table.h"
#include <cmath>
#include <limits>
#include "orbifold/core/distortion.h"
#include "orbifold/core/name_table.h"

namespace orb {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// s1 >= s2 are the singular values of J. Descriptions are README table cells (no '|'). Flipped
// faces (det J < 0) give NaN area_log and inf symmetric_dirichlet; conformal stays s1 / s2
// (orientation-blind: flips are counted apart); zero-area faces give inf conformal. |J^-1|_F^2 = |J|_F^2 / det^2 for a 2 by 2 matrix.
}  // namespace

const std::vector<MeasureDef>& measure_table() {
  static const std::vector<MeasureDef> table = {
      {"conformal", [](const FaceMap& f) { return conformal_distortion(f.J); },
       "K = s1 / s2 (1 for a similarity; inf if degenerate; blind to orientation: flips are counted apart)"},
      {"area_log", [](const FaceMap& f) { return f.det > 0 ? std::log(f.det * f.area_scale) : kNaN; },
       "log of the UV / 3D area ratio, both normalized by their totals (0: equiareal)"},
      {"dirichlet", [](const FaceMap& f) { return f.J.squaredNorm(); }, "s1^2 + s2^2, the squared Frobenius norm of J (2 for an isometry)"},
      {"lscm", [](const FaceMap& f) { return std::pow(f.J(0, 0) - f.J(1, 1), 2) + std::pow(f.J(0, 1) + f.J(1, 0), 2); },
       "(J00 - J11)^2 + (J01 + J10)^2 (0 for a similarity; the shape fix's energy)"},
      {"symmetric_dirichlet",
       [](const FaceMap& f) { return f.J.allFinite() && f.det > 0 ? f.J.squaredNorm() * (1 + 1 / (f.det * f.det)) : kInf; },
       "s1^2 + s2^2 + 1/s1^2 + 1/s2^2 (4 for an isometry; inf if degenerate or flipped)"},
  };
  return table;
}

int measure_index(const std::string& name) {
  const auto& t = measure_table();
  return static_cast<int>(&find_named(t, name, "measure") - t.data());
}

}  // namespace orb
