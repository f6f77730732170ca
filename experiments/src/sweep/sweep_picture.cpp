// sweep.png: three panels over a sweep table drawn with Cairo: pass rate per run (stacked by
// status), the distribution of mean_K over the ok rows, seconds against faces (log-log).
#include <cairo.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include "orbifold/core/errors.h"
#include "orbifold/experiments/sweep.h"

namespace orb {

namespace {

struct Colour {
  double r, g, b;
};

const std::vector<std::pair<std::string, Colour>>& status_colours() {
  static const std::vector<std::pair<std::string, Colour>> c = {{"ok", {0.20, 0.60, 0.30}},
                                                                {"flipped-faces", {0.90, 0.55, 0.10}},
                                                                {"inaccurate-solve", {0.55, 0.35, 0.75}},
                                                                {"error", {0.75, 0.20, 0.20}}};
  return c;
}

Colour colour_of(const std::string& status) {
  for (const auto& [s, c] : status_colours())
    if (s == status) return c;
  return {0.5, 0.5, 0.5};
}

void set(cairo_t* cr, const Colour& c) { cairo_set_source_rgb(cr, c.r, c.g, c.b); }

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, x - align * e.x_advance, y);
  cairo_show_text(cr, s.c_str());
}

/// Panel frame [x0, x0 + w] x [y0, y0 + h] with a title above.
void frame(cairo_t* cr, double x0, double y0, double w, double h, const std::string& title) {
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, x0 + 0.5, y0 + 0.5, w, h);
  cairo_stroke(cr);
  text(cr, x0, y0 - 10, title, 15);
}

void pass_panel(cairo_t* cr, const std::vector<SweepRow>& rows, double x0, double y0, double w, double h) {
  frame(cr, x0, y0, w, h, "pass rate per run (rows by status)");
  std::map<int, std::pair<std::string, std::map<std::string, int>>> runs;
  for (const auto& r : rows) {
    runs[r.run_index].first = r.run;
    ++runs[r.run_index].second[r.status];
  }
  const double bar_h = std::min(40.0, (h - 80) / std::max<size_t>(1, runs.size()) - 30);
  double y = y0 + 30;
  for (const auto& kv : runs) {
    const auto& counts = kv.second.second;
    int total = 0;
    for (const auto& c : counts) total += c.second;
    const int ok = counts.count("ok") ? counts.at("ok") : 0;
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, x0 + 15, y, kv.second.first + ": " + std::to_string(ok) + " of " + std::to_string(total) + " ok (" +
                             fmt("%.1f", total ? 100.0 * ok / total : 0.0) + "%)", 13);
    double x = x0 + 15;
    const double width = w - 30;
    for (const auto& [s, col] : status_colours()) {
      const int n = counts.count(s) ? counts.at(s) : 0;
      if (!n) continue;
      const double bw = width * n / total;
      set(cr, col);
      cairo_rectangle(cr, x, y + 6, bw, bar_h);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 1, 1, 1);
      if (bw > 24) text(cr, x + bw / 2, y + 6 + bar_h / 2 + 5, std::to_string(n), 12, 0.5);
      x += bw;
    }
    y += bar_h + 36;
  }
  // Legend.
  double lx = x0 + 15;
  for (const auto& [s, col] : status_colours()) {
    set(cr, col);
    cairo_rectangle(cr, lx, y0 + h - 24, 12, 12);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, lx + 16, y0 + h - 13, s, 12);
    lx += 30 + 7.5 * static_cast<double>(s.size());
  }
}

