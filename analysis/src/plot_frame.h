#pragma once
// Internal to the plot writers (histogram_plot.cpp, line_plot.cpp): a Cairo image with a plot
// rectangle, linear or log axes with ticks and labels, a title, a legend, and an atomic PNG save.
#include <cairo.h>
#include <memory>
#include <string>
#include <vector>
#include "orbifold/analysis/colour_map.h"

namespace orb::plot {

/// Qualitative colours for series 0, 1, ... (cycled).
Rgb series_colour(int i);

/// Tick positions covering [lo, hi]: 1-2-5 steps on a linear axis, powers of ten on a log axis
/// (with 2 and 5 between them when fewer than three decades are shown). Precondition: lo < hi
/// (and lo > 0 when log).
std::vector<double> ticks(double lo, double hi, bool log);
/// A tick label: shortest of %g forms ("1", "0.5", "1e+03").
std::string tick_label(double v);

struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  /// Fraction of the way from lo to hi (log-spaced if log).
  double t(double v) const;
};

class Frame {
public:
  /// An image width x height with room for a title (if any), the axis labels and the tick labels.
  Frame(int width, int height, const std::string& title, Axis x, Axis y, const std::string& x_label,
        const std::string& y_label);
  ~Frame();
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;
  cairo_t* cr() const { return cr_; }
  double px(double x) const;  ///< device x of a data x
  double py(double y) const;  ///< device y of a data y
  double left() const { return x0_; }
  double right() const { return x1_; }
  double top() const { return y0_; }
  double bottom() const { return y1_; }
  double unit() const { return u_; }
  /// Grid lines, axes, ticks, tick labels, axis labels, title. Call after drawing the data
  /// (clipped to the plot rectangle by clip_to_plot()) so the axes are on top.
  void draw_axes();
  void clip_to_plot();
  void reset_clip();
  /// Legend in the top right (or top left) corner of the plot: a swatch and the label per entry.
  void draw_legend(const std::vector<std::pair<std::string, Rgb>>& entries, bool at_left = false);
  /// Writes the image to path atomically (path.tmp, then rename). Throws IOError.
  void save_png(const std::string& path);

private:
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
  std::string title_, x_label_, y_label_;
  Axis x_, y_;
  int width_, height_;
  double u_ = 1, font_ = 12, x0_ = 0, x1_ = 1, y0_ = 0, y1_ = 1;
};

}  // namespace orb::plot
