#pragma once
// Scoring any UV layout of a 3D triangle mesh (orbifold's own or another tool's) with the
// distortion measures of distortion_measures.h, after checking that the two fit together.
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/distortion_measures.h"

namespace orb {

/// The measures of one layout and its face census.
struct LayoutMeasurement {
  FaceMeasures faces;       ///< every measure per face (#F)
  MeasureStats conformal;   ///< statistics of faces.of("conformal"), weighted by the 3D areas
  int flipped_faces = 0;    ///< exactly negative signed UV area (their K is still measured)
  /// Exactly positive but below the resolution of the layout's coordinates (embeddings/measure.h
  /// collapsed_area_bound of the UV bounding-box diagonal); measured too.
  int collapsed_faces = 0;
  /// The `distortion` block of embed's summary.json (area_weighted_mean, max; -1 for an infinite
  /// max) plus the other statistics of K (mean, median, p95, p99, min, count, nonfinite).
  nlohmann::json distortion_json() const;
  /// Header `face,area_3d,<measure>...` (measure_table() order), one row per face.
  std::string faces_csv() const;
};

/// Measures the map from the 3D faces V/F3 (#V by 3; #F by 3) to uv/Fuv (#UV by 2; #F by 3; row f
/// of both is the same face). Throws InputError naming what was found: different face counts, an
/// index out of range, non-finite positions or UVs, zero-area 3D faces or UV faces of exactly
/// zero area (first few face ids listed).
LayoutMeasurement measure_layout(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv);

}  // namespace orb
