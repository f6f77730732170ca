#pragma once
// Constraint frames: how the unknowns z of a Tutte-type system place every vertex and every copy.
// Per mesh vertex v: u_ref(v) = P_v z_v + q_v with k_v in {0, 1, 2} unknowns (0: pinned, 1: on a
// line, 2: free). Per copy c (a vertex of the cut mesh; without a cut, the vertex itself):
// u_c = B_c z_v + b_c, B_c = A_c P_v with A_c the linear part of the copy's isometry.
// The orbifold frames come from the group and the cut, with the tile mapped by a shape D.
#include <vector>
#include <Eigen/Core>
#include "orbifold/core/mesh.h"
#include "orbifold/embeddings/orbifold_cut.h"

namespace orb {

/// Per mesh vertex (#V entries each): k_v unknowns at z[offset_v .. offset_v + k_v) (offset -1
/// when k_v = 0); P_v (2 by 2, columns beyond k_v zero) and q_v; axis (n): 0 if the unknown moves
/// along x, 1 along y, -1 mixed.
struct ConstraintFrames {
  std::vector<int> k, offset;
  std::vector<Eigen::Matrix2d> P;
  std::vector<Eigen::Vector2d> q;
  std::vector<int> axis;
  int n = 0;  ///< number of unknowns
  int num_vertices() const { return static_cast<int>(k.size()); }
  /// Same unknowns along the same directions (the matrix depends only on these), to 1e-12.
  bool same_directions(const ConstraintFrames& o) const;
};

/// Per copy (#C entries each): its mesh vertex, the linear part A_c of its copy isometry, and the
/// affine map u_c = B_c z + b_c (B_c 2 by 2, columns beyond k_v zero).
struct CopyMaps {
  std::vector<int> vertex;
  std::vector<Eigen::Matrix2d> A, B;
  std::vector<Eigen::Vector2d> b;
  int size() const { return static_cast<int>(vertex.size()); }
};

/// g conjugated by the shape D: D g D^-1 (linear part D A D^-1, translation D t).
Isometry conjugate(const Isometry& g, const Eigen::Matrix2d& D);
/// The tile mapped by D (vertex positions D p, side isometries conjugated).
Tile mapped_tile(const Tile& t, const Eigen::Matrix2d& D);

/// Orbifold frames for the tile oc.tile mapped by D: fixed (cone/corner) vertices k = 0, sliding
/// (mirror) vertices k = 1 along their line, pins (group.tiles[].pins) remove their directions.
/// num_vertices: #V of the mesh oc was cut from.
ConstraintFrames orbifold_frames(const OrbifoldCut& oc, int num_vertices, const Eigen::Matrix2d& D);
/// The copy maps of every cut vertex for frames fr (built for the same D); fixed copies sit at
/// their (mapped) tile vertex.
CopyMaps orbifold_copy_maps(const OrbifoldCut& oc, const ConstraintFrames& fr, const Eigen::Matrix2d& D);

/// Frames without a group: vertex v with pinned[v] != 0 sits at pos.row(v) (k = 0), every other
/// vertex is a free pair (k = 2, P = I). pinned: #V, pos: #V by 2. Throws InputError on a size mismatch.
ConstraintFrames pinned_frames(const std::vector<char>& pinned, const RowMat2d& pos);
/// The copy maps of an uncut mesh (copy c = vertex c, A = I).
CopyMaps identity_copy_maps(const ConstraintFrames& fr);

}  // namespace orb
