#include "plot_frame.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include "orbifold/core/errors.h"

namespace orb::plot {

Rgb series_colour(int i) {
  static const Rgb kColours[] = {{0.12, 0.38, 0.70}, {0.85, 0.37, 0.01}, {0.17, 0.63, 0.17},
                                 {0.68, 0.15, 0.55}, {0.55, 0.34, 0.16}, {0.35, 0.35, 0.35}};
  const int n = static_cast<int>(sizeof kColours / sizeof kColours[0]);
  return kColours[((i % n) + n) % n];
}

std::vector<double> ticks(double lo, double hi, bool log) {
  std::vector<double> out;
  if (log) {
    const int e0 = static_cast<int>(std::floor(std::log10(lo) + 1e-9));
    const int e1 = static_cast<int>(std::ceil(std::log10(hi) - 1e-9));
    const bool few = e1 - e0 < 3;
    const int step = std::max(1, (e1 - e0) / 8);
    for (int e = e0; e <= e1; e += step)
      for (double m : few ? std::vector<double>{1, 2, 5} : std::vector<double>{1}) {
        const double v = m * std::pow(10.0, e);
        if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) out.push_back(v);
      }
    return out;
  }
  const double raw = (hi - lo) / 6;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  double step = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) { step = m * p; break; }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    out.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return out;
}

std::string tick_label(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

double Axis::t(double v) const {
  if (log) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
  return (v - lo) / (hi - lo);
}

Frame::Frame(int width, int height, const std::string& title, Axis x, Axis y, const std::string& x_label,
             const std::string& y_label)
    : title_(title), x_label_(x_label), y_label_(y_label), x_(x), y_(y), width_(width), height_(height) {
  ORB_ASSERT(x.lo < x.hi && y.lo < y.hi, "plot axis with an empty range");
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height);
  cr_ = cairo_create(surface_);
  u_ = std::max(0.6, std::min(width, height) / 560.0);
  font_ = 13 * u_;
  cairo_select_font_face(cr_, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, font_);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
  x0_ = 5.5 * font_ + (y_label_.empty() ? 0 : 1.5 * font_);
  x1_ = width - 2 * font_;
  y0_ = (title_.empty() ? 1.5 : 3.0) * font_;
  y1_ = height - (x_label_.empty() ? 2.5 : 4.0) * font_;
}

Frame::~Frame() {
  if (cr_) cairo_destroy(cr_);
  if (surface_) cairo_surface_destroy(surface_);
}

double Frame::px(double x) const { return x0_ + x_.t(x) * (x1_ - x0_); }
double Frame::py(double y) const { return y1_ - y_.t(y) * (y1_ - y0_); }

void Frame::clip_to_plot() {
  cairo_save(cr_);
  cairo_rectangle(cr_, x0_, y0_, x1_ - x0_, y1_ - y0_);
  cairo_clip(cr_);
}
void Frame::reset_clip() { cairo_restore(cr_); }

void Frame::draw_axes() {
  cairo_t* cr = cr_;
  cairo_set_line_width(cr, 1.0 * u_);
  // Grid and ticks.
  const std::vector<double> xt = ticks(x_.lo, x_.hi, x_.log), yt = ticks(y_.lo, y_.hi, y_.log);
  cairo_text_extents_t ext;
  for (double v : xt) {
    const double X = px(v);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
    cairo_move_to(cr, X, y0_);
    cairo_line_to(cr, X, y1_);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, X, y1_);
    cairo_line_to(cr, X, y1_ + 0.4 * font_);
    cairo_stroke(cr);
    const std::string s = tick_label(v);
    cairo_text_extents(cr, s.c_str(), &ext);
    cairo_move_to(cr, X - ext.width / 2 - ext.x_bearing, y1_ + 1.5 * font_);
    cairo_show_text(cr, s.c_str());
  }
  for (double v : yt) {
    const double Y = py(v);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
    cairo_move_to(cr, x0_, Y);
    cairo_line_to(cr, x1_, Y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, x0_ - 0.4 * font_, Y);
    cairo_line_to(cr, x0_, Y);
    cairo_stroke(cr);
    const std::string s = tick_label(v);
    cairo_text_extents(cr, s.c_str(), &ext);
    cairo_move_to(cr, x0_ - 0.6 * font_ - ext.width - ext.x_bearing, Y + ext.height / 2);
    cairo_show_text(cr, s.c_str());
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_rectangle(cr, x0_, y0_, x1_ - x0_, y1_ - y0_);
  cairo_stroke(cr);
  if (!x_label_.empty()) {
    const std::string s = x_label_ + (x_.log ? " (log)" : "");
    cairo_text_extents(cr, s.c_str(), &ext);
    cairo_move_to(cr, (x0_ + x1_) / 2 - ext.width / 2, height_ - 0.9 * font_);
    cairo_show_text(cr, s.c_str());
  }
  if (!y_label_.empty()) {
    const std::string s = y_label_ + (y_.log ? " (log)" : "");
    cairo_text_extents(cr, s.c_str(), &ext);
    cairo_save(cr);
    cairo_move_to(cr, 1.4 * font_, (y0_ + y1_) / 2 + ext.width / 2);
    cairo_rotate(cr, -M_PI / 2);
    cairo_show_text(cr, s.c_str());
    cairo_restore(cr);
  }
  if (!title_.empty()) {
    cairo_set_font_size(cr, 1.1 * font_);
    cairo_move_to(cr, x0_, 1.9 * font_);
    cairo_show_text(cr, title_.c_str());
    cairo_set_font_size(cr, font_);
  }
}

void Frame::draw_legend(const std::vector<std::pair<std::string, Rgb>>& entries, bool at_left) {
  if (entries.empty()) return;
  cairo_t* cr = cr_;
  cairo_text_extents_t ext;
  double w = 0;
  for (const auto& e : entries) {
    cairo_text_extents(cr, e.first.c_str(), &ext);
    w = std::max(w, ext.x_advance);
  }
  const double line = 1.5 * font_, pad = 0.6 * font_, sw = 1.6 * font_;
  const double bw = pad * 3 + sw + w, bh = pad * 2 + line * entries.size();
  const double bx = at_left ? x0_ + pad : x1_ - bw - pad, by = y0_ + pad;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_fill_preserve(cr);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.4);
  cairo_set_line_width(cr, 1.0 * u_);
  cairo_stroke(cr);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double y = by + pad + line * (i + 0.5);
    const Rgb& c = entries[i].second;
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_rectangle(cr, bx + pad, y - 0.35 * font_, sw, 0.7 * font_);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, bx + 2 * pad + sw, y + 0.35 * font_);
    cairo_show_text(cr, entries[i].first.c_str());
  }
}

void Frame::save_png(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw IOError("cannot write " + path + ": it is a folder");
  cairo_surface_flush(surface_);
  if (cairo_surface_write_to_png(surface_, tmp.c_str()) != CAIRO_STATUS_SUCCESS) {
    fs::remove(tmp, ec);
    throw IOError("cannot write " + path);
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw IOError("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

}  // namespace orb::plot
