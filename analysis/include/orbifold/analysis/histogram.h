#pragma once
// Histograms of per-face values (distortion measures, residuals): equal-width bins over [lo, hi).
#include <vector>
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace orb {

struct Histogram {
  double lo = 0, hi = 1;
  std::vector<double> counts;   ///< #bins: total weight of the values in [lo + i w, lo + (i+1) w)
  double below = 0, above = 0;  ///< weight below lo / at or above hi
  int nonfinite = 0;            ///< values skipped (NaN, inf)
  double bin_width() const { return (hi - lo) / static_cast<double>(counts.size()); }
  nlohmann::json to_json() const;  ///< {"lo", "hi", "counts", "below", "above", "nonfinite"}
};

/// values (#N), weights (#N, or empty for 1 each), bins >= 1, lo < hi (finite). Throws InputError
/// on a size mismatch or a bad range.
Histogram histogram(const Eigen::VectorXd& values, int bins, double lo, double hi,
                    const Eigen::VectorXd& weights = Eigen::VectorXd());

}  // namespace orb
