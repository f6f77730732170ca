#pragma once
// Kind "embed" (the default): one mesh x a list of runs, each an orbifold embedding with its own
// group, marks and run options. Defaults live in code (member initializers and the option
// tables); unknown keys and wrong types are ConfigError naming the key path.
#include <map>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

struct MeshSource {
  std::string file;                       ///< a mesh file (OBJ/OFF/PLY), or
  std::string generator = "bumpy_blob";   ///< a generator name (core/generators.h)
  std::map<std::string, double> params;   ///< generator parameters
  bool repair = false;                    ///< triangulate polygons / drop unreferenced vertices
};

/// Parses {"file": ...} or {"generator": ..., "params": {...}}; `path` prefixes messages.
MeshSource parse_mesh_source(const nlohmann::json& j, const std::string& path);
nlohmann::json mesh_source_json(const MeshSource& s);
/// Resolves a mesh path: "shared:<rel>" means <shared>/<rel> with <shared> = $ORB_SHARED_DIR or
/// the folder `shared` beside the repository; relative paths resolve against base_dir.
std::string resolve_path(const std::string& p, const std::string& base_dir);
TriMesh load_mesh_source(const MeshSource& s, const std::string& base_dir);

/// One embedding: the group, its marks and every run option (run_option_table()).
struct RunConfig {
  std::string name;
  std::string group = "442";
  std::string group_file;      ///< a user group JSON instead of a built-in group
  std::vector<int> marks;      ///< empty = choose automatically
  EmbedOptions embed;
};
/// The keys of a run object besides the run options.
const std::vector<std::string>& run_config_keys();
/// Reads the run keys present in `obj` over `r` (so a run inherits the top-level defaults).
/// `path` prefixes messages ("runs[2]"). Validates the options. Throws ConfigError.
void read_run_config(const nlohmann::json& obj, const std::string& path, RunConfig& r);
nlohmann::json run_config_json(const RunConfig& r);

struct ExperimentConfig {
  std::string name = "experiment";
  std::string description;
  MeshSource mesh;
  std::vector<RunConfig> runs;  ///< at least one (the top-level settings when "runs" is absent)
  OutputOptions outputs;
  std::string source_dir;       ///< folder of the JSON file (relative paths resolve against it)
};

/// Parses and validates an "embed" experiment. Throws ConfigError "<file>: <key path>: ...".
ExperimentConfig parse_embed_experiment(const nlohmann::json& j, const ExperimentSource& src);
/// The config with every default filled in (what gets saved as config.resolved.json).
nlohmann::json resolved_json(const ExperimentConfig& c);
/// The kind's Experiment over a parsed config.
std::unique_ptr<Experiment> make_embed_experiment(ExperimentConfig c);

}  // namespace orb
