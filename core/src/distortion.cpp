#include "orbifold/core/distortion.h"
#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace orb {

namespace {
/// Inverse of the local 2D edge matrix of the 3D triangle p0 p1 p2 (NaN if it has no area).
Eigen::Matrix2d local_edge_inverse(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2) {
  const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0;
  const Eigen::Vector3d n = e1.cross(e2);
  const double nn = n.norm(), l1 = e1.norm();
  if (!(nn > 0) || !(l1 > 0)) return Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  const Eigen::Vector3d x = e1 / l1, y = n.cross(e1) / (nn * l1);
  Eigen::Matrix2d X;  // local 2D edge vectors as columns
  X << l1, e2.dot(x), 0.0, e2.dot(y);
  return X.inverse();
}
Eigen::Matrix2d plane_edges(const RowMat2d& uv, const RowMat3i& Fuv, Eigen::Index f) {
  Eigen::Matrix2d U;
  const Eigen::Vector2d q0 = uv.row(Fuv(f, 0)), q1 = uv.row(Fuv(f, 1)), q2 = uv.row(Fuv(f, 2));
  U.col(0) = q1 - q0;
  U.col(1) = q2 - q0;
  return U;
}
}  // namespace

Eigen::Matrix2d face_jacobian(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv, int f) {
  const Eigen::Matrix2d Xinv = local_edge_inverse(V.row(F3(f, 0)), V.row(F3(f, 1)), V.row(F3(f, 2)));
  if (!Xinv.allFinite()) return Xinv;
  return plane_edges(uv, Fuv, f) * Xinv;
}

std::vector<Eigen::Matrix2d> face_jacobian_bases(const RowMat3d& V, const RowMat3i& F3) {
  std::vector<Eigen::Matrix2d> b(F3.rows());
  for (Eigen::Index f = 0; f < F3.rows(); ++f)
    b[f] = local_edge_inverse(V.row(F3(f, 0)), V.row(F3(f, 1)), V.row(F3(f, 2)));
  return b;
}

std::vector<Eigen::Matrix2d> face_jacobians(const std::vector<Eigen::Matrix2d>& bases, const RowMat2d& uv,
                                            const RowMat3i& Fuv) {
  std::vector<Eigen::Matrix2d> J(bases.size());
  for (size_t f = 0; f < bases.size(); ++f)
    J[f] = bases[f].allFinite() ? (plane_edges(uv, Fuv, f) * bases[f]).eval() : bases[f];
  return J;
}

Eigen::VectorXd face_areas(const RowMat3d& V, const RowMat3i& F) {
  Eigen::VectorXd a(F.rows());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
    a[f] = 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  return a;
}

double conformal_distortion(const Eigen::Matrix2d& J) {
  if (!J.allFinite()) return std::numeric_limits<double>::infinity();
  // Closed-form singular values of a 2x2 matrix.
  const double a = J(0, 0), b = J(0, 1), c = J(1, 0), d = J(1, 1);
  const double s1 = std::hypot(a + d, c - b), s2 = std::hypot(a - d, c + b);
  const double smax = 0.5 * (s1 + s2), smin = 0.5 * std::abs(s1 - s2);
  if (!(smin > 0)) return std::numeric_limits<double>::infinity();
  return smax / smin;
}

Eigen::Matrix4d lscm_quadratic_form(const std::vector<Eigen::Matrix2d>& J, const Eigen::VectorXd& area) {
  Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
  for (size_t f = 0; f < J.size(); ++f) {
    const Eigen::Matrix2d& j = J[f];
    if (!j.allFinite() || !std::isfinite(area[f])) continue;
    // (LJ)00 - (LJ)11 and (LJ)01 + (LJ)10 are linear in vec(L) = (L00, L01, L10, L11).
    const Eigen::Vector4d r1(j(0, 0), j(1, 0), -j(0, 1), -j(1, 1));
    const Eigen::Vector4d r2(j(0, 1), j(1, 1), j(0, 0), j(1, 0));
    Q += area[f] * (r1 * r1.transpose() + r2 * r2.transpose());
  }
  return Q;
}

}  // namespace orb
