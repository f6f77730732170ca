// `orbifold study refine`: the refinement convergence study (kind "refinement").
#include "verb.h"
#include <memory>
#include "study_flags.h"

namespace orb::cli {

Verb study_verb(CLI::App& app) {
  struct Args {
    StudyFlags study;
    int levels = 3;
    std::string subdivision = "midpoint";
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("study", "Convergence studies (study refine MESH ...)");
  c->require_subcommand(1);
  auto* r = c->add_subcommand("refine",
                              "Refine N times keeping the marks, embed each level: levels.csv, convergence.png, summary.json");
  a->study.add_to(r);
  r->add_option("--levels", a->levels, "number of refinements (each quadruples the faces) [default 3]");
  r->add_option("--subdivision", a->subdivision, "midpoint (keeps the surface) or loop (smooths it) [default midpoint]");
  return {c, [a] {
            nlohmann::json j = a->study.experiment_json("refinement");
            j["levels"] = a->levels;
            j["subdivision"] = a->subdivision;
            return run_study(j, a->study.out, a->study.force);
          }};
}

}  // namespace orb::cli
