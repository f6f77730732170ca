// Kind "pattern": group-invariant planar patterns pulled back through orbifold embeddings
// (analysis/symmetric_pattern.h), one run folder per entry with what `orbifold pattern` writes.
//   {"kind": "pattern", "mesh": {"file": "shared:meshes/bunny.obj"}, "texture_size": 1024,
//    "patterns": [{"name": "squares", "group": "442", "pattern": "squares", "scale": 3},
//                 {"name": "photo", "group": "632", "pattern": "image", "image": "tile.png",
//                  "mesh": {"generator": "icosphere"}}]}       (top-level run options are defaults)
#include <filesystem>
#include <map>
#include <set>
#include "../json_checks.h"
#include "../kind_parsing.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/pattern_outputs.h"
#include "orbifold/groups/group_json.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

namespace {

struct PatternRun {
  RunConfig run;
  MeshSource mesh;
  PatternOptions pattern;
};

struct PatternConfig {
  std::string name, description, source_dir;
  OutputOptions outputs;
  int texture_size = 1024;
  std::vector<PatternRun> runs;
};

const std::vector<std::string>& pattern_keys() {
  static const std::vector<std::string> k = {"name", "group", "group_file", "marks", "mesh", "pattern", "scale", "image"};
  return k;
}

void read_pattern_keys(const json& o, const std::string& path, PatternOptions& p) {
  using namespace detail;
  if (o.contains("pattern")) {
    std::string s;
    read_string(o, path, "pattern", s);
    try {
      p.kind = pattern_kind_from_string(s);
    } catch (const InputError& e) {
      throw ConfigError(key_path(path, "pattern") + ": " + e.what());
    }
  }
  if (o.contains("scale")) {
    if (!o.at("scale").is_number_integer())
      throw ConfigError(key_path(path, "scale") + ": expected an integer (motif repeats per lattice period), found " + o.at("scale").dump());
    p.scale = o.at("scale").get<int>();
  }
  read_string(o, path, "image", p.image);
}

PatternConfig parse_pattern_experiment(const json& j, const ExperimentSource& src) {
  using namespace detail;
  PatternConfig c;
  c.source_dir = src.dir;
  c.name = fs::path(src.file).stem().string();
  return with_file_name(src, [&] {
    expect_object(j, "");
    std::vector<std::string> top = {"kind", "name", "description", "outputs", "patterns", "texture_size"};
    for (const auto& k : pattern_keys()) top.push_back(k);
    check_known_keys(run_option_table(), j, "", top);
    read_header(j, c.name, c.description, &c.outputs);
    if (j.contains("texture_size")) {
      if (!j.at("texture_size").is_number_integer() || j.at("texture_size").get<int>() < 8 || j.at("texture_size").get<int>() > 8192)
        throw ConfigError("texture_size: expected an integer from 8 to 8192, found " + j.at("texture_size").dump());
      c.texture_size = j.at("texture_size").get<int>();
    }
    const std::vector<std::string> not_run = {"mesh", "pattern", "scale", "image", "kind", "description", "outputs", "patterns", "texture_size"};
    PatternRun base;
    json rp = without_keys(j, not_run);
    rp.erase("name");
    read_run_config(rp, "", base.run);
    if (j.contains("mesh")) base.mesh = parse_mesh_source(j.at("mesh"), "mesh");
    read_pattern_keys(j, "", base.pattern);
    const json ps = j.value("patterns", json::array());
    if (!ps.is_array()) throw ConfigError("patterns: expected a list of pattern objects");
    std::set<std::string> names;
    for (size_t i = 0; i < ps.size(); ++i) {
      const std::string path = "patterns[" + std::to_string(i) + "]";
      expect_object(ps[i], path);
      check_known_keys(run_option_table(), ps[i], path, pattern_keys());
      PatternRun r = base;
      r.run.name = "pattern" + std::to_string(i);
      read_run_config(without_keys(ps[i], not_run), path, r.run);
      if (ps[i].contains("mesh")) r.mesh = parse_mesh_source(ps[i].at("mesh"), path + ".mesh");
      read_pattern_keys(ps[i], path, r.pattern);
      std::string why;
      if (!r.pattern.valid(&why)) throw ConfigError(path + ": " + why);
      claim_run_name(path, r.run.name, names, "pattern");
      c.runs.push_back(r);
    }
    return c;
  });
}

class PatternExperiment : public Experiment {
public:
  explicit PatternExperiment(PatternConfig c) : c_(std::move(c)), resolved_(c_) {}
  std::string kind() const override { return "pattern"; }
  std::string name() const override { return c_.name; }
  json resolved_json() const override {
    json j = {{"kind", "pattern"}, {"name", resolved_.name}, {"description", resolved_.description},
              {"texture_size", resolved_.texture_size},
              {"outputs", write_options(output_option_table(), resolved_.outputs)}};
    json ps = json::array();
    for (const PatternRun& r : resolved_.runs) {
      json o = run_config_json(r.run);
      o["mesh"] = mesh_source_json(r.mesh);
      o["pattern"] = to_string(r.pattern.kind);
      o["scale"] = r.pattern.scale;
      if (!r.pattern.image.empty()) o["image"] = r.pattern.image;
      ps.push_back(o);
    }
    j["patterns"] = ps;
    return j;
  }

