#pragma once
// The two CETM minimizers of the energy of cetm_energy.h: Newton with line search on the
// project's linear-solver strategy, and Ceres. Both hold one log scale factor (the gauge vertex)
// at its starting value: E is invariant under adding a constant to u.
#include <string>
#include <vector>
#include <Eigen/Core>
#include "orbifold/analysis/cetm_energy.h"
#include "orbifold/analysis/cetm_options.h"

namespace orb {

struct CetmMinimization {
  Eigen::VectorXd u;              ///< #V log scale factors (u[gauge] = 0)
  bool converged = false;         ///< max_angle_error <= options.angle_tolerance
  int iterations = 0;             ///< Newton steps / Ceres iterations taken
  int halvings = 0;               ///< Newton: line-search step halvings in total
  int regularized = 0;            ///< Newton: factorizations retried as H + delta I (H singular)
  int symbolic_reused = 0;        ///< Newton: factorizations on the first step's symbolic analysis
  double factor_seconds = 0;      ///< Newton: analysis + factorization seconds over all steps
  double max_angle_error = 0;     ///< max_i |Theta_i - target_i| at u (radians)
  double energy = 0;              ///< E(u)
  std::vector<double> error_history;  ///< max angle error at the start and after every iteration
  std::vector<int> violated;      ///< faces whose new lengths violate the triangle inequality at u
  std::string solver;             ///< linear-solver path (Newton) or Ceres' configuration
  std::string message;            ///< why it stopped, when not converged
  double seconds = 0;
};

/// Newton from u = 0: step d = -H^-1 g on the vertices but the gauge, Armijo backtracking (steps
/// halved up to options.max_halvings times; a step within the energy's rounding error counts as a
/// decrease). A Hessian that cannot be factored (singular: faces past the triangle inequality add
/// nothing) is retried as H + delta I. Throws SolverError when even delta = 1e-2 (relative to the
/// mean diagonal) fails, InputError on invalid options.
CetmMinimization cetm_newton(const CetmProblem& p, const CetmOptions& options, int gauge_vertex = 0);
/// Ceres' Levenberg-Marquardt on the residuals Theta_i(u) - target_i, one residual block per
/// vertex over its one-ring's scale factors. Throws InputError on invalid options.
CetmMinimization cetm_ceres(const CetmProblem& p, const CetmOptions& options, int gauge_vertex = 0);
/// The minimizer options.minimizer names.
CetmMinimization cetm_minimize(const CetmProblem& p, const CetmOptions& options, int gauge_vertex = 0);

}  // namespace orb
