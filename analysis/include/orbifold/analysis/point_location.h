#pragma once
// Point location modulo the group: which group element g and which triangle f of an embedding
// contain a plane point p, i.e. g^-1(p) lies in triangle f of the embedding (uv, F). With a
// bijective orbifold embedding the images g(embedding) cover the plane once, so (g, f) is unique
// up to shared edges. Used for tilings, surface maps and patterns.
#include <vector>
#include <Eigen/Core>
#include "orbifold/core/mesh.h"
#include "orbifold/groups/group.h"

namespace orb {

struct PlaneLocation {
  bool found = false;
  int element = -1;          ///< index into the locator's elements
  Isometry g;                ///< that element
  int face = -1;             ///< row of F
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();  ///< of g^-1(p) in the face (sum 1)
};

/// Locates points in the images of one planar triangulation under a list of isometries, with a
/// uniform grid over the triangulation (about one face per cell).
class GroupPointLocator {
public:
  /// uv: #UV by 2; F: #F by 3 rows of uv (either orientation); elements: the isometries tried,
  /// in order (e.g. group_elements_near(tile, radius), identity first). Throws InputError on an
  /// index out of range or an empty element list.
  GroupPointLocator(const RowMat2d& uv, const RowMat3i& F, std::vector<Isometry> elements);
  /// The first element (in list order) whose image contains p, and the face; found = false if
  /// none does. tol: barycentric slack (points on a shared edge belong to the first face found).
  PlaneLocation locate(const Eigen::Vector2d& p, double tol = 1e-12) const;
  /// Every (element, face) pair whose image contains p within tol, in element order (points on
  /// shared edges or on copies of a seam appear more than once). Used to check bijectivity.
  std::vector<PlaneLocation> locate_all(const Eigen::Vector2d& p, double tol = 1e-12) const;
  /// The face of the triangulation itself containing q (-1 if none); barycentric into *bary.
  int locate_face(const Eigen::Vector2d& q, Eigen::Vector3d* bary = nullptr, double tol = 1e-12) const;
  const std::vector<Isometry>& elements() const { return elements_; }
private:
  RowMat2d uv_;
  RowMat3i F_;
  std::vector<Isometry> elements_;
  Eigen::Vector2d lo_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<int> cell_start_, cell_faces_;
};

/// A locator over the elements of the group of `tile` near it (group_elements_near(tile, radius)).
/// Throws ConfigError as group_elements_near does.
GroupPointLocator group_point_locator(const RowMat2d& uv, const RowMat3i& F, const Tile& tile, double radius);

}  // namespace orb
