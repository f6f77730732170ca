#pragma once
// A plane isometry g(x) = A x + t with A in O(2).
#include <Eigen/Dense>

namespace orb {

struct Isometry {
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  Eigen::Vector2d t = Eigen::Vector2d::Zero();

  Eigen::Vector2d operator()(const Eigen::Vector2d& x) const { return A * x + t; }
  /// Composition: (f * g)(x) = f(g(x)).
  Isometry operator*(const Isometry& g) const { return {A * g.A, A * g.t + t}; }
  Isometry inverse() const { return {A.transpose(), -(A.transpose() * t)}; }
  double det() const { return A.determinant(); }
  /// Max abs difference of the entries of A and t.
  double distance(const Isometry& o) const;

  static Isometry identity() { return {}; }
  static Isometry translation(const Eigen::Vector2d& t);
  /// Counter-clockwise rotation by theta (radians) about c.
  static Isometry rotation(double theta, const Eigen::Vector2d& c);
  /// Reflection in the line through p with direction d (any length).
  static Isometry reflection(const Eigen::Vector2d& p, const Eigen::Vector2d& d);
  /// Reflection in the line through p with direction d, then translation by tau * d/|d|.
  static Isometry glide(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double tau);
};

}  // namespace orb
