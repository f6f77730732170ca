#pragma once
// Dataset sweeps: every mesh of a folder / glob / list file x the same runs, one table row per
// mesh and run (sweep_table.h), written into a folder as they finish so that a re-run with the
// same folder skips what is done (sweep_journal.h), meshes in parallel worker processes, a
// deterministic shard of the inputs (sweep_inputs.h), and tables of several folders merged.
// The experiment kind "sweep" (kinds/sweep_kind.cpp) and `orbifold sweep` / `sweep-merge` are
// thin layers over run_sweep() and merge_sweeps().
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/core/report.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/sweep_inputs.h"
#include "orbifold/experiments/sweep_table.h"

namespace orb {

/// The group name a run takes to choose the group from each mesh's topology.
inline constexpr const char* kAutoGroup = "auto";
/// The group `--group auto` uses for a surface: sphere 442, disk *2222, torus o, annulus **,
/// Moebius band *x, Klein bottle xx, projective plane 22x (each group's topology is that
/// surface); nullptr for SurfaceType::Other (no wallpaper group fits).
const char* auto_group_name(SurfaceType t);

struct SweepConfig {
  std::string name = "sweep";
  std::string description;
  std::vector<std::string> inputs;  ///< folders, globs, mesh files or list files (list_sweep_inputs)
  /// Applied to every mesh, in table order; group may be kAutoGroup; marks are normally automatic.
  std::vector<RunConfig> runs;
  bool repair = false;              ///< the safe repairs of `--repair` before each mesh is checked
  bool keep_outputs = false;        ///< per-mesh output folders DIR/meshes/<stem>-<hash>/<run>/
  OutputOptions outputs;            ///< what a kept output folder holds
  int jobs = 1;                     ///< meshes at once, each in its own worker process (>= 1)
  ShardSpec shard;                  ///< this sweep's part of the inputs
  /// Stop after this many meshes were processed (0 = no limit): a trial run, or a stand-in for a
  /// killed sweep in tests; the rows done stay and a re-run goes on from there.
  int max_meshes = 0;
  std::string source_dir;           ///< relative inputs resolve against it ("" = working folder)
  bool valid(std::string* why) const;
};

/// Hash of what a run computes (its resolved options and group, the repair setting): part of
/// each row's key, so changing an option recomputes the rows.
std::string sweep_options_hash(const RunConfig& r, bool repair);

/// Reads one mesh and applies every run to it: one row per run, in order (never throws for a
/// bad mesh or a failed run: the row has status "error", the message and its exit code). With
/// keep_dir non-empty each run's outputs go to keep_dir/<run>/ (an OutputFolder).
std::vector<SweepRow> sweep_one_mesh(const std::string& mesh_path, const SweepConfig& c, const std::vector<int>& run_ids,
                                     const std::string& keep_dir);

/// What a sweep did.
struct SweepReport {
  int listed = 0;          ///< meshes the inputs name
  int in_shard = 0;        ///< of them in this shard
  int already_done = 0;    ///< meshes skipped: every run's row was in the journal with the same key
  int processed = 0;       ///< meshes run now
  int crashed = 0;         ///< worker processes that died (their rows say so)
  /// The meshes ran in this process, not in forked workers: it had run a factorization before
  /// (core/fork_safety.h); summary.json "workers" says so.
  bool in_process = false;
  bool complete = false;   ///< every mesh of the shard has all its rows
  std::vector<SweepRow> rows;  ///< the table (sweep.csv), table order
  std::vector<std::string> ignored;  ///< listed files that are not meshes
  nlohmann::json summary;  ///< what summary.json holds
};

/// Runs the sweep writing into `dir` as it goes (the folder must exist; the kind and the CLI
/// check it with the experiment layer's in-place folder): sweep.rows.jsonl (one line per row,
/// appended as rows finish), sweep.csv (rewritten in table order at the start and the end, rows
/// appended as they finish in between), summary.json and sweep.png at the end, meshes/ with
/// keep_outputs. Rows already in the journal with the same key are not recomputed. progress is
/// called once per row computed now. Throws InputError / ConfigError for bad inputs or
/// config, IOError when the folder cannot be written.
SweepReport run_sweep(const SweepConfig& c, const std::string& dir, const ProgressFn& progress = {});

/// summary.json of a table: rows, meshes, status counts and pass rate overall and per run,
/// distortion over the ok rows (statistics of mean_K and max_K over meshes), time against size.
nlohmann::json sweep_summary(const std::vector<SweepRow>& rows);
/// sweep.png: pass rate per run, the distribution of mean_K over the ok rows, seconds against
/// faces (log-log). Throws IOError.
void write_sweep_picture(const std::vector<SweepRow>& rows, const std::string& png_path, const std::string& title);

/// The latest row per (mesh, run) of every folder's journal (folders in order), as one table.
/// The same (mesh, run) in two folders must have the same key (else InputError naming both:
/// different mesh contents or options); it is taken once. Throws InputError for a folder that
/// holds no sweep journal.
std::vector<SweepRow> merge_sweep_rows(const std::vector<std::string>& dirs);
/// merge_sweep_rows into `out`: journal, sweep.csv, summary.json, sweep.png, meta.json (the
/// sources), in an output folder checked like every other (force: beside foreign files).
/// Returns the merged table.
std::vector<SweepRow> merge_sweeps(const std::vector<std::string>& dirs, const std::string& out, bool force);

/// The names a sweep folder holds (claimed in its manifest before the sweep starts).
const std::vector<std::string>& sweep_folder_names();

/// The kind's Experiment over a config (kinds/sweep_kind.cpp); in_place().
std::unique_ptr<Experiment> make_sweep_experiment(SweepConfig c);
/// Parses a "sweep" experiment JSON (every key has a default; unknown keys are ConfigError).
SweepConfig parse_sweep_experiment(const nlohmann::json& j, const ExperimentSource& src);
nlohmann::json sweep_config_json(const SweepConfig& c);

}  // namespace orb
