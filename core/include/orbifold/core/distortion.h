#pragma once
// Measures of a planar map of a triangle mesh: per-face Jacobians, conformal distortion,
// and the LSCM energy as a quadratic form in a post-applied 2x2 linear map.
#include <vector>
#include <Eigen/Core>
#include "orbifold/core/mesh.h"

namespace orb {

/// Jacobian of the affine map from 3D triangle f (V rows F3(f,0..2), in a local orthonormal frame
/// oriented by that vertex order) to the plane triangle uv rows Fuv(f,0..2). Zero-area 3D faces
/// give a NaN matrix.
Eigen::Matrix2d face_jacobian(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv, int f);

/// The 3D half of face_jacobian for every face of V/F3 (#F; NaN for zero-area faces), computed once
/// for many maps of the same faces: face_jacobians(bases, uv, Fuv)[f] == face_jacobian(V, F3, uv, Fuv, f).
std::vector<Eigen::Matrix2d> face_jacobian_bases(const RowMat3d& V, const RowMat3i& F3);
/// Jacobians (#F) of the map to uv/Fuv (#F by 3 into uv) from face_jacobian_bases (#F).
std::vector<Eigen::Matrix2d> face_jacobians(const std::vector<Eigen::Matrix2d>& bases, const RowMat2d& uv,
                                            const RowMat3i& Fuv);

/// 3D face areas (#F).
Eigen::VectorXd face_areas(const RowMat3d& V, const RowMat3i& F);

/// sigma_max / sigma_min of J (>= 1; +inf if singular or NaN). Blind to orientation: J and J
/// composed with a reflection give the same value.
double conformal_distortion(const Eigen::Matrix2d& J);

/// Q (4x4, symmetric PSD) with E(L) = vec(L)^T Q vec(L) = sum_f area_f * LSCM(L J_f), where
/// vec(L) = (L00, L01, L10, L11) and LSCM(M) = (M00 - M11)^2 + (M01 + M10)^2 (zero iff M is a
/// similarity). Faces with non-finite J are skipped.
Eigen::Matrix4d lscm_quadratic_form(const std::vector<Eigen::Matrix2d>& J, const Eigen::VectorXd& area);

}  // namespace orb
