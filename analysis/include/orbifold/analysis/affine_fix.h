#pragma once
// The type (iv) affine fix (Aigerman & Lipman 2015, Sec. 6, eq. 13) as an analysis step on any
// planar map: the linear map L (det 1) minimizing the LSCM energy sum_f w_f LSCM(L J_f), found as
// the smallest eigenvector of a 4x4 symmetric matrix (embeddings/shape_fix.h), applied to the UVs,
// with every distortion measure before and after (Fig 11's two histograms).
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/embeddings/shape_fix.h"

namespace orb {

struct AffineFixResult {
  Eigen::Matrix2d L = Eigen::Matrix2d::Identity();  ///< upper triangular, positive diagonal, det 1
  RowMat2d uv;                      ///< #UV by 2: row i is L uv_i
  double lscm_before = 0, lscm_after = 0;  ///< normalized LSCM energies (shape_fix.h) of uv and L uv
  FaceMeasures before, after;       ///< every measure per face, of uv and of L uv
};

/// The fix of the map from V/F3 (#V by 3; #F by 3) to uv/Fuv (#UV by 2; #F by 3), faces weighted
/// by their 3D area or uniformly. When the minimizer reverses orientation (a flipped map), L is
/// the identity. Throws InputError as face_measures does.
AffineFixResult lscm_affine_fix(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv,
                                ShapeFixWeights weights = ShapeFixWeights::Area);

}  // namespace orb
