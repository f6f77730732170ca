#include "orbifold/analysis/histogram.h"
#include <cmath>
#include <string>
#include "orbifold/core/errors.h"

namespace orb {

Histogram histogram(const Eigen::VectorXd& values, int bins, double lo, double hi, const Eigen::VectorXd& weights) {
  if (bins < 1) throw InputError("histogram: bins must be >= 1 (got " + std::to_string(bins) + ")");
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) throw InputError("histogram: needs finite lo < hi");
  if (weights.size() != 0 && weights.size() != values.size())
    throw InputError("histogram: " + std::to_string(weights.size()) + " weights for " + std::to_string(values.size()) +
                     " values");
  Histogram h;
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(bins, 0.0);
  const double w = (hi - lo) / bins;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double v = values[i], wt = weights.size() ? weights[i] : 1.0;
    if (!std::isfinite(v)) { ++h.nonfinite; continue; }
    if (v < lo) { h.below += wt; continue; }
    if (v >= hi) { h.above += wt; continue; }
    const int b = std::min(bins - 1, static_cast<int>((v - lo) / w));
    h.counts[b] += wt;
  }
  return h;
}

nlohmann::json Histogram::to_json() const {
  return {{"lo", lo}, {"hi", hi}, {"counts", counts}, {"below", below}, {"above", above}, {"nonfinite", nonfinite}};
}

}  // namespace orb
