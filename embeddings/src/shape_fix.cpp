#include "orbifold/embeddings/shape_fix.h"
#include <Eigen/Dense>
#include <cmath>
#include "orbifold/core/distortion.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {
constexpr NameEntry<ShapeFixWeights> kWeightsNames[] = {{ShapeFixWeights::Area, "area"}, {ShapeFixWeights::Uniform, "uniform"}};
}  // namespace

ORB_DEFINE_NAME_TABLE(ShapeFixWeights, "shape-fix weights", kWeightsNames, all_shape_fix_weights)
ShapeFixWeights shape_fix_weights_from_string(const std::string& s) { return value_of<ShapeFixWeights>(s); }

Eigen::Matrix2d lscm_shape_map(const std::vector<Eigen::Matrix2d>& J, const Eigen::VectorXd& area, ShapeFix kind,
                               ShapeFixEnergy* energy) {
  if (kind == ShapeFix::None) {
    // Only the identity's energy: sum_f area_f LSCM(J_f) / |vec I|^2, without the 4x4 form.
    if (energy) {
      double e = 0;
      for (size_t f = 0; f < J.size(); ++f) {
        const Eigen::Matrix2d& j = J[f];
        if (!j.allFinite() || !std::isfinite(area[f])) continue;
        e += area[f] * ((j(0, 0) - j(1, 1)) * (j(0, 0) - j(1, 1)) + (j(0, 1) + j(1, 0)) * (j(0, 1) + j(1, 0)));
      }
      *energy = {e / 2, e / 2};
    }
    return Eigen::Matrix2d::Identity();
  }
  const Eigen::Matrix4d Q = lscm_quadratic_form(J, area);
  const Eigen::Vector4d id(1, 0, 0, 1);
  const double e0 = id.dot(Q * id) / id.squaredNorm();
  Eigen::Vector4d l;
  if (kind == ShapeFix::Affine) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(Q);
    l = es.eigenvectors().col(0);
  } else {
    Eigen::Matrix2d Q2;
    Q2 << Q(0, 0), Q(0, 3), Q(3, 0), Q(3, 3);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Q2);
    l = Eigen::Vector4d(es.eigenvectors()(0, 0), 0, 0, es.eigenvectors()(1, 0));
  }
  const double ev = l.dot(Q * l) / l.squaredNorm();
  Eigen::Matrix2d L;
  L << l[0], l[1], l[2], l[3];
  if (L.determinant() < 0) {
    // An orientation-reversing minimizer cannot be used; keep the identity.
    if (energy) *energy = {e0, e0};
    return Eigen::Matrix2d::Identity();
  }
  L /= std::sqrt(L.determinant());
  // The LSCM energy is invariant under rotations applied after L, so the minimizer is a whole
  // circle {R L}: take its upper-triangular member with a positive diagonal (QR), which keeps
  // the tile's first axis horizontal and makes the result independent of the eigen solver.
  if (kind == ShapeFix::Affine) {
    Eigen::HouseholderQR<Eigen::Matrix2d> qr(L);
    Eigen::Matrix2d U = qr.matrixQR().triangularView<Eigen::Upper>();
    if (U(0, 0) < 0) U.row(0) *= -1;
    if (U(1, 1) < 0) U.row(1) *= -1;
    L = U;
  } else if (L.trace() < 0) {
    L = -L;  // the eigenvector's sign is arbitrary
  }
  if (energy) *energy = {e0, ev};
  return L;
}

Eigen::Matrix2d lscm_shape_map(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv,
                               ShapeFix kind, ShapeFixEnergy* energy, ShapeFixWeights weights) {
  std::vector<Eigen::Matrix2d> J(Fuv.rows());
  for (int f = 0; f < Fuv.rows(); ++f) J[f] = face_jacobian(V, F3, uv, Fuv, f);
  const Eigen::VectorXd w =
      weights == ShapeFixWeights::Area ? face_areas(V, F3) : Eigen::VectorXd::Ones(Fuv.rows()).eval();
  return lscm_shape_map(J, w, kind, energy);
}

}  // namespace orb
