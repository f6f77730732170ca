// View fitting and label placement for pictures.
#include "orbifold/analysis/view_fit.h"

#include <algorithm>
#include <cmath>

namespace orb {

void Box2::add(const Eigen::Vector2d& p) {
  x0 = std::min(x0, p.x());
  x1 = std::max(x1, p.x());
  y0 = std::min(y0, p.y());
  y1 = std::max(y1, p.y());
}

void Box2::add(const Box2& b) {
  if (b.empty()) return;
  add(Eigen::Vector2d(b.x0, b.y0));
  add(Eigen::Vector2d(b.x1, b.y1));
}

bool Box2::contains(const Eigen::Vector2d& p, double tol) const {
  return p.x() >= x0 - tol && p.x() <= x1 + tol && p.y() >= y0 - tol && p.y() <= y1 + tol;
}

bool Box2::contains(const Box2& b, double tol) const {
  return !b.empty() && b.x0 >= x0 - tol && b.x1 <= x1 + tol && b.y0 >= y0 - tol && b.y1 <= y1 + tol;
}

bool Box2::overlaps(const Box2& b) const {
  return !empty() && !b.empty() && b.x0 < x1 && x0 < b.x1 && b.y0 < y1 && y0 < b.y1;
}

Box2 padded_box(const Box2& world) {
  Box2 w = world;
  if (w.empty()) w = Box2{0, 0, 1, 1};
  const double bw = w.x1 - w.x0, bh = w.y1 - w.y0;
  const double big = std::max(bw, bh);
  if (!(big > 0)) return Box2{w.x0 - 0.5, w.y0 - 0.5, w.x0 + 0.5, w.y0 + 0.5};
  const double minext = big / 4.0;  // thin boxes keep a usable shape
  if (bw < minext) {
    const double c = 0.5 * (w.x0 + w.x1);
    w.x0 = c - 0.5 * minext;
    w.x1 = c + 0.5 * minext;
  }
  if (bh < minext) {
    const double c = 0.5 * (w.y0 + w.y1);
    w.y0 = c - 0.5 * minext;
    w.y1 = c + 0.5 * minext;
  }
  return w;
}

ViewFit fit_view(const Box2& world, const Box2& device) {
  const Box2 w = padded_box(world);
  const double bw = w.x1 - w.x0, bh = w.y1 - w.y0;
  const double dw = device.x1 - device.x0, dh = device.y1 - device.y0;
  ViewFit v;
  v.s = std::min(dw / bw, dh / bh);
  v.xmin = w.x0;
  v.ymax = w.y1;
  v.ox = device.x0 + 0.5 * (dw - v.s * bw);
  v.oy = device.y0 + 0.5 * (dh - v.s * bh);
  return v;
}

Box2 place_label(double x, double y, double w, double h, double gap, const Box2& area) {
  const Box2 options[4] = {
      {x + gap, y - gap - h, x + gap + w, y - gap},          // upper right
      {x - gap - w, y - gap - h, x - gap, y - gap},          // upper left
      {x + gap, y + gap, x + gap + w, y + gap + h},          // lower right
      {x - gap - w, y + gap, x - gap, y + gap + h},          // lower left
  };
  for (const Box2& b : options)
    if (area.contains(b)) return b;
  // None fits: the first, shifted into the area (its left/top edge wins if it is too large).
  Box2 b = options[0];
  auto shift = [&](double dx, double dy) {
    b.x0 += dx;
    b.x1 += dx;
    b.y0 += dy;
    b.y1 += dy;
  };
  if (b.x1 > area.x1) shift(area.x1 - b.x1, 0);
  if (b.x0 < area.x0) shift(area.x0 - b.x0, 0);
  if (b.y1 > area.y1) shift(0, area.y1 - b.y1);
  if (b.y0 < area.y0) shift(0, area.y0 - b.y0);
  return b;
}

}  // namespace orb
