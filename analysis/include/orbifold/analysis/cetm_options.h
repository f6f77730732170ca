#pragma once
// Options of the CETM method (Springborn, Schroeder & Pinkall 2008, cetm.h) and its two minimizers.
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/core/amg.h"
#include "orbifold/core/name_table.h"
#include "orbifold/core/sparse_solve.h"

namespace orb {

/// Newton: Newton's method with Armijo backtracking on the convex energy, each step one sparse
/// solve with the Hessian (the cotan Laplacian of the new metric) by LinearSystemSolver.
/// Ceres: Ceres' Levenberg-Marquardt trust region on the residuals Theta_i - target_i (the energy's
/// gradient, whose Jacobian is the same Laplacian), sparse normal Cholesky.
enum class CetmMinimizer { Newton, Ceres };
const char* to_string(CetmMinimizer m);  ///< "newton", "ceres"
/// Inverse of to_string(CetmMinimizer); throws InputError listing the valid names.
CetmMinimizer cetm_minimizer_from_string(const std::string& s);
const std::vector<CetmMinimizer>& all_cetm_minimizers();
template <> const NameTable<CetmMinimizer>& name_table<CetmMinimizer>();  ///< core/name_table.h

struct CetmOptions {
  CetmMinimizer minimizer = CetmMinimizer::Newton;  ///< JSON "cetm_solver"
  double angle_tolerance = 1e-10;  ///< converged when max_i |Theta_i - target_i| is at most this (radians)
  int max_iterations = 200;        ///< Newton steps / Ceres iterations
  double armijo = 1e-4;            ///< Newton: sufficient-decrease constant of the line search, in (0, 0.5)
  int max_halvings = 60;           ///< Newton: step halvings before a line search gives up
  /// Newton: the linear solver of each step (the Hessian is symmetric positive definite once one
  /// scale factor is fixed). Auto with amg_min_unknowns 0 is CHOLMOD.
  LinearSolver solver = LinearSolver::Auto;
  double cg_tolerance = 1e-12;
  int amg_min_unknowns = 0;
  AmgOptions amg;
  Ordering ordering = Ordering::Auto;
  double memory_budget_mb = 0;
  /// Relative tolerance (to the tile diameter) of the layout's seam, corner and mirror residuals
  /// above which the result is not usable.
  double max_layout_residual = 1e-6;
  /// Split interior edges joining two boundary vertices first, as the orbifold embedding does
  /// (mirror groups: such an edge would flatten its triangles on the straight boundary).
  bool split_boundary_chords = true;
  /// Newton: one symbolic analysis for every step (the Hessian's pattern, the mesh's edges, is
  /// the same at every step; LinearSystemSolver::refactor). false: a fresh setup per step.
  bool reuse_symbolic = true;
  bool valid(std::string* why) const;
};

/// The options as JSON (cetm_solver, angle_tolerance, max_iterations, ...).
nlohmann::json to_json(const CetmOptions& o);

}  // namespace orb
