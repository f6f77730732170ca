#pragma once
// Line plots (PNG, Cairo) of a few series y(x) with markers, optionally log-log: convergence curves.
#include <string>
#include <vector>
#include <Eigen/Core>

namespace orb {

struct LineSeries {
  std::string label;
  Eigen::VectorXd x, y;  ///< same size; on a log axis, points with x <= 0 or y <= 0 are left out
};

struct LinePlotOptions {
  int width = 900, height = 560;
  bool log_x = true, log_y = true;
  std::string title, x_label = "h", y_label;
  bool valid(std::string* why) const;
};

/// Writes the PNG atomically. Throws InputError (no series, x/y sizes differ, no drawable point,
/// bad options), IOError.
void write_line_plot_png(const std::vector<LineSeries>& series, const LinePlotOptions& opt, const std::string& path);

}  // namespace orb
