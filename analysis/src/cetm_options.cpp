#include "orbifold/analysis/cetm_options.h"
#include <cmath>
#include <utility>
#include "orbifold/core/errors.h"
#include "orbifold/core/name_table.h"

namespace orb {
namespace {
constexpr NameEntry<CetmMinimizer> kMinimizers[] = {{CetmMinimizer::Newton, "newton"}, {CetmMinimizer::Ceres, "ceres"}};
}  // namespace

ORB_DEFINE_NAME_TABLE(CetmMinimizer, "cetm_solver", kMinimizers, all_cetm_minimizers)
CetmMinimizer cetm_minimizer_from_string(const std::string& s) { return value_of<CetmMinimizer>(s); }

bool CetmOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(angle_tolerance > 0) || !std::isfinite(angle_tolerance))
    return fail("angle_tolerance must be a positive number");
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(armijo > 0 && armijo < 0.5)) return fail("armijo must lie in (0, 0.5)");
  if (max_halvings < 1) return fail("max_halvings must be at least 1");
  if (!(cg_tolerance > 0)) return fail("cg_tolerance must be positive");
  if (amg_min_unknowns < 0) return fail("amg_min_unknowns must be >= 0");
  if (!(memory_budget_mb >= 0)) return fail("memory_budget_mb must be >= 0");
  if (!(max_layout_residual > 0)) return fail("max_layout_residual must be positive");
  std::string amg_why;
  if (!amg.valid(&amg_why)) return fail("amg: " + amg_why);
  return true;
}

nlohmann::json to_json(const CetmOptions& o) {
  return {{"cetm_solver", to_string(o.minimizer)},
          {"angle_tolerance", o.angle_tolerance},
          {"max_iterations", o.max_iterations},
          {"armijo", o.armijo},
          {"max_halvings", o.max_halvings},
          {"solver", to_string(o.solver)},
          {"cg_tolerance", o.cg_tolerance},
          {"amg_min_unknowns", o.amg_min_unknowns},
          {"ordering", to_string(o.ordering)},
          {"memory_budget_mb", o.memory_budget_mb},
          {"max_layout_residual", o.max_layout_residual},
          {"split_boundary_chords", o.split_boundary_chords},
          {"reuse_symbolic", o.reuse_symbolic}};
}

}  // namespace orb
