// `orbifold run`: a JSON experiment file (any kind), every run attempted, failures listed at the end.
#include "verb.h"
#include <cstdio>
#include <memory>
#include "orbifold/experiments/experiment.h"

namespace orb::cli {
namespace {

int cmd_run(const std::string& file, std::string out, const std::vector<std::string>& sets, bool force) {
  const auto e = load_experiment(file, sets);
  if (out.empty()) out = "results/" + e->name();
  RunExperimentOptions ro;
  ro.force = force;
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
    bool force = false;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("run", "Run a JSON experiment file");
  c->add_option("file", a->file, "experiment JSON")->required();
  c->add_option("--out,-o", a->out, "output folder (default results/<name>)");
  c->add_option("--set", a->sets, "override a key of the file by its path, e.g. runs.0.weights=mvc (repeatable)");
  add_force_flag(c, a->force);
  return {c, [a] { return cmd_run(a->file, a->out, a->sets, a->force); }};
}

}  // namespace orb::cli
