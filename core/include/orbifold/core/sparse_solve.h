#pragma once
// Sparse solves: CHOLMOD supernodal Cholesky for SPD systems, UMFPACK LU otherwise, and two
// iterative paths for SPD systems (CG with incomplete Cholesky; CG with smoothed-aggregation AMG,
// see amg.h). The object keeps the symbolic analysis and the numeric factor (or the multigrid
// hierarchy), so new right-hand sides and new values with the same pattern re-solve cheaply.
#include <Eigen/Sparse>
#include "orbifold/core/amg.h"
#include <memory>
#include <string>
#include <vector>
#include "orbifold/core/name_table.h"

namespace orb {

using SpMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

enum class LinearSolver { Auto, Cholmod, EigenLDLT, UmfpackLU, EigenLU, ConjugateGradient, AmgCG };
const char* to_string(LinearSolver s);  ///< "auto", "cholmod", "ldlt", "umfpack", "eigen-lu", "cg", "amg"
/// Whether `s` needs a symmetric (SPD) system: cholmod, ldlt, cg, amg.
bool needs_symmetric(LinearSolver s);
/// Whether `s` is iterative (cg, amg): its result meets a residual target rather than being exact.
bool is_iterative(LinearSolver s);
LinearSolver linear_solver_from_string(const std::string&);
const std::vector<LinearSolver>& all_linear_solvers();
template <> const NameTable<LinearSolver>& name_table<LinearSolver>();  ///< core/name_table.h

/// Fill-reducing ordering for the Cholesky paths. Auto: AMD below 100K unknowns, METIS (nested
/// dissection) above; CholmodDefault: CHOLMOD's own choice (tries AMD, then METIS if the fill is
/// high, keeping the better one — slower to analyze).
enum class Ordering { Auto, AMD, METIS, CholmodDefault };
const char* to_string(Ordering o);  ///< "auto", "amd", "metis", "cholmod-default"
Ordering ordering_from_string(const std::string&);
const std::vector<Ordering>& all_orderings();
template <> const NameTable<Ordering>& name_table<Ordering>();  ///< core/name_table.h
/// Configures a CHOLMOD common block for `o` and a matrix with n rows.
void configure_cholmod_ordering(void* cholmod_common_ptr, Ordering o, long n);

class SparseSolve {
public:
  /// symmetric: A is SPD (Cholesky paths allowed). Auto picks CHOLMOD for SPD, UMFPACK otherwise.
  explicit SparseSolve(LinearSolver kind = LinearSolver::Auto, bool symmetric = true, double cg_tol = 1e-10);
  ~SparseSolve();
  SparseSolve(SparseSolve&&) noexcept;
  SparseSolve& operator=(SparseSolve&&) noexcept;
  /// Symbolic analysis (ordering). A: n by n, full storage (both triangles).
  void analyze(const SpMat& A);
  /// Numeric factorization; same pattern as analyze(). Throws SolverError (not SPD, singular).
  void factorize(const SpMat& A);
  void compute(const SpMat& A) { analyze(A); factorize(A); }
  /// B: n by k. Throws SolverError if not factorized or the solve fails. X0 (n by k): a starting
  /// point for the iterative kinds (ignored by the direct ones).
  Eigen::MatrixXd solve(const Eigen::MatrixXd& B, const Eigen::MatrixXd* X0 = nullptr) const;
  /// Iterative kinds: iterations and relative residual of the last solve() (0 for direct ones).
  int last_iterations() const;
  double last_relative_residual() const;
  LinearSolver kind() const;  ///< the resolved kind (never Auto after analyze)
  void set_ordering(Ordering o);  ///< before analyze(); CHOLMOD only
  void set_amg_options(const AmgOptions& o);  ///< before analyze(); amg only
  /// Bytes the numeric factor is expected to take, known after analyze() (0 before): CHOLMOD
  /// from its symbolic factor (supernode values, row indices, permutation: exact), Eigen LDLT
  /// from its symbolic column counts (exact), UMFPACK from its symbolic analysis (nnz(L+U)
  /// without pivoting + 50%, or its worst-case bound for unsymmetric patterns); Eigen SparseLU
  /// and CG have no symbolic estimate and get a conservative one from nnz(A) (SparseLU: a fill
  /// of 8 + 2 log2(n) entries per nonzero of A, about 1.6x the actual on mesh Laplacians).
  double predicted_factor_bytes() const;
  std::string description() const;
private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace orb
