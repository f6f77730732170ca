// Kind "map": surface-to-surface maps through a common orbifold (analysis/surface_map.h), one
// run folder per map with what `orbifold map` writes (map_outputs.h).
//   {"kind": "map", "outputs": {"png": true, "image_width": 1600},  (top-level run options are defaults)
//    "maps": [{"name": "max_to_julius", "a": {"file": "shared:meshes/max_map.off"},
//              "b": {"file": "shared:meshes/julius_map.off"}, "group": "2222",
//              "marks_a": [25371, 12610, 5867, 12617], "marks_b": [16812, 17529, 17691, 16985]}]}
#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include "../json_checks.h"
#include "../kind_parsing.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/map_outputs.h"
#include "orbifold/groups/group_json.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

namespace {

struct MapRun {
  RunConfig run;                 ///< name, group, embed options (run.marks unused)
  MeshSource a, b;
  std::vector<int> marks_a, marks_b;  ///< empty = automatic (suggest_marks on each mesh)
  double locate_tolerance = SurfaceMapOptions{}.locate_tolerance;
};

struct MapConfig {
  std::string name, description, source_dir;
  OutputOptions outputs;
  std::vector<MapRun> maps;
};

std::vector<int> read_marks(const json& o, const std::string& path, const std::string& key) {
  std::vector<int> out;
  if (!o.contains(key)) return out;
  const json& m = o.at(key);
  if (m.is_string() && m.get<std::string>() == "auto") return out;
  if (!m.is_array()) throw ConfigError(detail::key_path(path, key) + ": expected a list of vertex ids or \"auto\", found " + m.dump());
  for (size_t i = 0; i < m.size(); ++i) {
    if (!m[i].is_number_integer())
      throw ConfigError(detail::key_path(path, key) + "[" + std::to_string(i) + "]: expected a vertex id, found " + m[i].dump());
    out.push_back(m[i].get<int>());
  }
  return out;
}

json marks_json(const std::vector<int>& m) { return m.empty() ? json("auto") : json(m); }

const std::vector<std::string>& map_keys() {
  static const std::vector<std::string> k = {"name", "group", "group_file", "a", "b", "marks_a", "marks_b",
                                             "locate_tolerance"};
  return k;
}

MapConfig parse_map_experiment(const json& j, const ExperimentSource& src) {
  using namespace detail;
  MapConfig c;
  c.source_dir = src.dir;
  c.name = fs::path(src.file).stem().string();
  return with_file_name(src, [&] {
    expect_object(j, "");
    std::vector<std::string> top = {"kind", "name", "description", "outputs", "maps", "group"};
    check_known_keys(run_option_table(), j, "", top);
    read_header(j, c.name, c.description, &c.outputs);
    RunConfig base;
    read_run_config(without_keys(j, {"kind", "name", "description", "outputs", "maps"}), "", base);
    // Without "maps" the experiment parses (every kind does from {"kind": ...}) but run() refuses.
    const json ms = j.value("maps", json::array());
    if (!ms.is_array()) throw ConfigError("maps: expected a list of map objects");
    std::set<std::string> names;
    for (size_t i = 0; i < ms.size(); ++i) {
      const std::string path = "maps[" + std::to_string(i) + "]";
      expect_object(ms[i], path);
      check_known_keys(run_option_table(), ms[i], path, map_keys());
      MapRun m;
      m.run = base;
      m.run.name = "map" + std::to_string(i);
      read_run_config(without_keys(ms[i], {"a", "b", "marks_a", "marks_b", "locate_tolerance"}), path, m.run);
      if (!ms[i].contains("a") || !ms[i].contains("b"))
        throw ConfigError(path + ": expected both meshes, \"a\" and \"b\" ({\"file\": ...} or a generator)");
      m.a = parse_mesh_source(ms[i].at("a"), path + ".a");
      m.b = parse_mesh_source(ms[i].at("b"), path + ".b");
      m.marks_a = read_marks(ms[i], path, "marks_a");
      m.marks_b = read_marks(ms[i], path, "marks_b");
      if (ms[i].contains("locate_tolerance")) {
        if (!ms[i].at("locate_tolerance").is_number())
          throw ConfigError(path + ".locate_tolerance: expected a number, found " + ms[i].at("locate_tolerance").dump());
        m.locate_tolerance = ms[i].at("locate_tolerance").get<double>();
      }
      SurfaceMapOptions so;
      so.embed = m.run.embed;
      so.locate_tolerance = m.locate_tolerance;
      std::string why;
      if (!so.valid(&why)) throw ConfigError(path + ": " + why);
      claim_run_name(path, m.run.name, names, "map");
      c.maps.push_back(m);
    }
    return c;
  });
}

class MapExperiment : public Experiment {
public:
  explicit MapExperiment(MapConfig c) : c_(std::move(c)), resolved_(c_) {}
  std::string kind() const override { return "map"; }
  std::string name() const override { return c_.name; }
  json resolved_json() const override {
    json j = {{"kind", "map"}, {"name", resolved_.name}, {"description", resolved_.description},
              {"outputs", write_options(output_option_table(), resolved_.outputs)}};
    json ms = json::array();
    for (const MapRun& m : resolved_.maps) {
      json r = run_config_json(m.run);
      r.erase("marks");
      r["a"] = mesh_source_json(m.a);
      r["b"] = mesh_source_json(m.b);
      r["marks_a"] = marks_json(m.marks_a);
      r["marks_b"] = marks_json(m.marks_b);
      r["locate_tolerance"] = m.locate_tolerance;
      ms.push_back(r);
    }
    j["maps"] = ms;
    return j;
  }

