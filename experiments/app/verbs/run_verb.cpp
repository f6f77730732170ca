// `orbifold run`: a JSON experiment file (any kind), every run attempted, failures listed at the end;
// or a folder: every experiment file in it, and the results page (experiment_folder.h).
#include "verb.h"
#include <cstdio>
#include <filesystem>
#include <memory>
#include "cli_common.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/experiment_folder.h"

namespace orb::cli {
namespace {

int cmd_run_folder(const std::string& dir, std::string out, const std::vector<std::string>& sets, bool force,
                   bool quiet) {
  if (out.empty()) {
    std::filesystem::path p = std::filesystem::absolute(dir).lexically_normal();
    if (p.filename().empty()) p = p.parent_path();  // "experiments/paper/"
    out = "results/" + p.filename().string();
  }
  RunExperimentOptions ro;
  ro.force = force;
  ro.progress = !quiet;
  const FolderRunSummary s = run_experiment_folder(dir, out, ro, sets);
  int runs = 0, usable = 0;
  std::string failed;
  for (const auto& e : s.experiments) {
    runs += static_cast<int>(e.summary.runs.size());
    usable += e.summary.usable_runs();
    if (e.exit_code() != 0) failed += (failed.empty() ? "" : ", ") + e.name;
  }
  std::printf("%zu experiments, %d runs, %d usable, results in %s (page: %s/index.html)\n", s.experiments.size(), runs,
              usable, s.out_dir.c_str(), s.out_dir.c_str());
  if (!failed.empty()) std::fprintf(stderr, "orbifold: experiments with failed runs: %s; see the page\n", failed.c_str());
  return s.exit_code();
}

int cmd_run(const std::string& file, std::string out, const std::vector<std::string>& sets, bool force, bool quiet) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) return cmd_run_folder(file, out, sets, force, quiet);
  const auto e = load_experiment(file, sets);
  if (out.empty()) out = "results/" + e->name();
  RunExperimentOptions ro;
  ro.force = force;
  ro.progress = !quiet;
  const ExperimentSummary s = run_experiment(*e, out, ro);
  std::printf("experiment %s: %zu runs, %d usable, results in %s\n", e->name().c_str(), s.runs.size(), s.usable_runs(),
              s.out_dir.c_str());
  const auto failed = s.failed_runs();
  if (!failed.empty()) {
    std::string names;
    for (const auto& r : s.runs)
      if (r.exit_code != 0) names += (names.empty() ? "" : ", ") + r.name + " (" + r.status + ")";
    std::fprintf(stderr, "orbifold: %zu of %zu runs failed: %s; see their summary.json\n", failed.size(), s.runs.size(),
                 names.c_str());
  }
  return s.exit_code();
}

}  // namespace

Verb run_verb(CLI::App& app) {
  struct Args {
    std::string file, out;
    std::vector<std::string> sets;
    bool force = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("run", "Run a JSON experiment file, or every file of a folder plus a results page");
  c->add_option("file", a->file, "experiment JSON, or a folder of them (writes OUT/index.html)")->required();
  c->add_option("--out,-o", a->out, "output folder (default results/<name>, for a folder results/<folder name>)");
  c->add_option("--set", a->sets, "override a key of the file by its path, e.g. runs.0.weights=mvc (repeatable)");
  add_force_flag(c, a->force);
  add_quiet_flag(c, a->quiet);
  return {c, [a] { return cmd_run(a->file, a->out, a->sets, a->force, a->quiet); }};
}

}  // namespace orb::cli
