// Kind "embed" (the default): one mesh x runs, each an orbifold embedding with its own outputs
// folder. To add a kind, copy this file to kinds/<name>_kind.cpp, rename the factory and add it
// to kinds/registry.cpp (README "Adding an experiment kind").
#include <chrono>
#include <filesystem>
#include <set>
#include "../json_checks.h"
#include "../kind_parsing.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/groups/group_json.h"
#include "orbifold/groups/registry.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

namespace {

/// The groups named by "groups": "all" (every built-in and registered group, all_groups()
/// order) or {"topology": T} (those whose orbifold has topology T, core/report.h names).
std::vector<const WallpaperGroup*> select_groups(const json& v, const std::string& path) {
  const char* expected = "expected \"all\" or {\"topology\": \"disk\"} (a topology: ";
  std::vector<const WallpaperGroup*> out;
  if (v.is_string() && v.get<std::string>() == "all") return all_groups();
  if (!v.is_object() || v.size() != 1 || !v.contains("topology") || !v.at("topology").is_string())
    throw ConfigError(path + ": " + expected + name_table<SurfaceType>().names() + "), found " + v.dump());
  SurfaceType t;
  try {
    t = surface_type_from_string(v.at("topology").get<std::string>());
  } catch (const InputError& e) {
    throw ConfigError(path + ".topology: " + e.what());
  }
  for (const WallpaperGroup* g : all_groups())
    if (g->topology == t) out.push_back(g);
  if (out.empty()) throw ConfigError(path + ".topology: no group has topology '" + to_string(t) + "'");
  return out;
}

/// One run per group over the top-level settings `base`: named after the Conway symbol with '*'
/// as 's' (*442 -> s442), or after the IUC name when that is taken (a registered alternative
/// tile of a built-in group); the group by the name find_group finds it under.
std::vector<RunConfig> runs_for_groups(const std::vector<const WallpaperGroup*>& groups, const RunConfig& base) {
  auto folder_name = [](std::string s) {
    for (char& ch : s)
      if (ch == '*') ch = 's';
      else if (ch == '/' || ch == ' ') ch = '_';
    return s;
  };
  std::vector<RunConfig> runs;
  std::set<std::string> names;
  for (const WallpaperGroup* g : groups) {
    RunConfig r = base;
    r.group = &find_group(g->conway) == g ? g->conway : g->iuc;
    r.group_file.clear();
    r.name = folder_name(g->conway);
    if (!names.insert(r.name).second) r.name = folder_name(g->iuc);
    names.insert(r.name);
    runs.push_back(r);
  }
  return runs;
}

}  // namespace

ExperimentConfig parse_embed_experiment(const json& j, const ExperimentSource& src) {
  using namespace detail;
  ExperimentConfig c;
  c.source_dir = src.dir;
  c.name = fs::path(src.file).stem().string();
  return with_file_name(src, [&] {
    expect_object(j, "");
    std::vector<std::string> top = {"kind", "description", "mesh", "outputs", "runs", "groups"};
    for (const auto& k : run_config_keys()) top.push_back(k);
    check_known_keys(run_option_table(), j, "", top);
    read_header(j, c.name, c.description, &c.outputs);
    if (j.contains("mesh")) c.mesh = parse_mesh_source(j.at("mesh"), "mesh");
    RunConfig base;
    base.name = "run";
    read_run_config(j, "", base);  // a single-run experiment's run is named after it
    if (j.contains("groups")) {
      if (j.contains("runs")) throw ConfigError("groups: give either \"groups\" or \"runs\", not both");
      if (j.contains("group") || j.contains("group_file"))
        throw ConfigError("groups: give either \"groups\" or \"group\"/\"group_file\", not both");
      c.runs = runs_for_groups(select_groups(j.at("groups"), "groups"), base);
    } else if (j.contains("runs")) {
      const json& rs = j.at("runs");
      if (!rs.is_array() || rs.empty()) throw ConfigError("runs: expected a non-empty list of run objects");
      std::set<std::string> names;
      for (size_t i = 0; i < rs.size(); ++i) {
        const std::string path = "runs[" + std::to_string(i) + "]";
        RunConfig r = base;
        r.name = "run" + std::to_string(i);
        expect_object(rs[i], path);
        check_known_keys(run_option_table(), rs[i], path, run_config_keys());
        read_run_config(rs[i], path, r);
        claim_run_name(path, r.name, names, "run");
        c.runs.push_back(r);
      }
    } else {
      c.runs.push_back(base);
    }
    return c;
  });
}

json resolved_json(const ExperimentConfig& c) {
  json j;
  j["kind"] = "embed";
  j["name"] = c.name;
  j["description"] = c.description;
  j["mesh"] = mesh_source_json(c.mesh);
  j["outputs"] = write_options(output_option_table(), c.outputs);
  json runs = json::array();
  for (const auto& r : c.runs) runs.push_back(run_config_json(r));
  j["runs"] = runs;
  return j;
}

namespace {

class EmbedExperiment : public Experiment {
public:
  explicit EmbedExperiment(ExperimentConfig c) : c_(std::move(c)), resolved_(c_) {}
  std::string kind() const override { return "embed"; }
  std::string name() const override { return c_.name; }
  json resolved_json() const override { return orb::resolved_json(resolved_); }

  std::vector<RunRecord> run(const std::string& dir, json& meta, const ProgressFn& progress) override {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    const TriMesh mesh = load_mesh_source(c_.mesh, c_.source_dir);
    meta["mesh"] = {{"vertices", mesh.num_vertices()}, {"faces", mesh.num_faces()}};
    meta["load_s"] = std::chrono::duration<double>(Clock::now() - t0).count();
    return run_each(
        dir, static_cast<int>(c_.runs.size()), [&](int i) { return c_.runs[static_cast<size_t>(i)].name; },
        [&](int i, const std::string& run_dir) {
          const RunConfig& r = c_.runs[static_cast<size_t>(i)];
          std::vector<int>& marks = resolved_.runs[static_cast<size_t>(i)].marks;  // as chosen
          const WallpaperGroup g =
              r.group_file.empty() ? find_group(r.group) : load_group_file(resolve_path(r.group_file, c_.source_dir));
          const bool suggest = marks.empty() && !g.marks().empty();  // cones chosen after embed's mesh check
          const EmbedResult res = suggest ? embed(mesh, g, kSuggestedMarks, r.embed) : embed(mesh, g, marks, r.embed);
          if (suggest) marks = res.marks;
          write_embedding_outputs(run_dir, mesh, g, res, r.embed, c_.outputs, {{"run", r.name}, {"marks", marks}});
          RunRecord ok;
          ok.status = to_string(res.status);
          ok.message = res.message;
          ok.exit_code = res.usable() ? 0 : 4;
          ok.extra = {{"distortion_mean", res.distortion_mean}, {"flipped_faces", res.flipped_faces}};
          return ok;
        },
        [&](int i) { return nlohmann::json{{"marks", resolved_.runs[static_cast<size_t>(i)].marks}}; }, progress);
  }

private:
  ExperimentConfig c_;
  ExperimentConfig resolved_;  ///< with the automatic marks as chosen
};

}  // namespace

std::unique_ptr<Experiment> make_embed_experiment(ExperimentConfig c) {
  return std::make_unique<EmbedExperiment>(std::move(c));
}

ExperimentKind embed_kind() {
  return {"embed", "one mesh x runs: an orbifold embedding per run (group, marks, run options)",
          [](const json& j, const ExperimentSource& src) { return make_embed_experiment(parse_embed_experiment(j, src)); }};
}

}  // namespace orb
