#include "orbifold/experiments/experiment.h"
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/groups/group_json.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

namespace {

/// Strict reader of one JSON object: typed getters, unknown keys rejected with their path.
class Obj {
public:
  Obj(const json& j, std::string path) : j_(j), path_(std::move(path)) {
    if (!j_.is_object()) throw ConfigError(path_ + ": expected an object, found " + std::string(j_.type_name()));
  }
  bool has(const std::string& k) const { return j_.contains(k); }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }
  const json& raw(const std::string& k) { seen_.insert(k); return j_.at(k); }
  template <class T>
  void get(const std::string& k, T& out) {
    if (!has(k)) return;
    const json& v = raw(k);
    check_type<T>(v, key(k));
    out = v.get<T>();
  }
  Obj sub(const std::string& k) { return Obj(raw(k), key(k)); }
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key()))
        throw ConfigError(key(it.key()) + ": unknown key" + hint());
  }
  void allow(std::vector<std::string> keys) { allowed_ = std::move(keys); }
private:
  template <class T>
  static void check_type(const json& v, const std::string& k) {
    if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) throw ConfigError(k + ": expected true or false, found " + v.dump());
    } else if constexpr (std::is_same_v<T, int>) {
      if (!v.is_number_integer()) throw ConfigError(k + ": expected an integer, found " + v.dump());
    } else if constexpr (std::is_same_v<T, double>) {
      if (!v.is_number()) throw ConfigError(k + ": expected a number, found " + v.dump());
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!v.is_string()) throw ConfigError(k + ": expected a string, found " + v.dump());
    }
  }
  std::string hint() const {
    if (allowed_.empty()) return "";
    std::string s = " (expected one of: ";
    for (size_t i = 0; i < allowed_.size(); ++i) s += (i ? ", " : "") + allowed_[i];
    return s + ")";
  }
  const json& j_;
  std::string path_;
  std::set<std::string> seen_;
  std::vector<std::string> allowed_;
};

template <class F>
auto wrap(const std::string& key, F&& f) {
  try {
    return f();
  } catch (const InputError& e) {
    throw ConfigError(key + ": " + e.what());
  }
}

void parse_run(Obj& o, RunConfig& r) {
  o.get("name", r.name);
  o.get("group", r.group);
  o.get("group_file", r.group_file);
  if (o.has("marks")) {
    const json& m = o.raw("marks");
    if (m.is_string() && m.get<std::string>() == "auto") {
      r.marks.clear();
    } else if (m.is_array()) {
      r.marks.clear();
      for (size_t i = 0; i < m.size(); ++i) {
        if (!m[i].is_number_integer())
          throw ConfigError(o.key("marks") + "[" + std::to_string(i) + "]: expected a vertex id, found " + m[i].dump());
        r.marks.push_back(m[i].get<int>());
      }
    } else {
      throw ConfigError(o.key("marks") + ": expected a list of vertex ids or \"auto\", found " + m.dump());
    }
  }
  std::string s;
  if (o.has("weights")) { o.get("weights", s); r.embed.weights = wrap(o.key("weights"), [&] { return weight_type_from_string(s); }); }
  if (o.has("negative_weights")) {
    o.get("negative_weights", s);
    r.embed.negative_weights = wrap(o.key("negative_weights"), [&] { return negative_policy_from_string(s); });
  }
  if (o.has("ordering")) { o.get("ordering", s); r.embed.ordering = wrap(o.key("ordering"), [&] { return ordering_from_string(s); }); }
  if (o.has("solver")) { o.get("solver", s); r.embed.solver = wrap(o.key("solver"), [&] { return linear_solver_from_string(s); }); }
  o.get("shape_fix", r.embed.shape_fix);
  if (o.has("tile_shape")) {
    const json& t = o.raw("tile_shape");
    const bool ok = t.is_array() && t.size() == 2 && t[0].is_array() && t[1].is_array() && t[0].size() == 2 &&
                    t[1].size() == 2 && t[0][0].is_number() && t[0][1].is_number() && t[1][0].is_number() &&
                    t[1][1].is_number();
    if (!ok) throw ConfigError(o.key("tile_shape") + ": expected a 2x2 array of numbers [[a, b], [c, d]], found " + t.dump());
    r.embed.tile_shape << t[0][0].get<double>(), t[0][1].get<double>(), t[1][0].get<double>(), t[1][1].get<double>();
  }
  if (o.has("cut_seed")) {
    int seed = 0;
    o.get("cut_seed", seed);
    if (seed < 0) throw ConfigError(o.key("cut_seed") + ": expected a non-negative integer");
    r.embed.cut_seed = static_cast<unsigned>(seed);
  }
  o.get("max_residual", r.embed.max_residual);
  o.get("memory_budget_mb", r.embed.memory_budget_mb);
  o.get("cg_tolerance", r.embed.cg_tolerance);
  o.get("amg_min_unknowns", r.embed.amg_min_unknowns);
  std::string why;
  if (!r.embed.valid(&why)) throw ConfigError((o.key("").empty() || o.key("") == "." ? std::string("options") : o.key("")) + ": " + why);
  if (r.group_file.empty()) wrap(o.key("group"), [&] { find_group(r.group); return 0; });
}

