#pragma once
// The results page of a folder of experiment outputs: `index.html`, static (no network, no
// script needed to read it), generic over kinds: it reads only meta.json, config.resolved.json,
// the runs' summary.json and the files present.
#include <string>
#include <nlohmann/json.hpp>

namespace orb {

/// The value at "FILE:key.path" (FILE relative to `experiment_dir`, the key path through objects
/// and list indices); null if the file or the key is missing or the file is not JSON.
nlohmann::json lookup_output_value(const std::string& experiment_dir, const std::string& ref);

/// Writes `dir`/index.html (atomically) over every subfolder of `dir` holding a meta.json, in
/// name order. Experiments whose paper block names the same figure share one section: its title,
/// the description, the stand-in mesh, a table of the paper's numbers next to ours (read through
/// lookup_output_value, with the note saying why they differ), then per run its status, headline
/// numbers from summary.json, every PNG (render first, then tile, tiling, the rest by name) and
/// links to every file. A gallery table (figure, config, what it shows, paper, ours) comes first.
/// Returns the number of images referenced. Throws IOError.
int write_results_page(const std::string& dir, const std::string& title = "orbifold: paper reproduction");

}  // namespace orb
