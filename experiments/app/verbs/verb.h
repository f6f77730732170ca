// One `orbifold` subcommand ("verb"). Adding a verb: one file verbs/<name>_verb.cpp (copy
// measure_verb.cpp) defining `Verb <name>_verb(CLI::App& app)`, plus its line in verbs/registry.cpp.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace orb::cli {

/// A registered subcommand: `command` is the CLI11 subcommand the verb added to the app (its options
/// bound to state the verb owns); `run` executes it after parsing and returns the process exit code
/// (README "Exit codes"); typed orb::Error exceptions are mapped to exit codes by main.
struct Verb {
  CLI::App* command = nullptr;
  std::function<int()> run;
};

/// Every verb added to `app`, in the order of `orbifold --help` (verbs/registry.cpp).
std::vector<Verb> add_verbs(CLI::App& app);

/// `--force`: the flag every verb that writes an output folder offers (output_folder.h).
CLI::Option* add_force_flag(CLI::App* command, bool& force);

}  // namespace orb::cli
