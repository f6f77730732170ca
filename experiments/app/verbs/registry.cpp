// The `orbifold` verbs. Adding one: a file verbs/<name>_verb.cpp defining `Verb <name>_verb(CLI::App&)`
// (copy measure_verb.cpp), plus its line in each list below.
#include "verb.h"

namespace orb::cli {

Verb info_verb(CLI::App& app);
Verb groups_verb(CLI::App& app);
Verb embed_verb(CLI::App& app);
Verb run_verb(CLI::App& app);
Verb measure_verb(CLI::App& app);
Verb compare_verb(CLI::App& app);
Verb study_verb(CLI::App& app);
Verb options_verb(CLI::App& app);
Verb generate_verb(CLI::App& app);
Verb cetm_verb(CLI::App& app);
Verb map_verb(CLI::App& app);
Verb pattern_verb(CLI::App& app);
Verb quads_verb(CLI::App& app);
Verb sweep_verb(CLI::App& app);
Verb sweep_merge_verb(CLI::App& app);

std::vector<Verb> add_verbs(CLI::App& app) {
  return {
      info_verb(app),
      groups_verb(app),
      embed_verb(app),
      run_verb(app),
      measure_verb(app),
      compare_verb(app),
      study_verb(app),
      options_verb(app),
      generate_verb(app),
      cetm_verb(app),
      map_verb(app),
      pattern_verb(app),
      quads_verb(app),
      sweep_verb(app),
      sweep_merge_verb(app),
  };
}

CLI::Option* add_force_flag(CLI::App* command, bool& force) {
  return command->add_flag("--force", force,
                           "write into a non-empty folder orbifold did not write (its other files are never touched)");
}

}  // namespace orb::cli
