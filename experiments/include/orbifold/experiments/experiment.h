#pragma once
// Experiments are JSON files (README "Experiments"). Defaults live in code (ExperimentConfig's
// member initializers); unknown keys and wrong types are ConfigError naming the key path.
// Every output folder records the resolved config, the git revision and the timings.
#include <map>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

struct MeshSource {
  std::string file;                       ///< a mesh file (OBJ/OFF/PLY), or
  std::string generator = "bumpy_blob";   ///< a generator name (core/generators.h)
  std::map<std::string, double> params;   ///< generator parameters
  bool repair = false;                    ///< triangulate polygons / drop unreferenced vertices
};

struct RunConfig {
  std::string name;
  std::string group = "442";
  std::string group_file;      ///< a user group JSON instead of a built-in group
  std::vector<int> marks;      ///< empty = choose automatically
  EmbedOptions embed;
};

struct ExperimentConfig {
  std::string name = "experiment";
  std::string description;
  MeshSource mesh;
  std::vector<RunConfig> runs;  ///< at least one (the top-level settings when "runs" is absent)
  OutputOptions outputs;
  std::string source_dir;       ///< folder of the JSON file (relative paths resolve against it)
};

/// Parses and validates; `source` names the file for messages. Throws ConfigError.
ExperimentConfig parse_experiment(const nlohmann::json& j, const std::string& source, const std::string& source_dir);
ExperimentConfig load_experiment(const std::string& path);
/// The config with every default filled in (what gets saved as config.resolved.json).
nlohmann::json resolved_json(const ExperimentConfig& c);

/// Resolves a mesh path: "shared:<rel>" means <shared>/<rel> with <shared> = $ORB_SHARED_DIR or
/// the folder `shared` beside the repository; relative paths resolve against base_dir.
std::string resolve_path(const std::string& p, const std::string& base_dir);
TriMesh load_mesh_source(const MeshSource& s, const std::string& base_dir);

struct ExperimentSummary {
  std::string out_dir;
  int runs = 0, usable_runs = 0;
};
/// Runs every run, writing <out_dir>/ (staged: nothing is left under that name on failure).
ExperimentSummary run_experiment(const ExperimentConfig& c, const std::string& out_dir);

}  // namespace orb
