#pragma once
// Internal to the study kinds (compare, refinement): the keys they share — mesh, one run (group
// or group_file, marks, the run options of run_option_table()), away_radius, histogram, outputs —
// parsed once, and the group / marks resolution at run time.
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/study_outputs.h"

namespace orb::detail {

struct StudyConfig {
  std::string name, description, source_dir;
  MeshSource mesh;
  RunConfig run;             ///< group, marks and the run options (run.name unused)
  double away_radius = 0.05; ///< statistics "away" skip faces within this fraction of the bounding-box diagonal of a mark
  HistogramSettings histogram;
  OutputOptions outputs;
};

/// The shared keys (besides kind-specific ones in `extra_keys`). Throws ConfigError.
StudyConfig parse_study_config(const nlohmann::json& j, const ExperimentSource& src,
                               const std::vector<std::string>& extra_keys);
/// The shared keys of the resolved JSON.
nlohmann::json study_config_json(const StudyConfig& c, const std::string& kind);

/// The group of the run (built-in or file) and the marks (automatic if none were given).
WallpaperGroup study_group(const StudyConfig& c);
std::vector<int> study_marks(const StudyConfig& c, const TriMesh& mesh, const WallpaperGroup& g);

/// Labelled UV points of the marks' copies in an orbifold cut (every copy of each mark).
std::vector<std::pair<Eigen::Vector2d, std::string>> mark_points(const WallpaperGroup& g, const EmbedResult& r,
                                                                 const RowMat2d& uv, const std::vector<int>& marks);

}  // namespace orb::detail
