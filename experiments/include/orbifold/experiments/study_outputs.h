#pragma once
// The folder of one map in a study (a compared method, a refinement level): embedding.obj,
// tile.png, conformal_histogram.png / .csv, faces.ply and summary.json; and the histogram
// settings the study kinds share.
#include <string>
#include <vector>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/histogram.h"
#include "orbifold/analysis/map_statistics.h"
#include "orbifold/embeddings/parameterization.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

/// Histograms of K in a study: `bins` equal bins over [1, k_max); k_max 0 = from the data (the
/// largest p99 of K over the study's maps, times 1.05, at least 1.05). log_counts: log count axis.
struct HistogramSettings {
  int bins = 40;
  double k_max = 0;
  bool log_counts = false;
  bool valid(std::string* why) const;
};
/// Reads {"bins", "k_max", "log_counts"} (each optional). Throws ConfigError naming the key.
HistogramSettings parse_histogram_settings(const nlohmann::json& j, const std::string& path);
nlohmann::json to_json(const HistogramSettings& h);
/// The k_max to use for these maps' statistics.
double histogram_k_max(const HistogramSettings& h, const std::vector<const MapStatistics*>& maps);
/// Face-count histogram of K over [1, k_max).
Histogram conformal_histogram(const MapStatistics& s, int bins, double k_max);

/// What a map's picture shows besides the faces.
struct StudyPicture {
  std::string title;
  std::vector<Eigen::Vector2d> outline;                        ///< domain outline (may be empty)
  std::vector<std::pair<Eigen::Vector2d, std::string>> marks;  ///< labelled points
};

/// Writes into dir (created): embedding.obj (cut_mesh with r.uv as vt; needs r.uv rows =
/// cut_mesh vertices), tile.png (faces coloured by K, if oo.png), render.png (the mesh in 3D
/// coloured by K, if oo.png and oo.render, within render_face_budget), conformal_histogram.png (if
/// oo.png) and .csv, faces.ply (every measure per face, u v per vertex) and summary.json =
/// `record` + "statistics" + extra's keys + "outputs". Throws IOError / InputError.
void write_study_outputs(const std::string& dir, const TriMesh& cut_mesh, const ParameterizationResult& r,
                       const MapStatistics& s, const StudyPicture& pic, const Histogram& hist, bool log_counts,
                       const OutputOptions& oo, nlohmann::json record, const nlohmann::json& extra = nlohmann::json::object());

}  // namespace orb
