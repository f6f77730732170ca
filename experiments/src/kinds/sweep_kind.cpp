// Kind "sweep": every mesh of a dataset x runs, one table row per mesh and run, resumable,
// parallel, sharded (sweep.h). Written in place (in_place_names), not staged.
//   {"kind": "sweep", "inputs": "shared:meshes", "group": "auto", "jobs": 2, "shard": "1/2",
//    "runs": [{"name": "auto"}, {"name": "mvc", "weights": "mvc"}], "keep_outputs": false}
#include <chrono>
#include <filesystem>
#include "../json_checks.h"
#include "../kind_parsing.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/sweep.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

namespace {

const std::vector<std::string>& sweep_keys() {
  static const std::vector<std::string> k = {"kind", "description", "inputs", "runs", "repair", "keep_outputs",
                                             "outputs", "jobs", "shard", "max_meshes"};
  return k;
}

/// read_run_config, with "auto" as a group and marks only automatic.
void read_sweep_run(const json& obj, const std::string& path, RunConfig& r) {
  json o = obj;
  const bool auto_group = o.contains("group") && o.at("group") == kAutoGroup;
  if (auto_group) o["group"] = "442";  // any valid name: the check of read_run_config
  const bool was_auto = r.group == kAutoGroup;
  if (was_auto) r.group = "442";
  if (o.contains("marks") && o.at("marks") != "auto")
    throw ConfigError(detail::key_path(path, "marks") +
                      ": a sweep chooses the marks of each mesh (\"auto\"); vertex ids differ between meshes");
  read_run_config(o, path, r);
  if (auto_group || (was_auto && !o.contains("group") && !o.contains("group_file"))) r.group = kAutoGroup;
}

class SweepExperiment : public Experiment {
public:
  explicit SweepExperiment(SweepConfig c) : c_(std::move(c)) {}
  std::string kind() const override { return "sweep"; }
  std::string name() const override { return c_.name; }
  json resolved_json() const override { return sweep_config_json(c_); }
  std::vector<std::string> in_place_names() const override { return sweep_folder_names(); }

  std::vector<RunRecord> run(const std::string& dir, json& meta, const ProgressFn& progress) override {
    const auto t0 = std::chrono::steady_clock::now();
    const SweepReport rep = run_sweep(c_, dir, progress);
    meta["sweep"] = rep.summary.at("sweep");
    RunRecord r;
    r.name = c_.name;
    r.status = rep.complete ? "ok" : "incomplete";
    if (!rep.complete)
      r.message = std::to_string(rep.rows.size()) + " of " + std::to_string(rep.in_shard * static_cast<int>(c_.runs.size())) +
                  " rows done (max_meshes " + std::to_string(c_.max_meshes) + "); run it again to go on";
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.extra = {{"rows", rep.rows.size()},           {"meshes_listed", rep.listed},
               {"meshes_in_shard", rep.in_shard},   {"meshes_already_done", rep.already_done},
               {"meshes_processed", rep.processed}, {"pass_rate", rep.summary.at("pass_rate")},
               {"status_counts", rep.summary.at("status_counts")}};
    return {r};
  }

private:
  SweepConfig c_;
};

}  // namespace

SweepConfig parse_sweep_experiment(const json& j, const ExperimentSource& src) {
  using namespace detail;
  SweepConfig c;
  c.source_dir = src.dir;
  c.name = fs::path(src.file).stem().string();
  with_file_name(src, [&] {
    expect_object(j, "");
    std::vector<std::string> top = sweep_keys();
    for (const auto& k : run_config_keys()) top.push_back(k);
    check_known_keys(run_option_table(), j, "", top);
    read_header(j, c.name, c.description, nullptr);
    if (j.contains("inputs")) {
      const json& in = j.at("inputs");
      if (in.is_string()) {
        c.inputs.push_back(in.get<std::string>());
      } else if (in.is_array()) {
        for (size_t i = 0; i < in.size(); ++i) {
          if (!in[i].is_string())
            throw ConfigError("inputs[" + std::to_string(i) + "]: expected a folder, glob, mesh or list file, found " +
                              in[i].dump());
          c.inputs.push_back(in[i].get<std::string>());
        }
      } else {
        throw ConfigError("inputs: expected a folder, a glob, a mesh or list file, or a list of them; found " + in.dump());
      }
    }
    read_bool(j, "", "repair", c.repair);
    read_bool(j, "", "keep_outputs", c.keep_outputs);
    if (j.contains("jobs")) {
      if (!j.at("jobs").is_number_integer()) throw ConfigError("jobs: expected an integer, found " + j.at("jobs").dump());
      c.jobs = j.at("jobs").get<int>();
    }
    if (j.contains("max_meshes")) {
      if (!j.at("max_meshes").is_number_integer())
        throw ConfigError("max_meshes: expected an integer, found " + j.at("max_meshes").dump());
      c.max_meshes = j.at("max_meshes").get<int>();
    }
    if (j.contains("shard")) {
      if (!j.at("shard").is_string()) throw ConfigError("shard: expected \"k/n\", found " + j.at("shard").dump());
      try {
        c.shard = parse_shard(j.at("shard").get<std::string>());
      } catch (const InputError& e) {
        throw ConfigError(std::string("shard: ") + e.what());
      }
    }
    if (j.contains("outputs")) {
      const json& o = j.at("outputs");
      expect_object(o, "outputs");
      check_known_keys(output_option_table(), o, "outputs", {});
      read_options(output_option_table(), o, "outputs", c.outputs);
    }
    RunConfig base;
    base.group = kAutoGroup;
    base.name = "run";
    read_sweep_run(j, "", base);
    // A single-run sweep's run is named after its group (the top-level "name" names the sweep).
    base.name = base.group_file.empty() ? base.group : fs::path(base.group_file).stem().string();
    if (j.contains("runs")) {
      const json& rs = j.at("runs");
      if (!rs.is_array() || rs.empty()) throw ConfigError("runs: expected a non-empty list of run objects");
      for (size_t i = 0; i < rs.size(); ++i) {
        const std::string path = "runs[" + std::to_string(i) + "]";
        RunConfig r = base;
        r.name = "run" + std::to_string(i);
        expect_object(rs[i], path);
        check_known_keys(run_option_table(), rs[i], path, run_config_keys());
        read_sweep_run(rs[i], path, r);
        c.runs.push_back(r);
      }
    } else {
      c.runs.push_back(base);
    }
    std::string why;
    if (!c.valid(&why)) throw ConfigError(why);
  });
  return c;
}

json sweep_config_json(const SweepConfig& c) {
  json runs = json::array();
  for (const auto& r : c.runs) runs.push_back(run_config_json(r));
  return {{"kind", "sweep"},
          {"name", c.name},
          {"description", c.description},
          {"inputs", c.inputs},
          {"runs", runs},
          {"repair", c.repair},
          {"keep_outputs", c.keep_outputs},
          {"outputs", write_options(output_option_table(), c.outputs)},
          {"jobs", c.jobs},
          {"shard", c.shard.to_string()},
          {"max_meshes", c.max_meshes}};
}

std::unique_ptr<Experiment> make_sweep_experiment(SweepConfig c) { return std::make_unique<SweepExperiment>(std::move(c)); }

ExperimentKind sweep_kind() {
  return {"sweep", "a dataset (folder, glob, list file) x runs: one table row per mesh and run, resumable, sharded",
          [](const json& j, const ExperimentSource& src) { return make_sweep_experiment(parse_sweep_experiment(j, src)); }};
}

}  // namespace orb
