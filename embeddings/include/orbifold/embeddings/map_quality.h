#pragma once
// The face part of a map's status: flipped or zero-area faces (not bijective: a failure), faces
// collapsed below double precision and extreme conformal distortion (bijective but poor: a
// warning). Each finding names its faces, where they lie on the mesh and the mark nearest them.
#include <string>
#include <vector>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include "orbifold/core/mesh.h"
#include "orbifold/embeddings/map_status.h"
#include "orbifold/embeddings/measure.h"

namespace orb {

/// Max conformal distortion K (over faces that are not collapsed) above which a bijective map
/// gets the status ExtremeDistortion.
constexpr double kExtremeDistortion = 1e3;

/// Where a set of faces lies on the mesh: one vertex-connected component of them.
struct FaceRegion {
  int faces = 0;                   ///< faces in this region
  std::vector<int> first_faces;    ///< up to 10 of their ids, ascending
  int min_vertex = -1, max_vertex = -1;  ///< smallest and largest mesh vertex id of their corners
  int center_vertex = -1;          ///< the region's vertex nearest the centroid of its corners
  Eigen::Vector3d box_min = Eigen::Vector3d::Zero(), box_max = Eigen::Vector3d::Zero();  ///< 3D bounding box
  int nearest_mark = -1;           ///< index (in the marks) of the mark nearest center_vertex in 3D; -1 if none
  int nearest_mark_vertex = -1;
  double nearest_mark_distance = 0;  ///< its 3D distance to center_vertex, in the mesh's units
  nlohmann::json to_json() const;
  std::string text() const;        ///< "faces 3, 7, ... around vertex 12 (vertices 10..40, box ...), nearest mark ..."
};

/// The vertex-connected components of `faces` (ids of rows of F3, #F by 3 into V, #V by 3), the
/// largest first. Positions are reported as V * unit + center (the mesh's own units when V is
/// normalized). marks: mesh vertex ids (may be empty).
std::vector<FaceRegion> face_regions(const RowMat3d& V, const RowMat3i& F3, const std::vector<int>& faces,
                                     const std::vector<int>& marks, double unit = 1.0,
                                     const Eigen::Vector3d& center = Eigen::Vector3d::Zero());

/// One finding about a map: kind "flipped-faces", "degenerate-faces", "collapsed-faces" or
/// "extreme-distortion", the faces involved (by region) and a one-line message with the cause
/// and a hint.
struct MapWarning {
  std::string kind;
  int faces = 0;
  std::vector<FaceRegion> regions;  ///< at most 5, the largest first
  int more_regions = 0;             ///< regions beyond those listed
  double max_distortion = 0;        ///< extreme-distortion: the largest K among its faces
  std::string message;
  nlohmann::json to_json() const;
};

/// The mesh the findings refer to (V in normalized units, see face_regions), its faces in mesh
/// vertex ids (#F by 3) and the marks (mesh vertex ids, in mark order).
struct MapQualityInput {
  const RowMat3d* V = nullptr;
  const RowMat3i* F3 = nullptr;
  std::vector<int> marks;
  double unit = 1.0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  /// Why distortion could be extreme beyond the marks' placement (e.g. clamped weights); "" = none known.
  std::string distortion_cause;
};

/// Findings and the face part of the status: FlippedFaces if any face is flipped or has zero
/// area, else CollapsedFaces if any is collapsed, else ExtremeDistortion if a non-collapsed face
/// has K > kExtremeDistortion, else Ok. K: #F per-face conformal distortion (same face order).
struct FaceVerdict {
  MapStatus status = MapStatus::Ok;
  std::string message;              ///< every finding's message, "; "-joined ("" if Ok)
  std::vector<MapWarning> findings; ///< in the order flipped, degenerate, collapsed, extreme
};
FaceVerdict face_verdict(const FaceOrientation& o, const Eigen::VectorXd& K, const MapQualityInput& in);

}  // namespace orb
