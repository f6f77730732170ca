#pragma once
// Per-face distortion measures of a planar map of a triangle mesh (the rows of measure_table.h:
// conformal K, area_log, dirichlet, lscm, symmetric_dirichlet, ...), and their statistics.
// Flipped faces (det J < 0): conformal is still s1 / s2, finite and blind to orientation (a
// mirrored similarity has K = 1; flips are counted apart, e.g. LayoutMeasurement::flipped_faces);
// area_log is NaN, symmetric_dirichlet inf, lscm finite (a reflection has lscm 4). Zero-area
// images (det J = 0): conformal and symmetric_dirichlet inf, area_log NaN.
#include <string>
#include <vector>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/measure_table.h"
#include "orbifold/core/mesh.h"

namespace orb {

/// Every measure of measure_table() per face (#F each, in table order) and the 3D face areas (#F).
struct FaceMeasures {
  std::vector<Eigen::VectorXd> values;
  Eigen::VectorXd area3d;
  /// The values of the measure named `name`; throws InputError listing the measures.
  const Eigen::VectorXd& of(const std::string& name) const;
};

/// Measures of the map from the 3D faces V/F3 (#F by 3 into V, #V by 3) to the plane faces
/// uv/Fuv (#F by 3 into uv, #UV by 2). Throws InputError if F3 and Fuv differ in rows or an index
/// is out of range.
FaceMeasures face_measures(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv);

/// Statistics of per-face values over the finite ones (count of the others in nonfinite).
/// weighted_mean uses weights (#F, e.g. 3D areas); median/p95/p99 are nearest-rank quantiles of
/// the plain values. An empty (or all non-finite) input gives zeros.
struct MeasureStats {
  int count = 0, nonfinite = 0;
  double mean = 0, weighted_mean = 0, median = 0, p95 = 0, p99 = 0, max = 0, min = 0;
  nlohmann::json to_json() const;
};
/// Throws InputError if weights is non-empty and differs in size from values.
MeasureStats measure_stats(const Eigen::VectorXd& values, const Eigen::VectorXd& weights = Eigen::VectorXd());

/// Per measure (table order) the statistics weighted by the 3D areas: {"conformal": {...}, ...}.
nlohmann::json measures_to_json(const FaceMeasures& m);

}  // namespace orb
