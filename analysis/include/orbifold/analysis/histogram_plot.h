#pragma once
// Histogram plots (PNG, Cairo) and their CSV: one histogram as bars, or several overlaid (same
// bins) as outlined steps with a legend, for comparing methods or before/after a change.
#include <string>
#include <vector>
#include "orbifold/analysis/histogram.h"

namespace orb {

/// One histogram of a plot, with the legend text naming it.
struct HistogramSeries {
  std::string label;
  Histogram hist;
};

struct HistogramPlotOptions {
  int width = 900, height = 560;    ///< pixels
  bool log_counts = false;          ///< logarithmic count axis (empty bins are not drawn)
  std::string title;                ///< above the plot ("" = none)
  std::string x_label = "conformal distortion K";
  std::string y_label = "faces";
  bool valid(std::string* why) const;
};

/// Writes the PNG atomically (temp name + rename). Several series must share lo, hi and the bin
/// count. Throws InputError (no series, bins differ, bad options), IOError.
void write_histogram_png(const std::vector<HistogramSeries>& series, const HistogramPlotOptions& opt,
                         const std::string& path);

/// CSV `bin_lo,bin_hi,<label 1>,<label 2>,...`: one row per bin, the total weight of each series
/// (labels are sanitized: commas and quotes become '_'). Same preconditions as the plot.
std::string histogram_csv(const std::vector<HistogramSeries>& series);

}  // namespace orb
