#include "study_flags.h"
#include <cstdio>
#include <filesystem>
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/experiment.h"

namespace orb::cli {

void StudyFlags::add_to(CLI::App* c) {
  c->add_option("mesh", mesh, "mesh file (OBJ, OFF, PLY)")->required();
  c->add_option("--group,-g", group, "group: Conway (442, *442), IUC (p4) or paper type (type1..type4)");
  c->add_option("--group-file", group_file, "a group JSON file instead of a built-in group");
  c->add_option("--cones,--marks,-c", cones, "marked vertex ids (0-based, Conway order), or auto");
  run_flags.add_to(c, run_option_table());
  c->add_option("--away-radius", away_radius,
                "statistics 'away' leave out faces within this fraction of the bounding-box diagonal of a mark "
                "(edge-graph distance) [default 0.05]");
  c->add_option("--bins", bins, "histogram bins [default 40]");
  c->add_option("--k-max", k_max, "histogram range [1, k_max) of K; 0 = from the data [default 0]");
  c->add_flag("--log-counts", log_counts, "logarithmic count axis in the histogram pictures");
  c->add_option("--width", width, "picture width in pixels [default 1200]");
  c->add_flag("--no-png", no_png, "no PNG pictures (CSV, PLY, OBJ and JSON only)");
  c->add_option("--out,-o", out, "output folder")->required();
  add_force_flag(c, force);
}

nlohmann::json StudyFlags::experiment_json(const std::string& kind) const {
  EmbedOptions eo;
  run_flags.apply(eo);
  std::string why;
  if (!eo.valid(&why)) throw InputError(why);
  nlohmann::json j = write_options(run_option_table(), eo);
  j["kind"] = kind;
  j["name"] = std::filesystem::path(out).filename().string();
  j["mesh"] = {{"file", mesh}};
  if (group_file.empty()) j["group"] = group;
  else j["group_file"] = group_file;
  const std::vector<int> marks = parse_marks(cones);
  if (marks.empty()) j["marks"] = "auto";
  else j["marks"] = marks;
  j["away_radius"] = away_radius;
  j["histogram"] = {{"bins", bins}, {"k_max", k_max}, {"log_counts", log_counts}};
  j["outputs"] = {{"png", !no_png}, {"image_width", width}};
  return j;
}

int run_study(const nlohmann::json& j, const std::string& out, bool force) {
  // Config errors of a command line are bad input (exit 2), named by the flag's JSON key.
  std::unique_ptr<Experiment> e;
  try {
    e = parse_experiment(j, {"command line", ""});
  } catch (const ConfigError& err) {
    throw InputError(err.what());
  }
  RunExperimentOptions ro;
  ro.force = force;
  const ExperimentSummary s = run_experiment(*e, out, ro);
  std::printf("%s %s: %zu runs, %d usable, results in %s\n", e->kind().c_str(), e->name().c_str(), s.runs.size(),
              s.usable_runs(), s.out_dir.c_str());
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

}  // namespace orb::cli
