#pragma once
// Per-face distortion measures of a planar map of a triangle mesh, and their statistics.
// For a face with Jacobian J (2 by 2, singular values s1 >= s2; core/distortion.h face_jacobian):
//   conformal            K = s1 / s2                        (1 for a similarity; inf if degenerate)
//   area_log             log((A_uv / sum A_uv) / (A_3d / sum A_3d)), totals normalized (0: equiareal)
//   dirichlet            |J|_F^2 = s1^2 + s2^2              (2 for an isometry)
//   lscm                 (J00 - J11)^2 + (J01 + J10)^2      (0 for a similarity; core's LSCM(M))
//   symmetric_dirichlet  |J|_F^2 + |J^-1|_F^2               (4 for an isometry; inf if degenerate)
// Flipped faces (det J <= 0) give NaN area_log and inf conformal / symmetric_dirichlet.
#include <string>
#include <vector>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include "orbifold/core/mesh.h"

namespace orb {

/// One measure of the table above.
enum class FaceMeasure { Conformal, AreaLog, Dirichlet, Lscm, SymmetricDirichlet };
const char* to_string(FaceMeasure m);  ///< "conformal", "area_log", "dirichlet", "lscm", "symmetric_dirichlet"
FaceMeasure face_measure_from_string(const std::string& s);  ///< throws InputError listing the names
const std::vector<FaceMeasure>& all_face_measures();

/// Every measure per face (#F each) and the 3D face areas (#F).
struct FaceMeasures {
  Eigen::VectorXd conformal, area_log, dirichlet, lscm, symmetric_dirichlet, area3d;
  const Eigen::VectorXd& of(FaceMeasure m) const;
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

/// Per measure the statistics weighted by the 3D areas: {"conformal": {...}, ...}.
nlohmann::json measures_to_json(const FaceMeasures& m);

}  // namespace orb