  std::vector<RunRecord> run(const std::string& dir, json& meta, const ProgressFn& progress) override {
    if (c_.runs.empty()) throw ConfigError(c_.name + ": patterns: nothing to do (expected a list of {\"group\": ..., \"pattern\": ...})");
    detail::MeshCache meshes(c_.source_dir);
    const auto marks_of = [&](int i) { return resolved_.runs[static_cast<size_t>(i)].run.marks; };
    const std::vector<RunRecord> records = run_each(
        dir, static_cast<int>(c_.runs.size()), [&](int i) { return c_.runs[static_cast<size_t>(i)].run.name; },
        [&](int i, const std::string& run_dir) {
          const PatternRun& pr = c_.runs[static_cast<size_t>(i)];
          const TriMesh& mesh = meshes.get(pr.mesh);
          const WallpaperGroup g = detail::run_group(pr.run, c_.source_dir);
          std::vector<int>& marks = resolved_.runs[static_cast<size_t>(i)].run.marks;
          if (marks.empty() && !g.marks().empty()) {
            check_topology(mesh, g);
            marks = suggest_marks(mesh, g);
          }
          PatternOptions po = pr.pattern;
          if (!po.image.empty()) po.image = resolve_path(po.image, c_.source_dir);
          const EmbedResult res = embed(mesh, g, marks, pr.run.embed);
          const SymmetricPattern pat(group_frame(g, res.tile), po);
          write_pattern_outputs(run_dir, res.mesh(mesh), res, pat, po, c_.texture_size, c_.outputs,
                                {{"run", pr.run.name}, {"marks", marks}});
          RunRecord ok;
          ok.status = to_string(res.status);
          ok.message = res.message;
          ok.exit_code = res.usable() ? 0 : 4;
          ok.extra = {{"pattern", to_string(po.kind)}, {"distortion_mean", res.distortion_mean}};
          return ok;
        },
        [&](int i) { return json{{"marks", marks_of(i)}}; }, progress);
    meta["patterns"] = detail::extras_by_name(records);
    return records;
  }

private:
  PatternConfig c_;
  PatternConfig resolved_;
};

}  // namespace

ExperimentKind pattern_kind() {
  return {"pattern", "group-invariant planar patterns pulled back through orbifold embeddings (textured OBJ, texture, picture)",
          [](const json& j, const ExperimentSource& src) {
            return std::unique_ptr<Experiment>(new PatternExperiment(parse_pattern_experiment(j, src)));
          }};
}

}  // namespace orb
