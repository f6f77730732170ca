// The run-option table: one line per EmbedOptions field (see option_table.h). Adding a run
// option = a field in EmbedOptions (with its default and its check in valid()) + one line here.
#include <sstream>
#include "orbifold/embeddings/option_builders.h"

namespace orb {

namespace {

using O = EmbedOptions;
using namespace detail;

/// tile_shape: JSON [[a, b], [c, d]]; CLI "s" (= diag(1, s)) or "a,b,c,d".
OptionSpec<O> tile_shape_option() {
  OptionSpec<O> s{"tile_shape", "--tile-shape", "2x2 matrix",
                  "linear map of the tile for groups with moduli (det > 0); CLI: s (= diag(1,s)) or a,b,c,d",
                  {}, {}, {}};
  s.read = [](const nlohmann::json& t, O& o) {
    const bool ok = t.is_array() && t.size() == 2 && t[0].is_array() && t[1].is_array() && t[0].size() == 2 &&
                    t[1].size() == 2 && t[0][0].is_number() && t[0][1].is_number() && t[1][0].is_number() &&
                    t[1][1].is_number();
    if (!ok) throw InputError("expected a 2x2 array of numbers [[a, b], [c, d]], found " + t.dump());
    o.tile_shape << t[0][0].get<double>(), t[0][1].get<double>(), t[1][0].get<double>(), t[1][1].get<double>();
  };
  s.write = [](const O& o) {
    const auto& m = o.tile_shape;
    return nlohmann::json{{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}};
  };
  s.parse_text = [](const std::string& text) {
    std::vector<double> v;
    std::stringstream ss(text);
    std::string tok;
    while (std::getline(ss, tok, ',')) {
      try {
        v.push_back(number_from_text(tok));
      } catch (const InputError&) {
        throw InputError("'" + tok + "' is not a number (expected s or a,b,c,d)");
      }
    }
    if (v.size() == 1) return nlohmann::json{{1.0, 0.0}, {0.0, v[0]}};
    if (v.size() == 4) return nlohmann::json{{v[0], v[1]}, {v[2], v[3]}};
    throw InputError("expected one number (aspect) or four (a,b,c,d), got " + std::to_string(v.size()));
  };
  return s;
}

}  // namespace

const std::vector<OptionSpec<EmbedOptions>>& run_option_table() {
  static const std::vector<OptionSpec<O>> table = {
      enum_option<O>("weights", "--weights,-w", "edge weights", [](O& o) -> auto& { return o.weights; },
                     &all_weight_types, &to_string, &weight_type_from_string),
      enum_option<O>("negative_weights", "--negative-weights", "what to do with negative cotan weights",
                     [](O& o) -> auto& { return o.negative_weights; }, &all_negative_policies, &to_string,
                     &negative_policy_from_string),
      bool_option<O>("flip_fallback", "--no-flip-fallback",
                     "a policy that can flip (keep) re-solves with mvc weights when a face flips",
                     [](O& o) -> auto& { return o.flip_fallback; }),
      enum_option<O>("solver", "--solver", "linear solver (README \"Linear solvers\")",
                     [](O& o) -> auto& { return o.solver; }, &all_linear_solvers, &to_string, &linear_solver_from_string),
      enum_option<O>("ordering", "--ordering", "fill-reducing ordering of the Cholesky paths",
                     [](O& o) -> auto& { return o.ordering; }, &all_orderings, &to_string, &ordering_from_string),
      bool_option<O>("shape_fix", "--no-shape-fix", "the affine (o, 2222) / diagonal (one-modulus groups) LSCM tile-shape fix",
                     [](O& o) -> auto& { return o.shape_fix; }),
      enum_option<O>("shape_fix_weights", "--shape-fix-weights",
                     "face weights of the shape fix's LSCM energy (uniform: as the authors' code)",
                     [](O& o) -> auto& { return o.shape_fix_weights; }, &all_shape_fix_weights, &to_string,
                     &shape_fix_weights_from_string),
      tile_shape_option(),
      number_option<O>("max_residual", "--max-residual", "relative harmonic residual above which a result is not usable",
                       [](O& o) -> auto& { return o.max_residual; }),
      number_option<O>("cg_tolerance", "--cg-tolerance", "relative residual target of the iterative solvers",
                       [](O& o) -> auto& { return o.cg_tolerance; }),
      integer_option<O>("amg_min_unknowns", "--amg-min-unknowns",
                        "solver auto: multigrid-preconditioned CG from this many unknowns, CHOLMOD below (0 = never)",
                        [](O& o) -> auto& { return o.amg_min_unknowns; }),
      number_option<O>("amg.strength", "--amg-strength", "multigrid: strong coupling if |a_ij| >= strength sqrt(a_ii a_jj)",
                       [](O& o) -> auto& { return o.amg.strength; }),
      integer_option<O>("amg.coarse_size", "--amg-coarse-size", "multigrid: stop coarsening at this many unknowns",
                        [](O& o) -> auto& { return o.amg.coarse_size; }),
      integer_option<O>("amg.max_levels", "--amg-max-levels", "multigrid: most levels",
                        [](O& o) -> auto& { return o.amg.max_levels; }),
      number_option<O>("amg.jacobi_omega", "--amg-jacobi-omega", "multigrid: prolongator smoothing weight (0 = estimated)",
                       [](O& o) -> auto& { return o.amg.jacobi_omega; }),
      integer_option<O>("amg.sweeps", "--amg-sweeps", "multigrid: Gauss-Seidel sweeps before and after each coarse correction",
                        [](O& o) -> auto& { return o.amg.sweeps; }),
      integer_option<O>("amg.smoother_blocks", "--amg-smoother-blocks", "multigrid: row blocks smoothed in parallel",
                        [](O& o) -> auto& { return o.amg.smoother_blocks; }),
      bool_option<O>("split_boundary_chords", "--no-split-boundary-chords",
                     "split interior edges joining two boundary vertices first (mirror groups)",
                     [](O& o) -> auto& { return o.split_boundary_chords; }),
      bool_option<O>("decouple", "--no-decouple", "solve separate x and y systems when nothing couples them",
                     [](O& o) -> auto& { return o.decouple; }),
      number_option<O>("memory_budget_mb", "--memory-budget", "refuse factorizations predicted above this many MB (0 = no limit)",
                       [](O& o) -> auto& { return o.memory_budget_mb; }),
      integer_option<O>("cut_seed", "--cut-seed", "!= 0: a different (perturbed shortest-path) cut through the same marks",
                        [](O& o) -> auto& { return o.cut_seed; }, 0),
      bool_option<O>("conditioning", "--conditioning",
                     "estimate the extreme eigenvalues of the system solved (summary.json conditioning)",
                     [](O& o) -> auto& { return o.conditioning; }),
  };
  return table;
}

}  // namespace orb
