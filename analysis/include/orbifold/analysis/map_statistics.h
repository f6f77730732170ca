#pragma once
// The numbers a study reports for one planar map of a mesh (a compared method, a refinement
// level): every per-face measure, the statistics of K over all faces and over the faces away
// from the marks, the mean area distortion and the flipped faces.
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/embeddings/parameterization.h"

namespace orb {

struct MapStatistics {
  FaceMeasures faces;       ///< every measure per face (#F)
  MeasureStats K;           ///< conformal distortion, weighted_mean by 3D area
  MeasureStats K_away;      ///< the same over the faces of the away mask (count 0 if none)
  /// Area-weighted mean of |log(A_uv / A_3d)| with total areas normalized (0: equiareal).
  double area_distortion_mean = 0;
  int flipped_faces = 0;    ///< the result's flipped + degenerate faces
  nlohmann::json to_json() const;  ///< {"conformal": K, "conformal_away": K_away, "area_distortion_mean", "flipped_faces", "measures"}
};

/// Statistics of r on the surface V/F3 (#V by 3, #F by 3; row f of r.uv_faces is face f).
/// away: #F mask (faces_away_from) or empty (K_away left zero). Throws InputError on sizes.
MapStatistics map_statistics(const RowMat3d& V, const RowMat3i& F3, const ParameterizationResult& r,
                             const std::vector<char>& away = {});

}  // namespace orb
