#pragma once
// `orbifold run FOLDER`: every experiment file of a folder into one output folder, then the
// results page (results_page.h) over all of them.
#include <string>
#include <vector>
#include "orbifold/experiments/experiment.h"

namespace orb {

/// The *.json files directly in `dir`, sorted by file name. Throws IOError (not a folder, or no
/// JSON file in it).
std::vector<std::string> experiment_files(const std::string& dir);

struct FolderRunEntry {
  std::string file;        ///< the experiment file
  std::string name;        ///< its output subfolder
  ExperimentSummary summary;
  std::string error;       ///< non-empty if the experiment could not run at all (e.g. its mesh is unreadable)
  int error_code = 0;      ///< README exit code of that error
  double seconds = 0;
  int exit_code() const { return error.empty() ? summary.exit_code() : error_code; }
};

struct FolderRunSummary {
  std::string out_dir;
  std::vector<FolderRunEntry> experiments;
  int exit_code() const;  ///< the largest of the experiments' codes
};

/// Parses every file of experiment_files(dir) first (with the overrides applied to each; a bad
/// file is a ConfigError before anything runs; two files naming the same experiment too), then
/// runs each into `out_dir`/<experiment name> inside one OutputFolder (manifest, staging, never
/// touching files orbifold did not write), with a progress line per run and one per experiment
/// on stderr, and writes `out_dir`/index.html. An experiment that cannot run at all leaves an
/// error in its meta.json and on the page; the others go on.
FolderRunSummary run_experiment_folder(const std::string& dir, const std::string& out_dir,
                                       const RunExperimentOptions& o = {},
                                       const std::vector<std::string>& overrides = {});

}  // namespace orb
