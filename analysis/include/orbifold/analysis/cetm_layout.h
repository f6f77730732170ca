#pragma once
// Layout of a CETM metric along the orbifold cut, placed in the group's tile.
#include <Eigen/Core>
#include "orbifold/analysis/cetm_energy.h"
#include "orbifold/embeddings/orbifold_cut.h"
#include "orbifold/groups/group.h"

namespace orb {

struct CetmLayout {
  RowMat2d uv;  ///< #Vc by 2, one UV per vertex of oc.cut (corner (f, k) at uv(oc.cut.F(f, k)))
  /// The layout's tile is mapped_tile(oc.tile, shape_map): identity for groups without moduli,
  /// the metric's own shape (symmetric positive definite, det 1) for groups with moduli.
  Eigen::Matrix2d shape_map = Eigen::Matrix2d::Identity();
  Tile tile;
  /// Max distances, relative to the tile's diameter: tile-vertex copies from their tile point,
  /// twin seam copies from the image under the side isometry, mirror copies from their line.
  double corner_residual = 0, seam_residual = 0, mirror_residual = 0;
};

/// Unfolds the faces of oc.cut breadth-first across uncut edges with the new lengths
/// exp(lambda~ / 2) and angles of (p, u) (p built on the mesh oc was cut from, u #V), then maps
/// the result onto the tile: by the similarity (groups without moduli) or the affine map R P
/// (R a rotation, P symmetric: the shape) that fits the tile-vertex copies best in least squares.
/// Throws InternalError if the cut disk is not edge-connected or the fit reverses orientation.
CetmLayout cetm_layout(const CetmProblem& p, const Eigen::VectorXd& u, const OrbifoldCut& oc,
                       const WallpaperGroup& group);

}  // namespace orb
