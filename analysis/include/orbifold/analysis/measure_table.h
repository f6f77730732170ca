#pragma once
// The table of per-face distortion measures of a planar map. Adding a measure is one row in
// analysis/src/measure_table.cpp (name, per-face function, description): face_measures, the
// statistics in summary.json (`measures`), faces.csv and the README list all follow the table.
#include <string>
#include <vector>
#include <Eigen/Core>

namespace orb {

/// What a measure sees of one face of the map from a 3D triangle to the plane.
struct FaceMap {
  Eigen::Matrix2d J;        ///< Jacobian (core/distortion.h face_jacobian; NaN for a zero-area 3D face)
  double det = 0;           ///< det J (NaN if J is not finite; <= 0 for a flipped face)
  double area3d = 0;        ///< 3D face area
  double area_scale = 0;    ///< total 3D area / total UV area over the faces with finite J (NaN if <= 0)
};

/// One measure: its name (JSON key, CSV column), value per face, one-line definition.
struct MeasureDef {
  const char* name;
  double (*per_face)(const FaceMap& f);
  const char* description;
};

/// Every measure, in output order ("conformal" first).
const std::vector<MeasureDef>& measure_table();
/// Row index of the measure named `name`; throws InputError "unknown measure '...' (valid: ...)".
int measure_index(const std::string& name);

}  // namespace orb
