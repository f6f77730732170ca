#include "orbifold/groups/isometry.h"

#include <algorithm>
#include <cmath>

#include "orbifold/core/errors.h"

namespace orb {

namespace {

// cos/sin of multiples of 30 and 45 degrees come out of std::cos/std::sin with a last-bit error
// (cos(2pi/3) = -0.49999999999999978). Snap such values to the exactly computed constants so that
// rotations built here agree with tables written as sqrt(3)/2, 1/2, ...
double snap(double v) {
  static const double exact[] = {0.0, 0.5, 1.0, std::sqrt(3.0) / 2.0, std::sqrt(2.0) / 2.0};
  for (double e : exact) {
    if (std::abs(v - e) < 1e-14) return e;
    if (std::abs(v + e) < 1e-14) return -e;
  }
  return v;
}

}  // namespace

double Isometry::distance(const Isometry& o) const {
  double d = (A - o.A).cwiseAbs().maxCoeff();
  return std::max(d, (t - o.t).cwiseAbs().maxCoeff());
}

Isometry Isometry::translation(const Eigen::Vector2d& t) {
  Isometry g;
  g.t = t;
  return g;
}

Isometry Isometry::rotation(double theta, const Eigen::Vector2d& c) {
  const double co = snap(std::cos(theta)), si = snap(std::sin(theta));
  Isometry g;
  g.A << co, -si, si, co;
  g.t = c - g.A * c;
  return g;
}

Isometry Isometry::reflection(const Eigen::Vector2d& p, const Eigen::Vector2d& d) {
  const double n2 = d.squaredNorm();
  ORB_ASSERT(n2 > 0.0 && std::isfinite(n2), "reflection: direction must be a non-zero finite vector");
  // S_phi = [[cos 2phi, sin 2phi], [sin 2phi, -cos 2phi]] with cos 2phi, sin 2phi from d directly.
  const double c2 = (d.x() * d.x() - d.y() * d.y()) / n2, s2 = 2.0 * d.x() * d.y() / n2;
  Isometry g;
  g.A << c2, s2, s2, -c2;
  g.t = p - g.A * p;
  return g;
}

Isometry Isometry::glide(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double tau) {
  Isometry g = reflection(p, d);
  g.t += tau * d / d.norm();
  return g;
}

}  // namespace orb
