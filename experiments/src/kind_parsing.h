#pragma once
// Internal to the experiment kinds: the pieces every kind's parser and run loop share — the file
// header (name, description, outputs), a run's folder name, the run-option part of an object,
// the file name in front of every parse error, meshes read once by source, a run's group.
#include <map>
#include <set>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/core/mesh.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/outputs.h"
#include "orbifold/groups/group.h"

namespace orb::detail {

/// Reads the top level's "name" and "description" (strings) and, if `outputs` is not null, its
/// "outputs" object (keys of output_option_table(), validated). Throws ConfigError at the key.
void read_header(const nlohmann::json& j, std::string& name, std::string& description, OutputOptions* outputs);

/// A copy of object `o` without `keys` (e.g. the run options of an entry that also has kind keys).
nlohmann::json without_keys(const nlohmann::json& o, const std::vector<std::string>& keys);

/// Checks that `name` can name a folder and is not in `taken`, then adds it. Throws ConfigError
/// "<path>.name: ..." (`what` names the entries in the duplicate message: "run", "map", ...).
void claim_run_name(const std::string& path, const std::string& name, std::set<std::string>& taken, const std::string& what);

/// Calls parse(); a ConfigError or JSON error gets the experiment file's name in front.
template <class F>
auto with_file_name(const ExperimentSource& src, F&& parse) -> decltype(parse()) {
  try {
    return parse();
  } catch (const ConfigError& e) {
    throw ConfigError(src.file + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(src.file + ": " + e.what());
  }
}

/// Meshes of an experiment, each read once by its source (relative files against `dir`).
class MeshCache {
public:
  explicit MeshCache(std::string dir) : dir_(std::move(dir)) {}
  /// Throws what load_mesh_source throws; the reference stays valid while the cache lives.
  const TriMesh& get(const MeshSource& s);

private:
  std::string dir_;
  std::map<std::string, TriMesh> meshes_;
};

/// The group of a run: its group_file (relative to dir) if given, else the table's group.
WallpaperGroup run_group(const RunConfig& r, const std::string& dir);

/// Per run record, its name -> extra (the kinds' block in meta.json).
nlohmann::json extras_by_name(const std::vector<RunRecord>& records);

}  // namespace orb::detail
