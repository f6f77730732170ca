#include "orbifold/core/sparse_solve.h"
#include <Eigen/CholmodSupport>
#include "orbifold/core/fork_safety.h"
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <cmath>
#include <sstream>
#include "orbifold/core/amg.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {
constexpr NameEntry<LinearSolver> kSolverNames[] = {
    {LinearSolver::Auto, "auto"},        {LinearSolver::Cholmod, "cholmod"},
    {LinearSolver::EigenLDLT, "ldlt"},   {LinearSolver::UmfpackLU, "umfpack"},
    {LinearSolver::EigenLU, "eigen-lu"}, {LinearSolver::ConjugateGradient, "cg"},
    {LinearSolver::AmgCG, "amg"}};
constexpr NameEntry<Ordering> kOrderingNames[] = {{Ordering::Auto, "auto"},
                                                  {Ordering::AMD, "amd"},
                                                  {Ordering::METIS, "metis"},
                                                  {Ordering::CholmodDefault, "cholmod-default"}};
}  // namespace

ORB_DEFINE_NAME_TABLE(LinearSolver, "linear solver", kSolverNames, all_linear_solvers)
LinearSolver linear_solver_from_string(const std::string& s) { return value_of<LinearSolver>(s); }
ORB_DEFINE_NAME_TABLE(Ordering, "ordering", kOrderingNames, all_orderings)
Ordering ordering_from_string(const std::string& s) { return value_of<Ordering>(s); }

bool needs_symmetric(LinearSolver s) {
  return s == LinearSolver::Cholmod || s == LinearSolver::EigenLDLT || s == LinearSolver::ConjugateGradient ||
         s == LinearSolver::AmgCG;
}
bool is_iterative(LinearSolver s) { return s == LinearSolver::ConjugateGradient || s == LinearSolver::AmgCG; }

namespace {
// The Eigen wrappers keep the library objects holding the symbolic analysis in protected
// members; these subclasses only read them, for predicted_factor_bytes().
struct CholmodLLT : Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> {
  const cholmod_factor* factor() const { return m_cholmodFactor; }
};
struct EigenLDLT : Eigen::SimplicialLDLT<SpMat, Eigen::Lower> {
  Eigen::Index stored_nonzeros() const { return m_matrix.nonZeros(); }
};
struct UmfpackLU : Eigen::UmfPackLU<SpMat> {
  double umfpack_info(int i) const { return m_umfpackInfo(i); }
};
}  // namespace

struct SparseSolve::Impl {
  Ordering ordering = Ordering::Auto;
  LinearSolver kind;
  bool symmetric;
  double cg_tol;
  bool factored = false;
  double predicted_bytes = 0;
  std::unique_ptr<CholmodLLT> cholmod;
  std::unique_ptr<EigenLDLT> ldlt;
  std::unique_ptr<UmfpackLU> umf;
  std::unique_ptr<Eigen::SparseLU<SpMat>> lu;
  std::unique_ptr<Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>>> cg;
  std::unique_ptr<AmgSolver<double>> amg;
  AmgOptions amg_options;
  mutable int iterations = 0;
  mutable double residual = 0;
  double predict_bytes(const SpMat& A) const;
};

SparseSolve::SparseSolve(LinearSolver kind, bool symmetric, double cg_tol) : impl_(new Impl) {
  if (kind == LinearSolver::Auto) kind = symmetric ? LinearSolver::Cholmod : LinearSolver::UmfpackLU;
  if (!symmetric && needs_symmetric(kind))
    throw InputError(std::string("linear solver '") + to_string(kind) +
                     "' needs a symmetric system; mean-value weights need umfpack or eigen-lu");
  impl_->kind = kind;
  impl_->symmetric = symmetric;
  impl_->cg_tol = cg_tol;
}
SparseSolve::~SparseSolve() = default;
SparseSolve::SparseSolve(SparseSolve&&) noexcept = default;
SparseSolve& SparseSolve::operator=(SparseSolve&&) noexcept = default;

LinearSolver SparseSolve::kind() const { return impl_->kind; }
void SparseSolve::set_ordering(Ordering o) { impl_->ordering = o; }
void SparseSolve::set_amg_options(const AmgOptions& o) { impl_->amg_options = o; }

void configure_cholmod_ordering(void* ptr, Ordering o, long n) {
  cholmod_common& c = *static_cast<cholmod_common*>(ptr);
  if (o == Ordering::CholmodDefault) return;
  const bool metis = o == Ordering::METIS || (o == Ordering::Auto && n > 100000);
  c.nmethods = 1;
  c.method[0].ordering = metis ? CHOLMOD_METIS : CHOLMOD_AMD;
  c.postorder = 1;
}

