#pragma once
// One result for every parameterization method (orbifold Tutte, fixed-boundary Tutte, ...):
// corner UVs on a cut mesh, the method and the options it ran with, status, per-face measures,
// solver and timings; brief_report() is a one/two-line summary, to_json() the full record.
#include <string>
#include <vector>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include "orbifold/core/mesh.h"
#include "orbifold/embeddings/map_quality.h"
#include "orbifold/embeddings/map_status.h"

namespace orb {

/// Seconds per stage (stages a method does not have stay 0).
struct StageTimes {
  double validate = 0, cut = 0, weights = 0, assemble = 0, analyze = 0, factorize = 0, solve = 0,
         shape_fix = 0, measure = 0, total = 0;
  /// Sum of the stages (everything but total).
  double sum() const;
  nlohmann::json to_json() const;  ///< {"validate": s, ..., "total": s}
};

struct ParameterizationResult {
  std::string method;             ///< "orbifold-tutte", "tutte-fixed-boundary", ...
  nlohmann::json options = nlohmann::json::object();  ///< the options it ran with
  MapStatus status = MapStatus::Ok;
  std::string message;            ///< why the status is not ok (every finding's message)
  RowMat2d uv;                    ///< #Vc by 2, one UV per vertex of the cut mesh
  RowMat3i uv_faces;              ///< #F by 3 rows of uv: corner (f, k) of the mesh has uv.row(uv_faces(f, k)) (cut orientation)
  /// Exact orientation census (measure.h face_orientation): flipped = negative, degenerate =
  /// zero, collapsed = positive but below double-precision resolution.
  int flipped_faces = 0, degenerate_faces = 0, collapsed_faces = 0;
  /// What the status rests on: flipped / zero-area / collapsed faces, extreme distortion, each
  /// with its faces, their region and a hint (map_quality.h); empty for a clean map.
  std::vector<MapWarning> findings;
  Eigen::VectorXd distortion;     ///< #F conformal distortion sigma_max / sigma_min (inf if degenerate)
  double distortion_mean = 0;     ///< area-weighted mean (3D areas)
  double distortion_max = 0;
  double harmonic_residual = 0;   ///< relative residual of the method's convex-combination equations
  int unknowns = 0;
  std::string solver;             ///< which linear-solver path ran
  int solver_iterations = 0;      ///< iterative paths: CG iterations; 0 for direct ones
  double solver_residual = 0;     ///< iterative paths: relative residual reached
  StageTimes times;

  ParameterizationResult() = default;
  ParameterizationResult(const ParameterizationResult&) = default;
  ParameterizationResult(ParameterizationResult&&) noexcept = default;
  ParameterizationResult& operator=(const ParameterizationResult&) = default;
  ParameterizationResult& operator=(ParameterizationResult&&) noexcept = default;
  virtual ~ParameterizationResult() = default;
  /// Ok or a warning status (CollapsedFaces, ExtremeDistortion): the map is bijective.
  bool usable() const { return is_usable(status); }
  /// One or two lines: method, status, faces/flips, distortion, residual, time, solver.
  virtual std::string brief_report() const;
  /// method, options, status, usable, message, counts, measures, solver, timings_s.
  virtual nlohmann::json to_json() const;
};

}  // namespace orb
