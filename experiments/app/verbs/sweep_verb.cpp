// `orbifold sweep`: every mesh of a folder / glob / list file with one group (or auto per mesh),
// one table row each, resumable, parallel, sharded (experiments/sweep.h).
#include "verb.h"
#include <cstdio>
#include <filesystem>
#include <memory>
#include "cli_common.h"
#include "orbifold/core/errors.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/sweep.h"

namespace orb::cli {
namespace {

struct SweepArgs {
  std::vector<std::string> inputs;
  std::string group = kAutoGroup, group_file, out, shard = "1/1", name = "sweep";
  int jobs = 1, max_meshes = 0;
  bool keep_outputs = false, repair = false, force = false;
  TableFlags<EmbedOptions> run_flags;
  TableFlags<OutputOptions> out_flags;
};

int cmd_sweep(const SweepArgs& a) {
  SweepConfig c;
  c.name = a.name;
  c.inputs = a.inputs;
  RunConfig r;
  r.group = a.group;
  r.group_file = a.group_file;
  if (r.group != kAutoGroup && r.group_file.empty()) find_group(r.group);  // a bad name before any work
  r.name = a.group_file.empty() ? a.group : std::filesystem::path(a.group_file).stem().string();
  a.run_flags.apply(r.embed);
  c.runs = {r};
  a.out_flags.apply(c.outputs);
  c.keep_outputs = a.keep_outputs;
  c.repair = a.repair;
  c.jobs = a.jobs;
  c.max_meshes = a.max_meshes;
  c.shard = parse_shard(a.shard);
  std::string why;
  if (!c.valid(&why)) throw InputError(why);
  const auto e = make_sweep_experiment(c);
  RunExperimentOptions ro;
  ro.force = a.force;
  const ExperimentSummary s = run_experiment(*e, a.out, ro);
  const RunRecord& rec = s.runs.at(0);
  const nlohmann::json& x = rec.extra;
  std::printf("sweep %s: %d meshes listed, %d in shard %s (%d already done, %d run now), %d rows: %d ok (pass rate %.1f%%); "
              "table in %s/sweep.csv\n",
              c.name.c_str(), x.at("meshes_listed").get<int>(), x.at("meshes_in_shard").get<int>(), c.shard.to_string().c_str(),
              x.at("meshes_already_done").get<int>(), x.at("meshes_processed").get<int>(), x.at("rows").get<int>(),
              x.at("status_counts").value("ok", 0), 100.0 * x.at("pass_rate").get<double>(), s.out_dir.c_str());
  if (rec.status != "ok") std::fprintf(stderr, "orbifold: sweep %s: %s\n", rec.status.c_str(), rec.message.c_str());
  return 0;
}

}  // namespace

Verb sweep_verb(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* c = app.add_subcommand("sweep",
                               "Embed every mesh of a folder, glob or list file: one table row per mesh (OUT/sweep.csv), "
                               "resumable, parallel, sharded");
  c->add_option("inputs", a->inputs,
                "folders (every .obj/.off/.ply under them), globs, mesh files or list files (one path per line)")
      ->required();
  c->add_option("--group,-g", a->group, "group for every mesh, or auto: from each mesh's topology (default auto)");
  c->add_option("--group-file", a->group_file, "a group JSON file instead of a built-in group");
  a->run_flags.add_to(c, run_option_table());
  a->out_flags.add_to(c, output_option_table(), "outputs.");
  c->add_option("--out,-o", a->out, "sweep folder (a re-run with the same folder skips the rows done)")->required();
  c->add_option("--jobs,-j", a->jobs, "meshes at once, each in its own process (--memory-budget applies to each)")
      ->check(CLI::Range(1, 1024));
  c->add_option("--shard", a->shard, "k/n: only the meshes of shard k of n, by a hash of the path (1 <= k <= n)");
  c->add_flag("--keep-outputs", a->keep_outputs, "keep each mesh's output folder (OUT/meshes/<name>-<hash>/<run>/)");
  c->add_flag("--repair", a->repair, "the safe repairs of `embed --repair` on every mesh first");
  c->add_option("--max-meshes", a->max_meshes, "stop after this many meshes were run (0 = all); a re-run goes on")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--name", a->name, "the sweep's name (pictures, config.resolved.json)");
  add_force_flag(c, a->force);
  return {c, [a] { return cmd_sweep(*a); }};
}

}  // namespace orb::cli