std::string SparseSolve::description() const {
  switch (impl_->kind) {
    case LinearSolver::Cholmod: return "CHOLMOD supernodal Cholesky";
    case LinearSolver::EigenLDLT: return "Eigen simplicial LDLT";
    case LinearSolver::UmfpackLU: return "UMFPACK LU";
    case LinearSolver::EigenLU: return "Eigen SparseLU";
    case LinearSolver::ConjugateGradient: return "conjugate gradient (incomplete Cholesky)";
    case LinearSolver::AmgCG:
      return "conjugate gradient, " + (impl_->amg ? impl_->amg->description() : std::string("SA-AMG")) + " preconditioner";
    default: return "auto";
  }
}

double SparseSolve::predicted_factor_bytes() const { return impl_->predicted_bytes; }
int SparseSolve::last_iterations() const { return impl_->iterations; }
double SparseSolve::last_relative_residual() const { return impl_->residual; }

double SparseSolve::Impl::predict_bytes(const SpMat& A) const {
  const double n = static_cast<double>(A.rows()), nnz = static_cast<double>(A.nonZeros());
  const double d = sizeof(double), i = sizeof(int);
  switch (kind) {
    case LinearSolver::Cholmod: {
      const cholmod_factor* L = cholmod ? cholmod->factor() : nullptr;
      if (!L) return 0;
      // Perm + ColCount always; supernodal: values (xsize), row indices (ssize), four arrays of
      // nsuper+1 (super, pi, px, and the head of s); simplicial: p, i, nz, next, prev + lnz values.
      double b = 2 * n * i;
      if (L->is_super) {
        b += static_cast<double>(L->xsize) * d + static_cast<double>(L->ssize) * i +
             4 * (static_cast<double>(L->nsuper) + 1) * i;
      } else {
        const double lnz = cholmod->cholmod().lnz > 0 ? cholmod->cholmod().lnz : nnz;
        b += lnz * (d + i) + 5 * (n + 2) * i;
      }
      return b;
    }
    case LinearSolver::EigenLDLT:
      // L (values, inner indices, outer starts), D, the permutation and its inverse.
      return ldlt ? static_cast<double>(ldlt->stored_nonzeros()) * (d + i) + (n + 1) * i + n * d + 2 * n * i : 0;
    case LinearSolver::UmfpackLU: {
      if (!umf) return 0;
      // With the symmetric strategy (what UMFPACK picks for our symmetric patterns) the analysis
      // knows nnz(L+U) without pivoting; allow 50% for off-diagonal pivots. Its own bound
      // (NUMERIC_SIZE_ESTIMATE) assumes worst-case pivoting: ~18x the actual size on a mesh
      // Laplacian, so it is only the fallback for the unsymmetric strategy.
      const double strategy = umf->umfpack_info(UMFPACK_STRATEGY_USED);
      const double lunz = umf->umfpack_info(UMFPACK_SYMMETRIC_LUNZ);
      if (strategy == UMFPACK_STRATEGY_SYMMETRIC && std::isfinite(lunz) && lunz > 0)
        return 1.5 * lunz * (d + i) + 6 * n * i;
      const double units = umf->umfpack_info(UMFPACK_NUMERIC_SIZE_ESTIMATE), unit = umf->umfpack_info(UMFPACK_SIZE_OF_UNIT);
      if (std::isfinite(units) && units > 0 && std::isfinite(unit) && unit > 0) return units * unit;
      return nnz * (8 + 2 * std::log2(std::max(2.0, n))) * (d + i);
    }
    case LinearSolver::EigenLU:
      // No symbolic estimate before factorize(); fill of mesh-like matrices under COLAMD grows
      // like log n per nonzero: 8 + 2 log2(n) stored entries (L and U) per nonzero of A.
      return nnz * (8 + 2 * std::log2(std::max(2.0, n))) * (d + i) + 4 * n * i;
    case LinearSolver::ConjugateGradient:
      // Incomplete Cholesky (lower half of A plus the default fill of 10 per column, scaling,
      // permutations) and the solver's work vectors.
      return (0.5 * (nnz + n) + 10 * n) * (d + i) + 3 * n * i + 6 * n * d;
    case LinearSolver::AmgCG:
      // The hierarchy (fine copy plus coarse levels, operator complexity ~1.5) and CG vectors.
      return 2.5 * nnz * (d + i) + 16 * n * d;
    default: return 0;
  }
}

