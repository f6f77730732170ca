// The "mesh" object of an experiment: a file or a generator, and how paths resolve.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include "json_checks.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/embed_experiment.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

MeshSource parse_mesh_source(const json& m, const std::string& path) {
  using namespace detail;
  MeshSource s;
  expect_object(m, path);
  only_keys(m, path, {"file", "generator", "params", "repair"});
  if (m.contains("file") && m.contains("generator"))
    throw ConfigError(path + ": give either \"file\" or \"generator\", not both");
  read_string(m, path, "file", s.file);
  read_string(m, path, "generator", s.generator);
  read_bool(m, path, "repair", s.repair);
  if (m.contains("params")) {
    const json& p = m.at("params");
    expect_object(p, key_path(path, "params"));
    for (auto it = p.begin(); it != p.end(); ++it) {
      if (!it->is_number())
        throw ConfigError(key_path(path, "params." + it.key()) + ": expected a number, found " + it->dump());
      s.params[it.key()] = it->get<double>();
    }
  }
  if (s.file.empty()) {
    const auto& names = generator_names();
    if (std::find(names.begin(), names.end(), s.generator) == names.end()) {
      std::string all;
      for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
      throw ConfigError(key_path(path, "generator") + ": unknown generator '" + s.generator + "' (expected one of: " + all + ")");
    }
    const auto& allowed = generator_parameters(s.generator);
    for (const auto& [k, v] : s.params)
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        std::string all;
        for (const auto& n : allowed) all += (all.empty() ? "" : ", ") + n;
        throw ConfigError(key_path(path, "params." + k) + ": unknown parameter of generator '" + s.generator +
                          "' (expected one of: " + all + ")");
      }
  } else if (!s.params.empty()) {
    throw ConfigError(key_path(path, "params") + ": parameters are for generators, not for a mesh file");
  }
  return s;
}

json mesh_source_json(const MeshSource& s) {
  if (!s.file.empty()) return {{"file", s.file}, {"repair", s.repair}};
  json p = json::object();
  for (const auto& [k, v] : s.params) p[k] = v;
  return {{"generator", s.generator}, {"params", p}, {"repair", s.repair}};
}

std::string resolve_path(const std::string& p, const std::string& base_dir) {
  if (p.rfind("shared:", 0) == 0) {
    const char* env = std::getenv("ORB_SHARED_DIR");
    std::string shared = env && *env ? env : (fs::path(ORB_SOURCE_DIR) / ".." / "shared").string();
    return (fs::path(shared) / p.substr(7)).lexically_normal().string();
  }
  fs::path q(p);
  if (q.is_relative() && !base_dir.empty()) q = fs::path(base_dir) / q;
  return q.lexically_normal().string();
}

TriMesh load_mesh_source(const MeshSource& s, const std::string& base_dir) {
  if (!s.file.empty()) {
    PolyMesh p = read_poly_mesh(resolve_path(s.file, base_dir));
    if (s.repair) p = triangulate_polygons(p);
    return to_trimesh(p);
  }
  return make_generated(s.generator, s.params);
}

}  // namespace orb