void distortion_panel(cairo_t* cr, const std::vector<SweepRow>& rows, double x0, double y0, double w, double h) {
  frame(cr, x0, y0, w, h, "mean conformal distortion K over the ok rows");
  std::vector<double> v;
  for (const auto& r : rows)
    if (r.status == "ok" && std::isfinite(r.mean_K)) v.push_back(r.mean_K);
  const double px0 = x0 + 50, px1 = x0 + w - 15, py0 = y0 + 15, py1 = y0 + h - 45;
  if (v.empty()) {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    text(cr, x0 + w / 2, y0 + h / 2, "no ok rows", 14, 0.5);
    return;
  }
  std::sort(v.begin(), v.end());
  const double p95 = v[static_cast<size_t>(std::ceil(0.95 * static_cast<double>(v.size()))) - 1];
  const double lo = std::min(1.0, v.front());
  const double hi = std::max(lo + 0.2, std::min(v.back(), 1.25 * p95) * 1.0001);
  const int bins = 20;
  std::vector<int> count(bins + 1, 0);  // the last bin: above hi
  for (double x : v) {
    const int b = x >= hi ? bins : std::min(bins - 1, static_cast<int>((x - lo) / (hi - lo) * bins));
    ++count[static_cast<size_t>(b)];
  }
  const int top = *std::max_element(count.begin(), count.end());
  const double bw = (px1 - px0) / (bins + 1);
  for (int b = 0; b <= bins; ++b) {
    const double bh = (py1 - py0) * count[static_cast<size_t>(b)] / top;
    set(cr, b == bins ? Colour{0.6, 0.6, 0.6} : Colour{0.25, 0.45, 0.70});
    cairo_rectangle(cr, px0 + b * bw + 1, py1 - bh, bw - 2, bh);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  for (int t = 0; t <= 4; ++t) {
    const double x = lo + (hi - lo) * t / 4;
    text(cr, px0 + (px1 - px0 - bw) * t / 4, py1 + 16, fmt("%.3g", x), 11, 0.5);
  }
  if (count[static_cast<size_t>(bins)] > 0)  // the overflow bar: values above the last tick
    text(cr, px1 - bw / 2, py1 - (py1 - py0) * count[static_cast<size_t>(bins)] / top - 4, ">", 11, 0.5);
  text(cr, px0 - 6, py0 + 10, std::to_string(top), 11, 1);
  text(cr, px0 - 6, py1, "0", 11, 1);
  text(cr, (px0 + px1) / 2, py1 + 36,
       "area-weighted mean K per mesh; median " + fmt("%.3g", v[(v.size() - 1) / 2]) + ", p95 " + fmt("%.3g", p95) +
           ", " + std::to_string(v.size()) + " rows",
       12, 0.5);
}

void time_panel(cairo_t* cr, const std::vector<SweepRow>& rows, double x0, double y0, double w, double h) {
  frame(cr, x0, y0, w, h, "seconds against faces (log-log)");
  std::vector<const SweepRow*> pts;
  for (const auto& r : rows)
    if (r.faces > 0 && r.seconds > 0) pts.push_back(&r);
  const double px0 = x0 + 50, px1 = x0 + w - 15, py0 = y0 + 15, py1 = y0 + h - 45;
  if (pts.empty()) {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    text(cr, x0 + w / 2, y0 + h / 2, "no timed rows", 14, 0.5);
    return;
  }
  double fx0 = 1e300, fx1 = 0, sy0 = 1e300, sy1 = 0;
  for (const SweepRow* r : pts) {
    fx0 = std::min(fx0, static_cast<double>(r->faces));
    fx1 = std::max(fx1, static_cast<double>(r->faces));
    sy0 = std::min(sy0, r->seconds);
    sy1 = std::max(sy1, r->seconds);
  }
  const double lx0 = std::floor(std::log10(fx0)), lx1 = std::max(lx0 + 1, std::ceil(std::log10(fx1)));
  const double ly0 = std::floor(std::log10(sy0)), ly1 = std::max(ly0 + 1, std::ceil(std::log10(sy1)));
  auto X = [&](double f) { return px0 + (px1 - px0) * (std::log10(f) - lx0) / (lx1 - lx0); };
  auto Y = [&](double s) { return py1 - (py1 - py0) * (std::log10(s) - ly0) / (ly1 - ly0); };
  cairo_set_line_width(cr, 0.5);
  for (double e = lx0; e <= lx1; ++e) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, X(std::pow(10, e)), py0);
    cairo_line_to(cr, X(std::pow(10, e)), py1);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, X(std::pow(10, e)), py1 + 16, "1e" + std::to_string(static_cast<int>(e)), 11, 0.5);
  }
  for (double e = ly0; e <= ly1; ++e) {
    cairo_set_source_rgb(cr, 0.85, 0.85, 0.85);
    cairo_move_to(cr, px0, Y(std::pow(10, e)));
    cairo_line_to(cr, px1, Y(std::pow(10, e)));
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, px0 - 6, Y(std::pow(10, e)) + 4, "1e" + std::to_string(static_cast<int>(e)), 11, 1);
  }
  for (const SweepRow* r : pts) {
    set(cr, colour_of(r->status));
    cairo_arc(cr, X(r->faces), Y(r->seconds), 4, 0, 2 * M_PI);
    cairo_fill(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, (px0 + px1) / 2, py1 + 36, "faces of the mesh as read; seconds: reading it + the run (colour: status)", 12, 0.5);
}

struct SurfaceDel {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDel {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

}  // namespace

void write_sweep_picture(const std::vector<SweepRow>& rows, const std::string& png_path, const std::string& title) {
  const int W = 1500, H = 540;
  std::unique_ptr<cairo_surface_t, SurfaceDel> surf(cairo_image_surface_create(CAIRO_FORMAT_RGB24, W, H));
  std::unique_ptr<cairo_t, ContextDel> ctx(cairo_create(surf.get()));
  cairo_t* cr = ctx.get();
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  std::map<std::string, int> meshes;
  for (const auto& r : rows) ++meshes[r.mesh];
  text(cr, 20, 30, title + ": " + std::to_string(rows.size()) + " rows, " + std::to_string(meshes.size()) + " meshes", 18);
  const double pw = (W - 80) / 3.0, ph = H - 120;
  pass_panel(cr, rows, 20, 80, pw, ph);
  distortion_panel(cr, rows, 40 + pw, 80, pw, ph);
  time_panel(cr, rows, 60 + 2 * pw, 80, pw, ph);
  cairo_surface_flush(surf.get());
  const std::string tmp = png_path + ".tmp";
  if (cairo_surface_write_to_png(surf.get(), tmp.c_str()) != CAIRO_STATUS_SUCCESS) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw IOError(png_path + ": cannot write the PNG");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, png_path, ec);
  if (ec) throw IOError(png_path + ": cannot move into place (" + ec.message() + ")");
}

}  // namespace orb
