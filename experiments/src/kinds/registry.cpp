// The experiment kinds, keyed by the JSON "kind". Adding a kind: one file kinds/<name>_kind.cpp
// (copy embed_kind.cpp) defining `ExperimentKind <name>_kind()`, plus its line in each list below.
#include "orbifold/experiments/experiment.h"

namespace orb {

ExperimentKind embed_kind();
ExperimentKind measure_kind();
ExperimentKind map_kind();
ExperimentKind pattern_kind();
ExperimentKind quads_kind();
ExperimentKind compare_kind();
ExperimentKind sweep_kind();
ExperimentKind refinement_kind();

const std::vector<ExperimentKind>& experiment_kinds() {
  static const std::vector<ExperimentKind> kinds = {
      embed_kind(),
      measure_kind(),
      map_kind(),
      pattern_kind(),
      quads_kind(),
      compare_kind(),
      sweep_kind(),
      refinement_kind(),
  };
  return kinds;
}

}  // namespace orb
