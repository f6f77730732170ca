#include "kind_parsing.h"
#include "json_checks.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/groups/group_json.h"

using nlohmann::json;

namespace orb::detail {

void read_header(const json& j, std::string& name, std::string& description, OutputOptions* outputs) {
  read_string(j, "", "name", name);
  read_string(j, "", "description", description);
  if (!outputs || !j.contains("outputs")) return;
  const json& o = j.at("outputs");
  expect_object(o, "outputs");
  check_known_keys(output_option_table(), o, "outputs", {});
  read_options(output_option_table(), o, "outputs", *outputs);
  std::string why;
  if (!outputs->valid(&why)) throw ConfigError("outputs: " + why);
}

json without_keys(const json& o, const std::vector<std::string>& keys) {
  json r = json::object();
  for (auto it = o.begin(); it != o.end(); ++it) {
    bool drop = false;
    for (const auto& k : keys) drop = drop || k == it.key();
    if (!drop) r[it.key()] = it.value();
  }
  return r;
}

void claim_run_name(const std::string& path, const std::string& name, std::set<std::string>& taken, const std::string& what) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    throw ConfigError(path + ".name: '" + name + "' cannot name a folder");
  if (!taken.insert(name).second) throw ConfigError(path + ".name: duplicate " + what + " name '" + name + "'");
}

const TriMesh& MeshCache::get(const MeshSource& s) {
  const std::string key = mesh_source_json(s).dump();
  auto it = meshes_.find(key);
  if (it == meshes_.end()) it = meshes_.emplace(key, load_mesh_source(s, dir_)).first;
  return it->second;
}

WallpaperGroup run_group(const RunConfig& r, const std::string& dir) {
  return r.group_file.empty() ? find_group(r.group) : load_group_file(resolve_path(r.group_file, dir));
}

json extras_by_name(const std::vector<RunRecord>& records) {
  json per = json::object();
  for (const RunRecord& r : records) per[r.name] = r.extra;
  return per;
}

}  // namespace orb::detail
