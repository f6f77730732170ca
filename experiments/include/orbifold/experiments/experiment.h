#pragma once
// Experiments: one JSON file, `"kind"` picks what it does (default "embed"; the kinds are listed
// by experiment_kinds(), src/kinds/registry.cpp). The common layer here reads the file, applies
// `--set key=value` overrides, dispatches on the kind, and runs it into an OutputFolder that it
// completes with config.resolved.json and meta.json. Every run of an experiment is attempted; a
// failed run leaves status "error" and its message in its own summary.json.
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

namespace orb {

/// What happened to one run (one output subfolder).
struct RunRecord {
  std::string name;
  std::string status;     ///< the result's status ("ok", "flipped-faces", ...) or "error"
  std::string message;    ///< why the status is not ok
  int exit_code = 0;      ///< README exit codes: 0 ok, 2 bad input, 3 solver, 4 not usable, 5 bug
  double seconds = 0;
  nlohmann::json extra = nlohmann::json::object();  ///< kind-specific numbers for meta.json
};

/// Runs fn(); an exception becomes a record with status "error", the message and the exit code
/// the CLI would give (2 input/mesh/config/IO, 3 solver or out of memory, 5 internal).
RunRecord run_guarded(const std::string& name, const std::function<RunRecord()>& fn);

/// Called once per finished run: index (0-based), number of runs, the record.
using ProgressFn = std::function<void(int, int, const RunRecord&)>;

/// The run loop of every kind: runs 0..n-1 in order, run i as run_guarded(name(i), run_one(i,
/// dir/name(i))); a failed run gets the error summary.json in its folder (with the keys of
/// error_extra(i) added, may be null) and the others go on; progress (may be null) after each.
std::vector<RunRecord> run_each(const std::string& dir, int n, const std::function<std::string(int)>& name,
                                const std::function<RunRecord(int, const std::string& run_dir)>& run_one,
                                const std::function<nlohmann::json(int)>& error_extra, const ProgressFn& progress);

/// Where the experiment JSON came from (messages name `file`; relative paths resolve against `dir`).
struct ExperimentSource {
  std::string file = "experiment.json";
  std::string dir;
};

/// A parsed and validated experiment of one kind.
class Experiment {
public:
  virtual ~Experiment() = default;
  virtual std::string kind() const = 0;
  virtual std::string name() const = 0;
  /// Every key with its value (defaults filled in, automatic choices as made once run);
  /// parses back to the same experiment.
  virtual nlohmann::json resolved_json() const = 0;
  /// Attempts every run, writing into `dir` (the staging folder); adds kind-specific numbers to
  /// `meta`. Throws only when nothing can be run at all (e.g. the mesh cannot be read).
  virtual std::vector<RunRecord> run(const std::string& dir, nlohmann::json& meta, const ProgressFn& progress) = 0;
  /// The file's "paper" block (what the results page shows next to the outputs; null if none).
  /// parse_experiment takes it off the JSON before the kind parses the rest (any kind has it):
  /// {"figure": "Fig. 2", "title": "...", "mesh": "stand-in ...", "numbers": [{"what": "...",
  ///  "paper": 1.14 or "...", "ours": "RUN/summary.json:distortion.max", "note": "..."}]}.
  nlohmann::json paper;
  /// Kinds that write into their folder as they go and resume from it (sweep) return the names
  /// they write (files; folders with a trailing '/'): run_experiment then hands run() the target
  /// itself, checked as an InPlaceFolder (in_place_folder.h), instead of a staging folder.
  virtual std::vector<std::string> in_place_names() const { return {}; }
};

struct ExperimentKind {
  std::string name;
  std::string description;  ///< one line
  /// Parses and validates (throws ConfigError naming the key path).
  std::function<std::unique_ptr<Experiment>(const nlohmann::json&, const ExperimentSource&)> parse;
};

/// Every kind, in registry order (src/kinds/registry.cpp).
const std::vector<ExperimentKind>& experiment_kinds();
/// Throws ConfigError listing the known kinds.
const ExperimentKind& find_experiment_kind(const std::string& name);

/// Reads the JSON of an experiment file. Throws IOError / ConfigError.
nlohmann::json read_experiment_json(const std::string& path);
/// Applies one override "a.b.0.c=value" (path through objects and list indices). The value is
/// JSON (true, 3, 1e-9, [1,2,3], "x") or else a plain string; keys whose current value or
/// known type is a string always take the text as a string (so group=442 stays "442").
/// Throws ConfigError naming the key (bad syntax, an index out of range, a step into a non-object).
void apply_override(nlohmann::json& j, const std::string& assignment);
/// Dispatches on "kind" (default "embed").
std::unique_ptr<Experiment> parse_experiment(const nlohmann::json& j, const ExperimentSource& src);
/// read_experiment_json + apply_override for each + parse_experiment.
std::unique_ptr<Experiment> load_experiment(const std::string& path, const std::vector<std::string>& overrides = {});

struct ExperimentSummary {
  std::string out_dir;
  std::vector<RunRecord> runs;
  int usable_runs() const;
  std::vector<std::string> failed_runs() const;  ///< names of runs with exit_code != 0
  int exit_code() const;                         ///< the largest exit code of the runs (0 if all ok)
};

struct RunExperimentOptions {
  bool force = false;        ///< write into a non-empty folder orbifold did not write (OutputFolder)
  bool progress = true;      ///< one line per run on stderr
};

/// Checks a "paper" block (see Experiment::paper); throws ConfigError naming the key.
void check_paper_block(const nlohmann::json& paper);

/// Runs `e` into the folder `dir` (created; no OutputFolder: the caller owns it) and writes
/// config.resolved.json and meta.json there (meta.json carries the paper block).
ExperimentSummary run_experiment_in(Experiment& e, const std::string& dir, const RunExperimentOptions& o = {});

/// Runs `e` into `out_dir` (an OutputFolder: staged, manifest, never touches other files; an
/// InPlaceFolder for kinds with in_place_names()) and
/// writes config.resolved.json and meta.json beside the runs. Throws when nothing could be run.
ExperimentSummary run_experiment(Experiment& e, const std::string& out_dir, const RunExperimentOptions& o = {});

}  // namespace orb
