#include "orbifold/core/sparse_solve.h"
#include <Eigen/CholmodSupport>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <sstream>
#include "orbifold/core/errors.h"

namespace orb {

namespace {
struct SolverName { LinearSolver s; const char* name; };
const SolverName kSolverNames[] = {{LinearSolver::Auto, "auto"},         {LinearSolver::Cholmod, "cholmod"},
                                   {LinearSolver::EigenLDLT, "ldlt"},    {LinearSolver::UmfpackLU, "umfpack"},
                                   {LinearSolver::EigenLU, "eigen-lu"},  {LinearSolver::ConjugateGradient, "cg"}};
}  // namespace

const char* to_string(LinearSolver s) {
  for (const auto& e : kSolverNames) if (e.s == s) return e.name;
  ORB_ASSERT(false, "solver missing from table");
}
LinearSolver linear_solver_from_string(const std::string& s) {
  for (const auto& e : kSolverNames) if (s == e.name) return e.s;
  std::string all;
  for (const auto& e : kSolverNames) all += std::string(all.empty() ? "" : ", ") + e.name;
  throw InputError("unknown linear solver '" + s + "' (expected one of " + all + ")");
}
const std::vector<LinearSolver>& all_linear_solvers() {
  static const std::vector<LinearSolver> v = {LinearSolver::Auto, LinearSolver::Cholmod, LinearSolver::EigenLDLT,
                                              LinearSolver::UmfpackLU, LinearSolver::EigenLU,
                                              LinearSolver::ConjugateGradient};
  return v;
}

struct SparseSolve::Impl {
  LinearSolver kind;
  bool symmetric;
  double cg_tol;
  bool factored = false;
  std::unique_ptr<Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower>> cholmod;
  std::unique_ptr<Eigen::SimplicialLDLT<SpMat, Eigen::Lower>> ldlt;
  std::unique_ptr<Eigen::UmfPackLU<SpMat>> umf;
  std::unique_ptr<Eigen::SparseLU<SpMat>> lu;
  std::unique_ptr<Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>>> cg;
};

SparseSolve::SparseSolve(LinearSolver kind, bool symmetric, double cg_tol) : impl_(new Impl) {
  if (kind == LinearSolver::Auto) kind = symmetric ? LinearSolver::Cholmod : LinearSolver::UmfpackLU;
  if (!symmetric && (kind == LinearSolver::Cholmod || kind == LinearSolver::EigenLDLT ||
                     kind == LinearSolver::ConjugateGradient))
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

std::string SparseSolve::description() const {
  switch (impl_->kind) {
    case LinearSolver::Cholmod: return "CHOLMOD supernodal Cholesky";
    case LinearSolver::EigenLDLT: return "Eigen simplicial LDLT";
    case LinearSolver::UmfpackLU: return "UMFPACK LU";
    case LinearSolver::EigenLU: return "Eigen SparseLU";
    case LinearSolver::ConjugateGradient: return "conjugate gradient (incomplete Cholesky)";
    default: return "auto";
  }
}

void SparseSolve::analyze(const SpMat& A) {
  Impl& s = *impl_;
  s.factored = false;
  switch (s.kind) {
    case LinearSolver::Cholmod:
      s.cholmod = std::make_unique<Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower>>();
      s.cholmod->analyzePattern(A);
      break;
    case LinearSolver::EigenLDLT:
      s.ldlt = std::make_unique<Eigen::SimplicialLDLT<SpMat, Eigen::Lower>>();
      s.ldlt->analyzePattern(A);
      break;
    case LinearSolver::UmfpackLU:
      s.umf = std::make_unique<Eigen::UmfPackLU<SpMat>>();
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
    default: ORB_ASSERT(false, "unresolved solver kind");
  }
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

Eigen::MatrixXd SparseSolve::solve(const Eigen::MatrixXd& B) const {
  const Impl& s = *impl_;
  if (!s.factored) throw SolverError("solve() called before a successful factorize()");
  Eigen::MatrixXd X;
  Eigen::ComputationInfo info = Eigen::Success;
  switch (s.kind) {
    case LinearSolver::Cholmod: X = s.cholmod->solve(B); info = s.cholmod->info(); break;
    case LinearSolver::EigenLDLT: X = s.ldlt->solve(B); info = s.ldlt->info(); break;
    case LinearSolver::UmfpackLU: X = s.umf->solve(B); info = s.umf->info(); break;
    case LinearSolver::EigenLU: X = s.lu->solve(B); info = s.lu->info(); break;
    case LinearSolver::ConjugateGradient: X = s.cg->solve(B); info = s.cg->info(); break;
    default: ORB_ASSERT(false, "unresolved solver kind");
  }
  if (info != Eigen::Success || !X.allFinite())
    throw SolverError(description() + ": solve failed" +
                      (s.kind == LinearSolver::ConjugateGradient ? " (no convergence within the iteration limit)" : ""));
  return X;
}

}  // namespace orb
