#pragma once
// Measurement of a solved Tutte-type map: residuals of every equation family (seams, pins,
// mirrors, the glued convex-combination equations, total area), flipped and degenerate faces,
// and per-face conformal distortion. Used by every method; all inputs are plain arrays.
#include <vector>
#include <Eigen/Core>
#include "orbifold/core/mesh.h"
#include "orbifold/embeddings/frames.h"
#include "orbifold/embeddings/glued_system.h"
#include "orbifold/embeddings/orbifold_cut.h"

namespace orb {

/// Max-norm residuals of every equation family, measured on the returned UVs.
struct Residuals {
  double twin = 0;       ///< max |u(b) - g(u(a))| over seam pairs (9b)
  double fixed = 0;      ///< max distance of cone/corner copies from their tile point (8)
  double mirror = 0;     ///< max distance of mirror-side copies from their line
  double harmonic = 0;   ///< max |glued convex-combination residual| / (sum of weights * tile diameter) (7, 9a)
  double area = 0;       ///< |sum of signed face areas - tile area| / tile area
};

/// Largest distance between two vertices of the tile.
double tile_diameter(const Tile& t);

/// Max over vertices with unknowns of |P_v^T sum_c A_c^T sum_b w (u_b - u_a)| / (sum |w| * scale):
/// the glued convex-combination equations projected on each vertex's unknowns. A: #C linear
/// parts of the copy maps (CopyMaps::A of the shape the uv are in); uv: #C by 2; scale > 0.
double glued_harmonic_residual(const GluedEquations& eq, const ConstraintFrames& fr,
                               const std::vector<Eigen::Matrix2d>& A, const std::vector<int>& copy_vertex,
                               const RowMat2d& uv, double scale);

/// The size below which a face of an image of diameter `scale` counts as collapsed: doubled area
/// 1e4 (eps scale)^2 (eps = 2^-52), a square of 100 x 100 ulps at that scale. Rounding its
/// corners to doubles then changes its shape (and K) by about 1% or more.
double collapsed_area_bound(double scale);

/// Exact orientation census of a planar triangulation (core/orient2d.h classify_triangle with
/// min_det = collapsed_area_bound(scale)). F: #F by 3 rows of uv (#Vc by 2); scale: the size of
/// the image (tile diameter). Only faces near zero area take the exact (slow) path.
struct FaceOrientation {
  int flipped = 0;       ///< exactly negative signed area: not bijective
  int degenerate = 0;    ///< exactly zero signed area (collinear or coincident corners): not bijective
  int collapsed = 0;     ///< exactly positive but below collapsed_area_bound or flat at double precision
  double total_area = 0; ///< sum of signed areas
  std::vector<int> flipped_ids, degenerate_ids, collapsed_ids;  ///< face ids, ascending
};
FaceOrientation face_orientation(const RowMat3i& F, const RowMat2d& uv, double scale);

/// Per-face conformal distortion sigma_max / sigma_min (inf if degenerate) of the map from the 3D
/// faces V/F3 (#F by 3 into V) to the plane faces uv/Fuv (#F by 3 into uv), with the 3D-area-weighted
/// mean over finite faces and the max.
struct FaceDistortion {
  Eigen::VectorXd per_face;  ///< #F
  double mean = 0, max = 0;
};
FaceDistortion face_conformal_distortion(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv,
                                         const RowMat3i& Fuv);
/// The same from the per-face Jacobians J (#F, core/distortion.h face_jacobians) and 3D areas (#F).
FaceDistortion face_conformal_distortion(const std::vector<Eigen::Matrix2d>& J, const Eigen::VectorXd& area3);

/// Faces of a cut mesh in original vertex ids: F3(f, j) = cut.orig[cut.F(f, j)]. #F by 3.
RowMat3i faces_in_mesh_ids(const CutMesh& cut);

/// The orbifold equations' residuals of uv (#Vc by 2) for the cut oc with the tile mapped by D
/// (tile = mapped_tile(oc.tile, D)): seams under the conjugated isometries, fixed copies, mirror
/// lines, the glued harmonic residual (frames fr) and the area against the tile.
Residuals orbifold_residuals(const OrbifoldCut& oc, const GluedEquations& eq, const ConstraintFrames& fr,
                             const RowMat2d& uv, const Tile& tile, const Eigen::Matrix2d& D);

}  // namespace orb
