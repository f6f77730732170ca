#include "orbifold/analysis/map_statistics.h"
#include <cmath>
#include "orbifold/analysis/geodesic_mask.h"
#include "orbifold/core/errors.h"

namespace orb {

nlohmann::json MapStatistics::to_json() const {
  return {{"conformal", K.to_json()},
          {"conformal_away", K_away.to_json()},
          {"area_distortion_mean", area_distortion_mean},
          {"flipped_faces", flipped_faces},
          {"measures", measures_to_json(faces)}};
}

MapStatistics map_statistics(const RowMat3d& V, const RowMat3i& F3, const ParameterizationResult& r,
                             const std::vector<char>& away) {
  MapStatistics s;
  s.faces = face_measures(V, F3, r.uv, r.uv_faces);
  s.K = measure_stats(s.faces.of("conformal"), s.faces.area3d);
  if (!away.empty()) s.K_away = measure_stats_where(s.faces.of("conformal"), s.faces.area3d, away);
  double num = 0, den = 0;
  const Eigen::VectorXd& area_log = s.faces.of("area_log");
  for (Eigen::Index f = 0; f < area_log.size(); ++f) {
    const double a = area_log[f], w = s.faces.area3d[f];
    if (!std::isfinite(a)) continue;
    num += w * std::abs(a);
    den += w;
  }
  s.area_distortion_mean = den > 0 ? num / den : 0;
  s.flipped_faces = r.flipped_faces + r.degenerate_faces;
  return s;
}

}  // namespace orb
