// `orbifold compare`: parameterization methods of the same cut disk side by side (kind "compare").
#include "verb.h"
#include <memory>
#include <sstream>
#include "study_flags.h"
#include "orbifold/analysis/comparison_methods.h"

namespace orb::cli {

Verb compare_verb(CLI::App& app) {
  struct Args {
    StudyFlags study;
    std::string methods;
  };
  auto a = std::make_shared<Args>();
  for (const std::string& m : default_comparison_methods()) a->methods += (a->methods.empty() ? "" : ",") + m;
  std::string names;
  for (const auto& m : comparison_methods()) names += (names.empty() ? "" : ", ") + m.name;
  auto* c = app.add_subcommand(
      "compare", "Compare parameterization methods on the same cut disk: compare.csv, overlaid histograms, a folder per method");
  a->study.add_to(c);
  c->add_option("--methods", a->methods, "comma-separated methods (" + names + ") [default " + a->methods + "]");
  return {c, [a] {
            nlohmann::json j = a->study.experiment_json("compare");
            j["methods"] = nlohmann::json::array();
            std::stringstream ss(a->methods);
            std::string m;
            while (std::getline(ss, m, ',')) j["methods"].push_back(m);
            return run_study(j, a->study.out, a->study.force);
          }};
}

}  // namespace orb::cli