void SparseSolve::analyze(const SpMat& A) {
  Impl& s = *impl_;
  s.factored = false;
  s.predicted_bytes = 0;
  switch (s.kind) {
    case LinearSolver::Cholmod:
      note_openmp_may_have_started();  // CHOLMOD's supernodal numeric runs OpenMP regions
      s.cholmod = std::make_unique<CholmodLLT>();
      // Failures come back as SolverError; CHOLMOD's own messages would be stray output lines.
      s.cholmod->cholmod().print = 0;
      configure_cholmod_ordering(&s.cholmod->cholmod(), s.ordering, A.rows());
      s.cholmod->analyzePattern(A);
      // Eigen does not check the symbolic factor; factorize() would dereference a null one.
      if (!s.cholmod->factor()) {
        const int st = s.cholmod->cholmod().status;
        throw SolverError(std::string("CHOLMOD symbolic analysis of the ") + std::to_string(A.rows()) + "x" +
                          std::to_string(A.cols()) + " system failed (" +
                          (st == CHOLMOD_OUT_OF_MEMORY ? "out of memory"
                           : st == CHOLMOD_TOO_LARGE   ? "problem too large"
                                                       : "status " + std::to_string(st)) +
                          ")");
      }
      break;
    case LinearSolver::EigenLDLT:
      s.ldlt = std::make_unique<EigenLDLT>();
      s.ldlt->analyzePattern(A);
      break;
    case LinearSolver::UmfpackLU:
      s.umf = std::make_unique<UmfpackLU>();
      s.umf->analyzePattern(A);
      break;
    case LinearSolver::EigenLU:
      s.lu = std::make_unique<Eigen::SparseLU<SpMat>>();
      s.lu->analyzePattern(A);
      break;
    case LinearSolver::ConjugateGradient:
      s.cg = std::make_unique<std::remove_reference_t<decltype(*s.cg)>>();
      s.cg->setTolerance(s.cg_tol);
      s.cg->setMaxIterations(std::max<Eigen::Index>(1000, 4 * A.rows()));
      break;
    case LinearSolver::AmgCG: s.amg = std::make_unique<AmgSolver<double>>(s.amg_options); break;
    default: ORB_ASSERT(false, "unresolved solver kind");
  }
  s.predicted_bytes = s.predict_bytes(A);
}

void SparseSolve::factorize(const SpMat& A) {
  Impl& s = *impl_;
  Eigen::ComputationInfo info = Eigen::Success;
  switch (s.kind) {
    case LinearSolver::Cholmod: ORB_ASSERT(s.cholmod, "analyze first"); s.cholmod->factorize(A); info = s.cholmod->info(); break;
    case LinearSolver::EigenLDLT: ORB_ASSERT(s.ldlt, "analyze first"); s.ldlt->factorize(A); info = s.ldlt->info(); break;
    case LinearSolver::UmfpackLU: ORB_ASSERT(s.umf, "analyze first"); s.umf->factorize(A); info = s.umf->info(); break;
    case LinearSolver::EigenLU: ORB_ASSERT(s.lu, "analyze first"); s.lu->factorize(A); info = s.lu->info(); break;
    case LinearSolver::ConjugateGradient: ORB_ASSERT(s.cg, "analyze first"); s.cg->compute(A); info = s.cg->info(); break;
    case LinearSolver::AmgCG: ORB_ASSERT(s.amg, "analyze first"); s.amg->setup(A); break;
    default: ORB_ASSERT(false, "unresolved solver kind");
  }
  if (info != Eigen::Success) {
    std::ostringstream m;
    m << description() << " failed to factor the " << A.rows() << "x" << A.cols() << " system"
      << (s.symmetric ? " (matrix not positive definite: check weights and constraints)" : " (singular matrix)");
    throw SolverError(m.str());
  }
  s.factored = true;
}

Eigen::MatrixXd SparseSolve::solve(const Eigen::MatrixXd& B, const Eigen::MatrixXd* X0) const {
  const Impl& s = *impl_;
  if (!s.factored) throw SolverError("solve() called before a successful factorize()");
  Eigen::MatrixXd X;
  Eigen::ComputationInfo info = Eigen::Success;
  switch (s.kind) {
    case LinearSolver::Cholmod: X = s.cholmod->solve(B); info = s.cholmod->info(); break;
    case LinearSolver::EigenLDLT: X = s.ldlt->solve(B); info = s.ldlt->info(); break;
    case LinearSolver::UmfpackLU: X = s.umf->solve(B); info = s.umf->info(); break;
    case LinearSolver::EigenLU: X = s.lu->solve(B); info = s.lu->info(); break;
    case LinearSolver::ConjugateGradient:
      X = X0 ? Eigen::MatrixXd(s.cg->solveWithGuess(B, *X0)) : Eigen::MatrixXd(s.cg->solve(B));
      info = s.cg->info();
      s.iterations = static_cast<int>(s.cg->iterations());
      s.residual = s.cg->error();
      break;
    case LinearSolver::AmgCG: {
      CgOptions o;
      o.tolerance = s.cg_tol;
      const CgReport r = s.amg->solve(B, X, o, X0);
      s.iterations = r.iterations;
      s.residual = r.relative_residual;
      if (!r.converged) {
        std::ostringstream m;
        m << description() << ": no convergence (relative residual " << r.relative_residual << " after "
          << r.iterations << " iterations, target " << s.cg_tol << ")";
        throw SolverError(m.str());
      }
      break;
    }
    default: ORB_ASSERT(false, "unresolved solver kind");
  }
  if (info != Eigen::Success || !X.allFinite())
    throw SolverError(description() + ": solve failed" +
                      (is_iterative(s.kind) ? " (no convergence within the iteration limit)" : ""));
  return X;
}

}  // namespace orb
