#include "orbifold/analysis/histogram_plot.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include "orbifold/core/errors.h"
#include "plot_frame.h"

namespace orb {

bool HistogramPlotOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (width < 200 || width > 8000 || height < 150 || height > 8000)
    return fail("histogram plot size " + std::to_string(width) + "x" + std::to_string(height) +
                " is outside [200, 8000] x [150, 8000]");
  return true;
}

namespace {

void check_series(const std::vector<HistogramSeries>& series) {
  if (series.empty()) throw InputError("histogram plot: no histogram given");
  const Histogram& h0 = series.front().hist;
  if (h0.counts.empty() || !(h0.lo < h0.hi)) throw InputError("histogram plot: empty histogram or bad range");
  for (const auto& s : series) {
    const Histogram& h = s.hist;
    if (h.counts.size() != h0.counts.size() || h.lo != h0.lo || h.hi != h0.hi)
      throw InputError("histogram plot: '" + s.label + "' has other bins (" + std::to_string(h.counts.size()) +
                       " over [" + std::to_string(h.lo) + ", " + std::to_string(h.hi) + ")) than '" +
                       series.front().label + "'; overlaid histograms must share their bins");
  }
}

}  // namespace

void write_histogram_png(const std::vector<HistogramSeries>& series, const HistogramPlotOptions& opt,
                         const std::string& path) {
  std::string why;
  if (!opt.valid(&why)) throw InputError("histogram plot: " + why);
  check_series(series);
  const Histogram& h0 = series.front().hist;
  double top = 0, low = 0;
  for (const auto& s : series)
    for (double c : s.hist.counts) {
      top = std::max(top, c);
      if (c > 0) low = low > 0 ? std::min(low, c) : c;
    }
  plot::Axis xa{h0.lo, h0.hi, false}, ya;
  if (opt.log_counts) {
    if (!(top > 0)) top = 1, low = 1;
    // The axis starts a decade below the smallest positive count, so that every bar has a height.
    ya = {std::pow(10.0, std::floor(std::log10(low)) - 1), std::pow(10.0, std::ceil(std::log10(top * 1.05))), true};
    if (!(ya.lo < ya.hi)) ya.hi = ya.lo * 10;
  } else {
    ya = {0.0, top > 0 ? top * 1.08 : 1.0, false};
  }
  plot::Frame fr(opt.width, opt.height, opt.title, xa, ya, opt.x_label, opt.y_label);
  cairo_t* cr = fr.cr();
  const double w = h0.bin_width();
  const bool single = series.size() == 1;
  fr.clip_to_plot();
  const double base = fr.bottom();
  for (size_t i = 0; i < series.size(); ++i) {
    const Histogram& h = series[i].hist;
    const Rgb c = plot::series_colour(static_cast<int>(i));
    // Bars (filled; translucent when overlaid), then the outline as a step curve.
    for (size_t b = 0; b < h.counts.size(); ++b) {
      const double v = h.counts[b];
      if (!(v > 0)) continue;
      const double x0 = fr.px(h.lo + w * b), x1 = fr.px(h.lo + w * (b + 1));
      const double y = fr.py(std::max(v, ya.lo));
      cairo_rectangle(cr, x0, y, x1 - x0, base - y);
    }
    cairo_set_source_rgba(cr, c.r, c.g, c.b, single ? 0.85 : 0.25);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, (single ? 1.0 : 2.0) * fr.unit());
    double prev = base;
    cairo_move_to(cr, fr.px(h.lo), base);
    for (size_t b = 0; b < h.counts.size(); ++b) {
      const double v = h.counts[b];
      const double y = v > 0 ? fr.py(std::max(v, ya.lo)) : base;
      const double x0 = fr.px(h.lo + w * b), x1 = fr.px(h.lo + w * (b + 1));
      if (y != prev) cairo_line_to(cr, x0, y);
      cairo_line_to(cr, x1, y);
      prev = y;
    }
    cairo_line_to(cr, fr.px(h.hi), base);
    cairo_stroke(cr);
  }
  fr.reset_clip();
  fr.draw_axes();
  std::vector<std::pair<std::string, Rgb>> legend;
  for (size_t i = 0; i < series.size(); ++i) {
    std::string label = series[i].label;
    const Histogram& h = series[i].hist;
    if (h.above > 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (%.4g above %.4g)", h.above, h.hi);
      label += buf;
    }
    if (!label.empty()) legend.push_back({label, plot::series_colour(static_cast<int>(i))});
  }
  fr.draw_legend(legend);
  fr.save_png(path);
}

std::string histogram_csv(const std::vector<HistogramSeries>& series) {
  check_series(series);
  auto clean = [](std::string s) {
    for (char& ch : s)
      if (ch == ',' || ch == '"' || ch == '\n' || ch == '\r') ch = '_';
    return s;
  };
  std::string out = "bin_lo,bin_hi";
  for (size_t i = 0; i < series.size(); ++i)
    out += "," + (series[i].label.empty() ? "series" + std::to_string(i) : clean(series[i].label));
  out += "\n";
  const Histogram& h0 = series.front().hist;
  char buf[64];
  for (size_t b = 0; b < h0.counts.size(); ++b) {
    std::snprintf(buf, sizeof buf, "%.17g,%.17g", h0.lo + h0.bin_width() * b, h0.lo + h0.bin_width() * (b + 1));
    out += buf;
    for (const auto& s : series) {
      std::snprintf(buf, sizeof buf, ",%.17g", s.hist.counts[b]);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace orb
