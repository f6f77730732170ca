// Kind "quads": quad meshes from the integer iso-lines of 2222 / 442 embeddings (analysis/quad_mesh.h).
//   {"kind": "quads", "mesh": {"file": "shared:meshes/bunny.obj"},
//    "runs": [{"name": "bunny_2222", "group": "2222", "resolution": 10}],   (run options as in "embed")
//    "outputs": {"png": true, "image_width": 1200, "render_up": "z"}}
#include <filesystem>
#include <set>
#include "../json_checks.h"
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

json run_part_of(const json& o) {
  json r = json::object();
  for (auto it = o.begin(); it != o.end(); ++it)
    if (it.key() != "mesh" && it.key() != "resolution" && it.key() != "kind" && it.key() != "description" &&
        it.key() != "runs" && it.key() != "outputs")
      r[it.key()] = it.value();
  return r;
}

QuadConfig parse_quads_experiment(const json& j, const ExperimentSource& src) {
  using namespace detail;
  QuadConfig c;
  c.source_dir = src.dir;
  c.name = fs::path(src.file).stem().string();
  try {
    expect_object(j, "");
    std::vector<std::string> top = {"kind", "description", "runs", "mesh", "resolution", "outputs"};
    for (const auto& k : run_config_keys()) top.push_back(k);
    check_known_keys(run_option_table(), j, "", top);
    read_string(j, "", "name", c.name);
    read_string(j, "", "description", c.description);
    if (j.contains("outputs")) {
      const json& o = j.at("outputs");
      expect_object(o, "outputs");
      check_known_keys(output_option_table(), o, "outputs", {});
      read_options(output_option_table(), o, "outputs", c.outputs);
      std::string why;
      if (!c.outputs.valid(&why)) throw ConfigError("outputs: " + why);
    }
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
      if (r.run.name.empty() || r.run.name.find('/') != std::string::npos || r.run.name == "." || r.run.name == "..")
        throw ConfigError(path + ".name: '" + r.run.name + "' cannot name a folder");
      if (!names.insert(r.run.name).second) throw ConfigError(path + ".name: duplicate run name '" + r.run.name + "'");
      c.runs.push_back(r);
    }
  } catch (const ConfigError& e) {
    throw ConfigError(src.file + ": " + e.what());
  } catch (const json::exception& e) {
    throw ConfigError(src.file + ": " + e.what());
  }
  return c;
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
    std::vector<RunRecord> records;
    const int n = static_cast<int>(c_.runs.size());
    json per = json::object();
    for (int i = 0; i < n; ++i) {
      const QuadRun& qr = c_.runs[static_cast<size_t>(i)];
      const std::string run_dir = dir + "/" + qr.run.name;
      std::vector<int> marks = qr.run.marks;
      RunRecord rec = run_guarded(qr.run.name, [&] {
        const TriMesh mesh = load_mesh_source(qr.mesh, c_.source_dir);
        const WallpaperGroup& g = find_group(qr.run.group);
        if (marks.empty()) {
          check_topology(mesh, g);
          marks = suggest_marks(mesh, g);
        }
        resolved_.runs[static_cast<size_t>(i)].run.marks = marks;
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
      });
      if (rec.status == "error") write_error_summary(run_dir, rec.name, rec.message, rec.exit_code, {{"marks", marks}});
      per[rec.name] = rec.extra;
      records.push_back(rec);
      if (progress) progress(i, n, rec);
    }
    meta["quads"] = per;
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
