#pragma once
// One sparse-solver strategy for every method (orbifold Tutte, fixed-boundary Tutte, Newton steps,
// refinement re-solves): a linear system in one of three forms, and the object that picks the
// linear solver for it (CHOLMOD real or complex, UMFPACK, AMG-CG, ...), checks the memory budget,
// falls back from an iterative path that fails, and re-solves new right-hand sides cheaply.
#include <complex>
#include <memory>
#include <string>
#include <vector>
#include <Eigen/Sparse>
#include "orbifold/core/amg.h"
#include "orbifold/core/sparse_solve.h"
#include "orbifold/core/name_table.h"

namespace orb {

using ZSpMat = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;

/// A square system K z = rhs in n real unknowns, stored in one of three forms:
/// Whole: K (n by n, full storage). Split: no entry couples the unknowns xs with the unknowns ys
/// (xs, ys partition 0..n-1), Kx (#xs by #xs) and Ky (#ys by #ys; empty when identical to Kx).
/// Complex: unknowns come in pairs (2i, 2i+1) read as u_i = z_2i + i z_2i+1 and K is the real form
/// of the Hermitian H (n/2 by n/2). A right-hand side and a solution are always length n real.
struct LinearSystem {
  enum class Form { Whole, Split, Complex };
  LinearSystem() = default;
  LinearSystem(const LinearSystem&) = default;
  LinearSystem& operator=(const LinearSystem&) = default;
  /// Moves hand the matrices over (Eigen 3.4's SparseMatrix has no move: a defaulted move would
  /// copy every matrix); the source is left empty.
  LinearSystem(LinearSystem&& o);
  LinearSystem& operator=(LinearSystem&& o);
  Form form = Form::Whole;
  SpMat K;                 ///< Whole
  SpMat Kx, Ky;            ///< Split (Ky empty when identical)
  bool identical = false;  ///< Split: one matrix for both sets (then #xs == #ys)
  std::vector<int> xs, ys; ///< Split: unknown ids of the x and y systems
  ZSpMat H;                ///< Complex
  /// Unknowns of the matrices held (real count; Complex counts complex unknowns, Split x + y rows).
  int size() const;
  /// Number of real unknowns n (length of the right-hand side).
  int unknowns() const;
  /// K z in the real unknowns (for residual checks). Needs the matrices (not yet handed to a solver).
  Eigen::VectorXd multiply(const Eigen::VectorXd& z) const;
};
/// Frees m's arrays (assigning an empty Eigen 3.4 SparseMatrix keeps its value buffer).
template <class Sparse>
void release_matrix(Sparse& m) {
  Sparse().swap(m);
}
/// to = from without copying (Eigen 3.4's SparseMatrix has no move); to's old arrays are freed,
/// from is left empty.
template <class Sparse>
void take_matrix(Sparse& to, Sparse& from) {
  Sparse held;
  held.swap(from);
  to.swap(held);
}
template <class Sparse>
void take_matrix(Sparse& to, Sparse&& from) {
  take_matrix(to, from);
}
const char* to_string(LinearSystem::Form f);  ///< "whole", "split", "complex"
const std::vector<LinearSystem::Form>& all_system_forms();
template <> const NameTable<LinearSystem::Form>& name_table<LinearSystem::Form>();  ///< core/name_table.h

struct LinearSystemSolverOptions {
  LinearSolver kind = LinearSolver::Auto;
  bool symmetric = true;         ///< the system is symmetric positive definite (Cholesky/CG allowed)
  double cg_tolerance = 1e-12;   ///< relative residual target of the iterative paths
  double memory_budget_mb = 0;   ///< refuse a factorization predicted to need more; 0 = no limit
  Ordering ordering = Ordering::Auto;
  /// Auto: symmetric systems of at least this many unknowns (LinearSystem::size) use AMG-CG,
  /// falling back to CHOLMOD if it fails; smaller ones CHOLMOD. 0 = never AMG.
  int amg_min_unknowns = 0;
  AmgOptions amg;
  bool valid(std::string* why) const;
};

/// The solver settings of a method's options struct (any struct with the fields solver,
/// cg_tolerance, memory_budget_mb, ordering, amg_min_unknowns and amg, e.g. EmbedOptions).
template <class MethodOptions>
LinearSystemSolverOptions linear_solver_options_of(const MethodOptions& o, bool symmetric) {
  LinearSystemSolverOptions c;
  c.kind = o.solver;
  c.symmetric = symmetric;
  c.cg_tolerance = o.cg_tolerance;
  c.memory_budget_mb = o.memory_budget_mb;
  c.ordering = o.ordering;
  c.amg_min_unknowns = o.amg_min_unknowns;
  c.amg = o.amg;
  return c;
}

/// Factors (or sets up the multigrid for) one LinearSystem and solves it for new right-hand sides.
/// Auto: UMFPACK for non-symmetric systems, AMG-CG for large symmetric ones, CHOLMOD otherwise.
class LinearSystemSolver {
public:
  LinearSystemSolver();
  ~LinearSystemSolver();
  LinearSystemSolver(LinearSystemSolver&&) noexcept;
  LinearSystemSolver& operator=(LinearSystemSolver&&) noexcept;
  /// Takes the system (its matrices are released once factored, unless a fall-back may need them).
  /// Adds the analysis and factorization seconds to *t_analyze / *t_factor (may be null).
  /// Throws SolverError (not positive definite, singular, over the memory budget) and InputError
  /// (a complex system with a solver that has no complex path; invalid options).
  void setup(LinearSystem system, const LinearSystemSolverOptions& options, double* t_analyze = nullptr,
             double* t_factor = nullptr);
  /// Convenience: a real n by n system (form Whole).
  void setup(SpMat K, const LinearSystemSolverOptions& options, double* t_analyze = nullptr,
             double* t_factor = nullptr);
  /// New values for the system set up, e.g. a Newton step's Hessian. A Whole system on a direct
  /// path whose K has the pattern of the one analyzed (same sizes and compressed index arrays)
  /// re-factors on the kept symbolic analysis and returns true; anything else (another pattern,
  /// an iterative path, another form, nothing set up) is a fresh setup(K, options) and returns
  /// false. Throws as setup() (a failed re-factorization keeps the analysis for the next call).
  bool refactor(SpMat K, const LinearSystemSolverOptions& options, double* t_analyze = nullptr,
                double* t_factor = nullptr);
  /// rhs: length n. guess (length n, or null): a starting point for the iterative paths.
  /// Throws SolverError; auto's AMG-CG falls back to CHOLMOD once if it does not converge.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs, const Eigen::VectorXd* guess = nullptr);
  /// No further solve will be asked: frees the factorization (or the multigrid levels), keeping
  /// what use_direct() needs. solve() then throws InputError until use_direct() factors anew.
  void release_factorization();
  /// Auto chose AMG-CG and has not fallen back yet: the caller may still ask for CHOLMOD.
  bool can_fall_back() const;
  /// Switches auto's AMG-CG to CHOLMOD (factors now); why goes into description().
  void use_direct(double* t_analyze, double* t_factor, const std::string& why);
  double predicted_bytes() const;  ///< factor (or hierarchy) memory predicted before factoring
  int iterations() const;          ///< last solve: CG iterations (worst coordinate); 0 for direct paths
  double residual() const;         ///< last solve: relative residual reached (iterative paths)
  int unknowns() const;            ///< n of the system set up
  std::string description() const; ///< which path ran, with the form and any fall-back
private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orb