const std::vector<std::string> kRunKeys = {"name", "group", "group_file", "marks", "weights", "negative_weights",
                                           "solver", "shape_fix", "max_residual", "tile_shape", "cut_seed", "memory_budget_mb", "ordering",
                                           "cg_tolerance", "amg_min_unknowns"};

}  // namespace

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

ExperimentConfig parse_experiment(const json& j, const std::string& source, const std::string& source_dir) {
  ExperimentConfig c;
  c.source_dir = source_dir;
  c.name = fs::path(source).stem().string();
  Obj o(j, "");
  try {
    o.allow({"name", "description", "mesh", "outputs", "runs", "group", "group_file", "marks", "weights",
             "negative_weights", "solver", "shape_fix", "max_residual", "tile_shape", "cut_seed", "memory_budget_mb", "ordering",
             "cg_tolerance", "amg_min_unknowns"});
    o.get("name", c.name);
    o.get("description", c.description);
    if (o.has("mesh")) {
      Obj m = o.sub("mesh");
      m.allow({"file", "generator", "params", "repair"});
      m.get("file", c.mesh.file);
      m.get("generator", c.mesh.generator);
      m.get("repair", c.mesh.repair);
      if (m.has("file") && m.has("generator")) throw ConfigError("mesh: give either \"file\" or \"generator\", not both");
      if (m.has("params")) {
        Obj p = m.sub("params");
        const json& pj = m.raw("params");
        for (auto it = pj.begin(); it != pj.end(); ++it) {
          double v = 0;
          p.get(it.key(), v);
          c.mesh.params[it.key()] = v;
        }
        p.finish();
      }
      if (c.mesh.file.empty()) {
        const auto& names = generator_names();
        if (std::find(names.begin(), names.end(), c.mesh.generator) == names.end()) {
          std::string all;
          for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
          throw ConfigError("mesh.generator: unknown generator '" + c.mesh.generator + "' (expected one of: " + all + ")");
        }
        const auto& allowed = generator_parameters(c.mesh.generator);
        for (const auto& [k, v] : c.mesh.params)
          if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
            std::string all;
            for (const auto& n : allowed) all += (all.empty() ? "" : ", ") + n;
            throw ConfigError("mesh.params." + k + ": unknown parameter of generator '" + c.mesh.generator +
                              "' (expected one of: " + all + ")");
          }
      }
      m.finish();
    }
    if (o.has("outputs")) {
      Obj out = o.sub("outputs");
      out.allow({"obj", "summary", "png", "svg", "tiling", "image_width"});
      out.get("obj", c.outputs.obj);
      out.get("summary", c.outputs.summary);
      out.get("png", c.outputs.png);
      out.get("svg", c.outputs.svg);
      out.get("tiling", c.outputs.tiling);
      out.get("image_width", c.outputs.image_width);
      std::string why;
      if (!c.outputs.valid(&why)) throw ConfigError("outputs: " + why);
      out.finish();
    }
    RunConfig base;
    base.name = "run";
    parse_run(o, base);
    if (o.has("runs")) {
      const json& rs = o.raw("runs");
      if (!rs.is_array() || rs.empty()) throw ConfigError("runs: expected a non-empty list of run objects");
      std::set<std::string> names;
      for (size_t i = 0; i < rs.size(); ++i) {
        RunConfig r = base;
        r.name = "run" + std::to_string(i);
        Obj ro(rs[i], "runs[" + std::to_string(i) + "]");
        ro.allow(kRunKeys);
        parse_run(ro, r);
        ro.finish();
        if (!names.insert(r.name).second) throw ConfigError("runs[" + std::to_string(i) + "].name: duplicate run name '" + r.name + "'");
        c.runs.push_back(r);
      }
    } else {
      c.runs.push_back(base);
    }
    o.finish();
  } catch (const ConfigError& e) {
    throw ConfigError(source + ": " + e.what());
  } catch (const json::exception& e) {
    throw ConfigError(source + ": " + e.what());
  }
  return c;
}

