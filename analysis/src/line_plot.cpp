#include "orbifold/analysis/line_plot.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include "orbifold/core/errors.h"
#include "plot_frame.h"

namespace orb {

bool LinePlotOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (width < 200 || width > 8000 || height < 150 || height > 8000)
    return fail("line plot size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside [200, 8000] x [150, 8000]");
  return true;
}

void write_line_plot_png(const std::vector<LineSeries>& series, const LinePlotOptions& opt, const std::string& path) {
  std::string why;
  if (!opt.valid(&why)) throw InputError("line plot: " + why);
  if (series.empty()) throw InputError("line plot: no series given");
  auto drawable = [&](double x, double y) {
    return std::isfinite(x) && std::isfinite(y) && (!opt.log_x || x > 0) && (!opt.log_y || y > 0);
  };
  const double inf = std::numeric_limits<double>::infinity();
  double xlo = inf, xhi = -inf, ylo = inf, yhi = -inf;
  for (const auto& s : series) {
    if (s.x.size() != s.y.size())
      throw InputError("line plot: series '" + s.label + "' has " + std::to_string(s.x.size()) + " x and " +
                       std::to_string(s.y.size()) + " y values");
    for (Eigen::Index i = 0; i < s.x.size(); ++i)
      if (drawable(s.x[i], s.y[i])) {
        xlo = std::min(xlo, s.x[i]), xhi = std::max(xhi, s.x[i]);
        ylo = std::min(ylo, s.y[i]), yhi = std::max(yhi, s.y[i]);
      }
  }
  if (!(xlo <= xhi)) throw InputError("line plot: no drawable point (log axes need positive values)");
  auto axis = [](double lo, double hi, bool log) {
    plot::Axis a;
    a.log = log;
    if (log) {
      a.lo = std::pow(10.0, std::floor(std::log10(lo) + 1e-9));
      a.hi = std::pow(10.0, std::ceil(std::log10(hi) - 1e-9));
      if (!(a.lo < a.hi)) a.hi = a.lo * 10;
    } else {
      const double pad = hi > lo ? 0.05 * (hi - lo) : std::max(1.0, std::abs(lo)) * 0.1;
      a.lo = lo - pad, a.hi = hi + pad;
    }
    return a;
  };
  plot::Frame fr(opt.width, opt.height, opt.title, axis(xlo, xhi, opt.log_x), axis(ylo, yhi, opt.log_y), opt.x_label,
                 opt.y_label);
  cairo_t* cr = fr.cr();
  fr.clip_to_plot();
  std::vector<std::pair<std::string, Rgb>> legend;
  for (size_t k = 0; k < series.size(); ++k) {
    const LineSeries& s = series[k];
    const Rgb c = plot::series_colour(static_cast<int>(k));
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 2.0 * fr.unit());
    // Points in x order, a line through the drawable ones, a marker at each.
    std::vector<std::pair<double, double>> pts;
    for (Eigen::Index i = 0; i < s.x.size(); ++i)
      if (drawable(s.x[i], s.y[i])) pts.push_back({s.x[i], s.y[i]});
    std::sort(pts.begin(), pts.end());
    for (size_t i = 0; i < pts.size(); ++i) {
      const double X = fr.px(pts[i].first), Y = fr.py(pts[i].second);
      if (i == 0) cairo_move_to(cr, X, Y); else cairo_line_to(cr, X, Y);
    }
    cairo_stroke(cr);
    for (const auto& p : pts) {
      cairo_arc(cr, fr.px(p.first), fr.py(p.second), 3.5 * fr.unit(), 0, 2 * M_PI);
      cairo_fill(cr);
    }
    if (!s.label.empty()) legend.push_back({s.label, c});
  }
  fr.reset_clip();
  fr.draw_axes();
  fr.draw_legend(legend, /*at_left=*/true);
  fr.save_png(path);
}

}  // namespace orb
