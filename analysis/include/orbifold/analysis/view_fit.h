#pragma once
// Fitting a world rectangle (y up) into a device rectangle (y down) with one uniform scale, and
// placing text labels beside points without leaving an allowed region. Pure geometry, no drawing.
#include <Eigen/Core>
#include <limits>
#include <vector>

namespace orb {

/// Axis-aligned rectangle; empty until a point is added.
struct Box2 {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -x0, y1 = -x0;
  void add(const Eigen::Vector2d& p);
  void add(const Box2& b);
  bool empty() const { return !(x0 <= x1 && y0 <= y1); }
  double width() const { return empty() ? 0 : x1 - x0; }
  double height() const { return empty() ? 0 : y1 - y0; }
  /// p inside, with a tolerance of `tol` on every side.
  bool contains(const Eigen::Vector2d& p, double tol = 0) const;
  /// b entirely inside, with a tolerance of `tol`.
  bool contains(const Box2& b, double tol = 0) const;
  /// The rectangles share interior points.
  bool overlaps(const Box2& b) const;
};

/// World -> device map: x_d = ox + s (x - xmin), y_d = oy + s (ymax - y) (world y up, device y
/// down), s > 0 the same on both axes.
struct ViewFit {
  double s = 1, ox = 0, oy = 0, xmin = 0, ymax = 0;
  Eigen::Vector2d to_device(const Eigen::Vector2d& p) const { return {ox + s * (p.x() - xmin), oy + s * (ymax - p.y())}; }
};

/// `world` with a minimum extent: a box of zero width or height gets the other extent / 4 (centred),
/// a point or an empty box side 1.
Box2 padded_box(const Box2& world);

/// The largest uniform scale that puts `world` inside the device rectangle `device`, centred in
/// it; `world` is padded first (padded_box), so thin or degenerate content still fits.
/// Precondition: device not empty.
ViewFit fit_view(const Box2& world, const Box2& device);

/// A text box of size w x h placed beside the point (x, y) at `gap` from it: upper right if it fits
/// in `area`, else upper left, lower right, lower left; if none fits, the first shifted into the
/// area as far as it goes. Returned in device coordinates (y down; the box is [x0,x1] x [y0,y1]).
Box2 place_label(double x, double y, double w, double h, double gap, const Box2& area);

}  // namespace orb
