#include "orbifold/core/orient2d.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include "orbifold/core/errors.h"

namespace orb {

namespace {

// Error-free transformations: a + b = s + e and a * b = p + e exactly (round to nearest).
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bv = s - a;
  e = (a - (s - bv)) + (b - bv);
}
inline void two_product(double a, double b, double& p, double& e) {
  p = a * b;
  e = std::fma(a, b, -p);
}

// Adds a double to a non-overlapping expansion (components in increasing magnitude), keeping
// zeros out. The result is exact.
void grow(std::vector<double>& x, double b) {
  std::vector<double> out;
  out.reserve(x.size() + 1);
  double q = b;
  for (double xi : x) {
    double s, e;
    two_sum(q, xi, s, e);
    if (e != 0) out.push_back(e);
    q = s;
  }
  if (q != 0) out.push_back(q);
  x.swap(out);
}

int exact_sign(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  // det = (ax - cx)(by - cy) - (ay - cy)(bx - cx)
  //     = ax by - ax cy - cx by - ay bx + ay cx + cy bx   (the cx cy terms cancel)
  const double terms[6][2] = {{a.x(), b.y()},  {-a.x(), c.y()}, {-c.x(), b.y()},
                              {-a.y(), b.x()}, {a.y(), c.x()},  {c.y(), b.x()}};
  std::vector<double> x;
  for (const auto& t : terms) {
    double p, e;
    two_product(t[0], t[1], p, e);
    grow(x, e);
    grow(x, p);
  }
  // Non-overlapping, increasing magnitude: the last component carries the sign.
  for (auto it = x.rbegin(); it != x.rend(); ++it)
    if (*it != 0) return *it > 0 ? 1 : -1;
  return 0;
}

// The rounded determinant and its forward error bound (Shewchuk's orient2d filter, bound A).
inline double approx_det(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                         double& bound) {
  const double l = (a.x() - c.x()) * (b.y() - c.y());
  const double r = (a.y() - c.y()) * (b.x() - c.x());
  constexpr double eps = std::numeric_limits<double>::epsilon() / 2;  // unit roundoff
  bound = (3.0 + 16.0 * eps) * eps * (std::abs(l) + std::abs(r));
  return l - r;
}

constexpr NameEntry<TriangleOrientation> kOrientationNames[] = {{TriangleOrientation::Positive, "positive"},
                                                                {TriangleOrientation::Collapsed, "collapsed"},
                                                                {TriangleOrientation::Degenerate, "degenerate"},
                                                                {TriangleOrientation::Flipped, "flipped"}};

}  // namespace

int orient2d_sign(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  if (!a.allFinite() || !b.allFinite() || !c.allFinite()) return 0;
  double bound;
  const double det = approx_det(a, b, c, bound);
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return exact_sign(a, b, c);
}

ORB_DEFINE_NAME_TABLE(TriangleOrientation, "triangle orientation", kOrientationNames, all_triangle_orientations)

TriangleOrientation classify_triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                      double min_det) {
  double bound;
  const double det = approx_det(a, b, c, bound);
  if (det > bound) return det <= min_det ? TriangleOrientation::Collapsed : TriangleOrientation::Positive;
  if (-det > bound) return TriangleOrientation::Flipped;
  // The rounded value cannot tell the sign (or is NaN): decide exactly.
  const int s = orient2d_sign(a, b, c);
  return s < 0 ? TriangleOrientation::Flipped : s == 0 ? TriangleOrientation::Degenerate : TriangleOrientation::Collapsed;
}

}  // namespace orb
