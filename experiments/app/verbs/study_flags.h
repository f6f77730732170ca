// Flags shared by the study verbs (`compare`, `study refine`): mesh, group, marks, run options,
// statistics and histogram settings, turned into the JSON of the matching experiment kind and
// run through the common experiment layer (config.resolved.json, meta.json, exit codes).
#pragma once
#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <nlohmann/json.hpp>
#include "cli_common.h"
#include "verb.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/outputs.h"

namespace orb::cli {

struct StudyFlags {
  std::string mesh, group = "442", group_file, cones = "auto", out;
  double away_radius = 0.05;
  int bins = 40, width = 1200;
  double k_max = 0;
  bool log_counts = false, no_png = false, force = false;
  TableFlags<EmbedOptions> run_flags;
  /// Adds the flags to `c` (positional MESH, --group, --group-file, --cones, every run option,
  /// --away-radius, --bins, --k-max, --log-counts, --width, --no-png, --out, --force).
  void add_to(CLI::App* c);
  /// The experiment JSON of `kind` with these settings (mesh path as given: relative to the cwd).
  nlohmann::json experiment_json(const std::string& kind) const;
};

/// Runs the experiment JSON into out (an OutputFolder), prints one line per run and a summary,
/// returns the experiment's exit code.
int run_study(const nlohmann::json& j, const std::string& out, bool force);

}  // namespace orb::cli