  std::vector<RunRecord> run(const std::string& dir, json& meta, const ProgressFn& progress) override {
    if (c_.maps.empty()) throw ConfigError(c_.name + ": maps: nothing to map (expected a list of {\"a\": ..., \"b\": ..., \"group\": ...})");
    detail::MeshCache meshes(c_.source_dir);
    const std::vector<RunRecord> records = run_each(
        dir, static_cast<int>(c_.maps.size()), [&](int i) { return c_.maps[static_cast<size_t>(i)].run.name; },
        [&](int i, const std::string& run_dir) {
          const MapRun& m = c_.maps[static_cast<size_t>(i)];
          const TriMesh& A = meshes.get(m.a);
          const TriMesh& B = meshes.get(m.b);
          const WallpaperGroup g = detail::run_group(m.run, c_.source_dir);
          std::vector<int> ma = m.marks_a, mb = m.marks_b;
          if (ma.empty()) ma = suggest_marks(A, g);
          if (mb.empty()) mb = suggest_marks(B, g);
          resolved_.maps[static_cast<size_t>(i)].marks_a = ma;
          resolved_.maps[static_cast<size_t>(i)].marks_b = mb;
          SurfaceMapOptions so;
          so.embed = m.run.embed;
          so.locate_tolerance = m.locate_tolerance;
          const SurfaceMapResult r = compute_surface_map(A, B, g, ma, mb, so);
          write_map_outputs(run_dir, r, c_.outputs,
                            {{"run", m.run.name}, {"marks_a", ma}, {"marks_b", mb},
                             {"marks_chosen_automatically", m.marks_a.empty() || m.marks_b.empty()}});
          RunRecord ok;
          ok.status = to_string(r.status);
          ok.message = r.message;
          ok.exit_code = r.status == MapStatus::Ok ? 0 : 4;
          ok.extra = {{"round_trip_median", r.round_trip_a.median}, {"round_trip_max", r.round_trip_a.max},
                      {"not_located", r.a_to_b.not_located + r.b_to_a.not_located},
                      {"multiply_located", r.a_to_b.multiply_located + r.b_to_a.multiply_located}};
          return ok;
        },
        nullptr, progress);
    meta["maps"] = detail::extras_by_name(records);
    return records;
  }

private:
  MapConfig c_;
  MapConfig resolved_;  ///< with automatic marks as chosen
};

}  // namespace

ExperimentKind map_kind() {
  return {"map", "surface-to-surface maps A -> B through a common orbifold (marks on marks), both directions",
          [](const json& j, const ExperimentSource& src) {
            return std::unique_ptr<Experiment>(new MapExperiment(parse_map_experiment(j, src)));
          }};
}

}  // namespace orb
