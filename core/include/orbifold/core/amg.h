#pragma once
// Smoothed-aggregation algebraic multigrid (Vanek, Mandel & Brezina 1996) as a preconditioner for
// conjugate gradients, for the SPD (real) and Hermitian positive definite (complex) systems of
// the orbifold solver. Works on any such matrix; built for mesh Laplacians glued by isometries.
//
// Aggregates follow strong couplings only, and a coupling counts as strong only when it is a
// negative real number (an edge inside one sheet of the cut mesh): entries that carry a seam's
// rotation (complex, or positive after a half turn) never join two unknowns into one aggregate,
// so the constant vector stays the right near-null vector of every aggregate and the
// prolongators stay real. The V-cycle is symmetric (forward Gauss-Seidel before the coarse
// correction, backward after; Galerkin coarse operators), so it is a valid CG preconditioner.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace orb {

struct AmgOptions {
  double strength = 0.08;      ///< |a_ij| >= strength * sqrt(a_ii a_jj) for a strong coupling
  int coarse_size = 600;       ///< stop coarsening at or below this many unknowns (dense Cholesky)
  int max_levels = 16;
  /// Prolongator smoothing P = (I - w D_f^-1 A_f) P0; 0 = 4 / (3 lambda_max(D_f^-1 A_f)), estimated
  /// by power iteration on each level.
  double jacobi_omega = 0;
  int sweeps = 1;              ///< Gauss-Seidel sweeps before and after each coarse correction
  /// Levels of 20000+ unknowns split their rows into this many blocks smoothed in parallel
  /// (Gauss-Seidel inside, Jacobi between); results depend on this number, not on the threads.
  int smoother_blocks = 2;
  bool valid(std::string* why = nullptr) const;
};

/// Conjugate-gradient stopping rule and what happened.
struct CgOptions {
  double tolerance = 1e-12;  ///< stop when ||b - A x|| <= tolerance * ||b||
  int max_iterations = 500;
};
struct CgReport {
  int iterations = 0;
  double relative_residual = 0;  ///< ||b - A x|| / ||b|| of the returned x (recomputed, not the recurrence)
  bool converged = false;
};

/// T: double or std::complex<double>. solve() and apply() use the hierarchy's work vectors: one
/// solve at a time per object (they are not reentrant).
template <class T>
class AmgSolver {
public:
  using Mat = Eigen::SparseMatrix<T, Eigen::ColMajor, int>;
  using Vec = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  using Block = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

  explicit AmgSolver(AmgOptions opt = {});
  ~AmgSolver();
  AmgSolver(AmgSolver&&) noexcept;
  AmgSolver& operator=(AmgSolver&&) noexcept;

  using RealMat = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  /// Builds the hierarchy. A: n by n, full storage, Hermitian with a positive diagonal.
  /// Throws SolverError on a non-positive or non-finite diagonal, InputError on a non-square A.
  void setup(const Mat& A);
  /// The same, and A's storage is freed (A left empty) as soon as the hierarchy has its own copy:
  /// the caller's matrix and the hierarchy are never both held.
  void setup(Mat&& A);
  /// The hierarchy of a real symmetric A (for T = complex: x + iy right-hand sides, without a
  /// complex copy of A); the same hierarchy as setup(A.cast<T>()).
  void setup_real(const RealMat& A);
  void setup_real(RealMat&& A);  ///< and A's storage is freed, as setup(Mat&&)
  /// Solves A X = B column by column with preconditioned CG, starting from X0 if given (n by k).
  /// The worst column's report is returned; X is filled even when a column did not converge.
  CgReport solve(const Block& B, Block& X, const CgOptions& cg, const Block* X0 = nullptr) const;
  /// One V-cycle: z ~ A^-1 r. r, z: n.
  void apply(const Vec& r, Vec& z) const;

  /// The matrix given to setup(), rebuilt exactly from the hierarchy's own double copy (n by n,
  /// compressed), so a caller need not keep it for a fall-back. Empty before setup().
  Mat fine_matrix() const;
  /// Frees the levels (the preconditioner and its work vectors) once no solve will follow;
  /// fine_matrix() and description() stay. solve()/apply() need a new setup() after it.
  void release_levels();

  int levels() const;
  std::vector<int> level_sizes() const;
  double operator_complexity() const;  ///< sum of nnz over all levels / nnz of the fine matrix
  double bytes() const;                ///< memory held by the hierarchy (matrices, prolongators, work)
  std::string description() const;     ///< e.g. "SA-AMG 5 levels (655362/ 80000/ ... ), op. complexity 1.4"

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

extern template class AmgSolver<double>;
extern template class AmgSolver<std::complex<double>>;

}  // namespace orb
