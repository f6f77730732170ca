// Kind "quads": quad meshes from the integer iso-lines of 2222 / 442 embeddings (analysis/quad_mesh.h).
//   {"kind": "quads", "mesh": {"file": "shared:meshes/bunny.obj"},
//    "runs": [{"name": "bunny_2222", "group": "2222", "resolution": 10}],   (run options as in "embed")
//    "outputs": {"png": true, "image_width": 1200, "render_up": "z"}}
#include <filesystem>
#include <set>
#include "../json_checks.h"
#include "../kind_parsing.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/quad_outputs.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

namespace {

struct QuadRun {
  RunConfig run;
  MeshSource mesh;
  QuadMeshOptions quads;
};

struct QuadConfig {
  std::string name, description, source_dir;
  std::vector<QuadRun> runs;
  OutputOptions outputs;
};

void read_quad_keys(const json& o, const std::string& path, QuadRun& r) {
  if (o.contains("mesh")) r.mesh = parse_mesh_source(o.at("mesh"), detail::key_path(path, "mesh"));
  if (o.contains("resolution")) {
    if (!o.at("resolution").is_number_integer())
      throw ConfigError(detail::key_path(path, "resolution") + ": expected an integer, found " + o.at("resolution").dump());
    r.quads.resolution = o.at("resolution").get<int>();
  }
  std::string why;
  if (!r.quads.valid(&why)) throw ConfigError((path.empty() ? std::string("quads") : path) + ": " + why);
}

json run_part_of(const json& o) { return detail::without_keys(o, {"mesh", "resolution", "kind", "description", "runs", "outputs"}); }

QuadConfig parse_quads_experiment(const json& j, const ExperimentSource& src) {
  using namespace detail;
  QuadConfig c;
  c.source_dir = src.dir;
  c.name = fs::path(src.file).stem().string();
  return with_file_name(src, [&] {
    expect_object(j, "");
    std::vector<std::string> top = {"kind", "description", "runs", "mesh", "resolution", "outputs"};
    for (const auto& k : run_config_keys()) top.push_back(k);
    check_known_keys(run_option_table(), j, "", top);
    read_header(j, c.name, c.description, &c.outputs);
    QuadRun base;
    base.run.group = "2222";
    json rp = run_part_of(j);
    rp.erase("name");
    read_run_config(rp, "", base.run);
    read_quad_keys(j, "", base);
    const json rs = j.value("runs", json::array());
    if (!rs.is_array()) throw ConfigError("runs: expected a list of run objects");
    std::set<std::string> names;
    for (size_t i = 0; i < rs.size(); ++i) {
      const std::string path = "runs[" + std::to_string(i) + "]";
      expect_object(rs[i], path);
      std::vector<std::string> keys = run_config_keys();
      keys.push_back("mesh");
      keys.push_back("resolution");
      check_known_keys(run_option_table(), rs[i], path, keys);
      QuadRun r = base;
      r.run.name = "quads" + std::to_string(i);
      read_run_config(run_part_of(rs[i]), path, r.run);
      read_quad_keys(rs[i], path, r);
      claim_run_name(path, r.run.name, names, "run");
      c.runs.push_back(r);
    }
    return c;
  });
}

class QuadsExperiment : public Experiment {
public:
  explicit QuadsExperiment(QuadConfig c) : c_(std::move(c)), resolved_(c_) {}
  std::string kind() const override { return "quads"; }
  std::string name() const override { return c_.name; }
  json resolved_json() const override {
    json j = {{"kind", "quads"}, {"name", resolved_.name}, {"description", resolved_.description}};
    json rs = json::array();
    for (const QuadRun& r : resolved_.runs) {
      json o = run_config_json(r.run);
      o["mesh"] = mesh_source_json(r.mesh);
      o["resolution"] = r.quads.resolution;
      rs.push_back(o);
    }
    j["runs"] = rs;
    j["outputs"] = write_options(output_option_table(), resolved_.outputs);
    return j;
  }

  std::vector<RunRecord> run(const std::string& dir, json& meta, const ProgressFn& progress) override {
    if (c_.runs.empty()) throw ConfigError(c_.name + ": runs: nothing to do (expected a list of {\"group\": ..., \"resolution\": ...})");
    detail::MeshCache meshes(c_.source_dir);
    const std::vector<RunRecord> records = run_each(
        dir, static_cast<int>(c_.runs.size()), [&](int i) { return c_.runs[static_cast<size_t>(i)].run.name; },
        [&](int i, const std::string& run_dir) {
          const QuadRun& qr = c_.runs[static_cast<size_t>(i)];
          const TriMesh& mesh = meshes.get(qr.mesh);
          const WallpaperGroup& g = find_group(qr.run.group);
          std::vector<int>& marks = resolved_.runs[static_cast<size_t>(i)].run.marks;
          if (marks.empty()) {
            check_topology(mesh, g);
            marks = suggest_marks(mesh, g);
          }
          const MappedSurface s = embed_for_map(mesh, g, marks, qr.run.embed);
          const QuadMeshResult q = extract_quads(s, g, qr.quads);
          write_quad_outputs(run_dir, s, q, qr.quads, c_.outputs, {{"run", qr.run.name}, {"marks", marks}});
          const int chi = mesh.num_vertices() - EdgeTopology(mesh).num_edges() + mesh.num_faces();
          RunRecord ok;
          std::string why;
          ok.status = s.embedding.usable() ? quad_status(q, chi, &why) : to_string(s.embedding.status);
          ok.message = s.embedding.usable() ? why : s.embedding.message;
          ok.exit_code = ok.status == "ok" ? 0 : 4;
          ok.extra = {{"quads", q.quads.size()}, {"euler_characteristic", q.euler_characteristic}};
          return ok;
        },
        [&](int i) { return json{{"marks", resolved_.runs[static_cast<size_t>(i)].run.marks}}; }, progress);
    meta["quads"] = detail::extras_by_name(records);
    return records;
  }

private:
  QuadConfig c_;
  QuadConfig resolved_;
};

}  // namespace

ExperimentKind quads_kind() {
  return {"quads", "quad meshes from the integer grid lines of 2222 / 442 embeddings (quads.obj + checks)",
          [](const json& j, const ExperimentSource& src) {
            return std::unique_ptr<Experiment>(new QuadsExperiment(parse_quads_experiment(j, src)));
          }};
}

}  // namespace orb
