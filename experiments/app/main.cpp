// orbifold: command-line front end. Exit codes (README "Exit codes"):
//   0 success; 1 bad command line; 2 bad input (mesh, file, marks, config, topology);
//   3 solver failure; 4 solved but the result is not usable (flips / residual; outputs written);
//   a usable result with a warning status (collapsed faces, extreme distortion) exits 0, warning on stderr;
//   5 internal error (a bug).
// The verbs live one per file in verbs/ (verbs/registry.cpp lists them); this file maps errors to exit codes.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <new>
#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/errors.h"
#include "orbifold/experiments/version.h"
#include "verbs/verb.h"

int main(int argc, char** argv) {
  orb::tune_allocator(argv);  // re-executes once with allocator tunables (process_tuning.h)
  CLI::App app{"orbifold: Tutte embeddings onto the 17 Euclidean orbifolds (version " + orb::version_string() + ")"};
  app.require_subcommand(1);
  app.set_version_flag("--version", orb::version_string() + " (" + orb::git_revision() + ")");
  const std::vector<orb::cli::Verb> verbs = orb::cli::add_verbs(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    for (const auto& v : verbs)
      if (*v.command) return v.run();
  } catch (const orb::InternalError& e) {
    std::fprintf(stderr, "orbifold: %s\n", e.what());
    return 5;
  } catch (const orb::SolverError& e) {
    std::fprintf(stderr, "orbifold: solver error: %s\n", e.what());
    return 3;
  } catch (const orb::Error& e) {
    std::fprintf(stderr, "orbifold: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "orbifold: out of memory\n");
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orbifold: internal error: %s\n", e.what());
    return 5;
  }
  return 1;
}