ExperimentConfig load_experiment(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IOError(path + ": cannot open experiment file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ConfigError(path + ": invalid JSON (" + e.what() + ")");
  }
  return parse_experiment(j, path, fs::path(path).parent_path().string());
}

json resolved_json(const ExperimentConfig& c) {
  json j;
  j["name"] = c.name;
  j["description"] = c.description;
  if (!c.mesh.file.empty()) {
    j["mesh"] = {{"file", c.mesh.file}, {"repair", c.mesh.repair}};
  } else {
    json p = json::object();
    for (const auto& [k, v] : c.mesh.params) p[k] = v;
    j["mesh"] = {{"generator", c.mesh.generator}, {"params", p}, {"repair", c.mesh.repair}};
  }
  j["outputs"] = {{"obj", c.outputs.obj}, {"summary", c.outputs.summary}, {"png", c.outputs.png},
                  {"svg", c.outputs.svg}, {"tiling", c.outputs.tiling}, {"image_width", c.outputs.image_width}};
  json runs = json::array();
  for (const auto& r : c.runs) {
    json rj = {{"name", r.name},
               {"weights", to_string(r.embed.weights)},
               {"negative_weights", to_string(r.embed.negative_weights)},
               {"solver", to_string(r.embed.solver)},
               {"shape_fix", r.embed.shape_fix},
               {"max_residual", r.embed.max_residual},
               {"tile_shape", {{r.embed.tile_shape(0, 0), r.embed.tile_shape(0, 1)}, {r.embed.tile_shape(1, 0), r.embed.tile_shape(1, 1)}}},
               {"cut_seed", r.embed.cut_seed},
               {"memory_budget_mb", r.embed.memory_budget_mb},
               {"ordering", to_string(r.embed.ordering)},
               {"cg_tolerance", r.embed.cg_tolerance},
               {"amg_min_unknowns", r.embed.amg_min_unknowns}};
    if (r.group_file.empty()) rj["group"] = r.group; else rj["group_file"] = r.group_file;
    if (r.marks.empty()) rj["marks"] = "auto"; else rj["marks"] = r.marks;
    runs.push_back(rj);
  }
  j["runs"] = runs;
  return j;
}

TriMesh load_mesh_source(const MeshSource& s, const std::string& base_dir) {
  if (!s.file.empty()) {
    PolyMesh p = read_poly_mesh(resolve_path(s.file, base_dir));
    if (s.repair) p = triangulate_polygons(p);
    return to_trimesh(p);
  }
  return make_generated(s.generator, s.params);
}

ExperimentSummary run_experiment(const ExperimentConfig& c, const std::string& out_dir) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  StagedDir stage(out_dir);
  const TriMesh mesh = load_mesh_source(c.mesh, c.source_dir);
  const double t_load = std::chrono::duration<double>(Clock::now() - t0).count();
  ExperimentSummary sum;
  sum.out_dir = out_dir;
  json runs_meta = json::array();
  ExperimentConfig resolved = c;
  for (size_t i = 0; i < c.runs.size(); ++i) {
    const RunConfig& r = c.runs[i];
    WallpaperGroup g = r.group_file.empty() ? find_group(r.group) : load_group_file(resolve_path(r.group_file, c.source_dir));
    std::vector<int> marks = r.marks.empty() ? suggest_marks(mesh, g) : r.marks;
    resolved.runs[i].marks = marks;
    const EmbedResult res = embed(mesh, g, marks, r.embed);
    write_embedding_outputs(stage.path() + "/" + r.name, mesh, g, res, r.embed, c.outputs,
                            {{"run", r.name}, {"marks", marks}});
    ++sum.runs;
    if (res.usable()) ++sum.usable_runs;
    runs_meta.push_back({{"name", r.name}, {"status", to_string(res.status)},
                         {"distortion_mean", res.distortion_mean}, {"total_s", res.times.total}});
  }
  write_text_file_atomic(stage.path() + "/config.resolved.json", resolved_json(resolved).dump(2) + "\n");
  json meta = {{"git_revision", git_revision()},
               {"version", version_string()},
               {"hardware_threads", std::thread::hardware_concurrency()},
               {"mesh", {{"vertices", mesh.num_vertices()}, {"faces", mesh.num_faces()}}},
               {"load_s", t_load},
               {"runs", runs_meta},
               {"total_s", std::chrono::duration<double>(Clock::now() - t0).count()}};
  write_text_file_atomic(stage.path() + "/meta.json", meta.dump(2) + "\n");
  stage.commit();
  return sum;
}

}  // namespace orb
