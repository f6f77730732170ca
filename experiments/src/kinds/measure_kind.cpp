// Kind "measure": scores UV layout OBJs (any tool's) against one 3D mesh, one run folder per
// layout with what `orbifold measure` writes (measure_outputs.h).
//   {"kind": "measure", "mesh": {"file": "m.obj"},          (optional: else each OBJ's own v lines)
//    "layouts": [{"name": "bff", "uv": "m_bff.obj"}, ...]}
#include <filesystem>
#include <set>
#include "../json_checks.h"
#include "../kind_parsing.h"
#include "orbifold/core/errors.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/measure_outputs.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

namespace {

struct MeasureConfig {
  std::string name, description, source_dir;
  bool has_mesh = false;
  MeshSource mesh;
  std::vector<std::pair<std::string, std::string>> layouts;  ///< run name, UV OBJ path
};

MeasureConfig parse_measure_experiment(const json& j, const ExperimentSource& src) {
  using namespace detail;
  MeasureConfig c;
  c.source_dir = src.dir;
  c.name = fs::path(src.file).stem().string();
  return with_file_name(src, [&] {
    expect_object(j, "");
    only_keys(j, "", {"kind", "name", "description", "mesh", "layouts"});
    read_header(j, c.name, c.description, nullptr);
    if (j.contains("mesh")) {
      c.has_mesh = true;
      c.mesh = parse_mesh_source(j.at("mesh"), "mesh");
    }
    // Without "layouts" the experiment parses (every kind does from {"kind": ...}) but run() refuses.
    const json ls = j.value("layouts", json::array());
    if (!ls.is_array()) throw ConfigError("layouts: expected a list of {\"name\": ..., \"uv\": \"layout.obj\"}");
    std::set<std::string> names;
    for (size_t i = 0; i < ls.size(); ++i) {
      const std::string path = "layouts[" + std::to_string(i) + "]";
      expect_object(ls[i], path);
      only_keys(ls[i], path, {"name", "uv"});
      std::string name = "layout" + std::to_string(i), uv;
      read_string(ls[i], path, "name", name);
      read_string(ls[i], path, "uv", uv);
      if (uv.empty()) throw ConfigError(path + ".uv: expected the path of a UV layout OBJ");
      claim_run_name(path, name, names, "layout");
      c.layouts.emplace_back(name, uv);
    }
    return c;
  });
}

class MeasureExperiment : public Experiment {
public:
  explicit MeasureExperiment(MeasureConfig c) : c_(std::move(c)) {}
  std::string kind() const override { return "measure"; }
  std::string name() const override { return c_.name; }
  json resolved_json() const override {
    json j = {{"kind", "measure"}, {"name", c_.name}, {"description", c_.description}};
    if (c_.has_mesh) j["mesh"] = mesh_source_json(c_.mesh);
    json ls = json::array();
    for (const auto& [n, uv] : c_.layouts) ls.push_back({{"name", n}, {"uv", uv}});
    j["layouts"] = ls;
    return j;
  }

  std::vector<RunRecord> run(const std::string& dir, json& meta, const ProgressFn& progress) override {
    if (c_.layouts.empty())
      throw ConfigError(c_.name + ": layouts: nothing to measure (expected a list of {\"name\": ..., \"uv\": \"layout.obj\"})");
    TriMesh mesh;
    if (c_.has_mesh) {
      mesh = load_mesh_source(c_.mesh, c_.source_dir);
      meta["mesh"] = {{"vertices", mesh.num_vertices()}, {"faces", mesh.num_faces()}};
    }
    return run_each(
        dir, static_cast<int>(c_.layouts.size()), [&](int i) { return c_.layouts[static_cast<size_t>(i)].first; },
        [&](int i, const std::string& run_dir) {
          const auto& [name, uv] = c_.layouts[static_cast<size_t>(i)];
          const std::string uv_path = resolve_path(uv, c_.source_dir);
          const UvObj layout = read_uv_obj(uv_path);
          const LayoutMeasurement m = measure_uv_layout(c_.has_mesh ? &mesh : nullptr, layout);
          write_measure_outputs(run_dir, m, layout,
                                {{"run", name}, {"uv", uv}, {"geometry_from", c_.has_mesh ? "mesh" : "uv_obj"}});
          RunRecord ok;
          ok.status = measure_status(m);
          ok.message = m.flipped_faces ? std::to_string(m.flipped_faces) + " flipped UV faces" : "";
          ok.extra = {{"distortion_mean", m.conformal.weighted_mean}, {"flipped_faces", m.flipped_faces}};
          return ok;
        },
        [&](int i) { return nlohmann::json{{"uv", c_.layouts[static_cast<size_t>(i)].second}}; }, progress);
  }

private:
  MeasureConfig c_;
};

}  // namespace

ExperimentKind measure_kind() {
  return {"measure", "one mesh x UV layout OBJs (any tool's): the distortion measures of each layout",
          [](const json& j, const ExperimentSource& src) {
            return std::unique_ptr<Experiment>(new MeasureExperiment(parse_measure_experiment(j, src)));
          }};
}

}  // namespace orb
