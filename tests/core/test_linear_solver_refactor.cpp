// LinearSystemSolver::refactor: new values on the kept symbolic analysis when the pattern is the
// one analyzed (the solve is then exact for the new matrix), a fresh setup otherwise.
#include <gtest/gtest.h>
#include "orbifold/core/errors.h"
#include "orbifold/core/linear_solver.h"

using namespace orb;

namespace {

/// SPD tridiagonal-plus-corner matrix; `scale` changes the values, `extra` adds entries (0, n-1).
SpMat spd(int n, double scale, bool extra) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, scale * (3.0 + 0.1 * i));
    if (i + 1 < n) t.emplace_back(i, i + 1, -scale), t.emplace_back(i + 1, i, -scale);
  }
  if (extra) t.emplace_back(0, n - 1, -0.5), t.emplace_back(n - 1, 0, -0.5);
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

double residual(const SpMat& A, const Eigen::VectorXd& x, const Eigen::VectorXd& b) { return (A * x - b).norm() / b.norm(); }

TEST(LinearSystemSolverRefactor, SamePatternReusesTheAnalysisOtherPatternsSetUpAfresh) {
  const int n = 300;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, -1.0, 2.0);
  for (LinearSolver kind : {LinearSolver::Cholmod, LinearSolver::EigenLDLT, LinearSolver::UmfpackLU, LinearSolver::EigenLU}) {
    LinearSystemSolverOptions o;
    o.kind = kind;
    LinearSystemSolver s;
    s.setup(spd(n, 1.0, false), o);
    const SpMat A2 = spd(n, 2.5, false);
    double ta = 0, tf = 0;
    EXPECT_TRUE(s.refactor(A2, o, &ta, &tf)) << to_string(kind);
    EXPECT_EQ(ta, 0.0);
    EXPECT_LT(residual(A2, s.solve(b), b), 1e-12) << to_string(kind);  // the new values, not the old
    const SpMat A3 = spd(n, 1.5, true);                                 // another pattern
    EXPECT_FALSE(s.refactor(A3, o)) << to_string(kind);
    EXPECT_LT(residual(A3, s.solve(b), b), 1e-12) << to_string(kind);
    const SpMat A4 = spd(n, 0.7, true);                                 // now that pattern is the analyzed one
    EXPECT_TRUE(s.refactor(A4, o)) << to_string(kind);
    EXPECT_LT(residual(A4, s.solve(b), b), 1e-12) << to_string(kind);
  }
  // An iterative path keeps no factorization to reuse; a failed re-factorization throws and the
  // analysis stays for the next values.
  LinearSystemSolverOptions amg;
  amg.kind = LinearSolver::AmgCG;
  LinearSystemSolver it;
  it.setup(spd(n, 1.0, false), amg);
  EXPECT_FALSE(it.refactor(spd(n, 2.0, false), amg));
  LinearSystemSolverOptions chol;
  chol.kind = LinearSolver::Cholmod;
  LinearSystemSolver s;
  s.setup(spd(n, 1.0, false), chol);
  EXPECT_THROW(s.refactor(spd(n, -1.0, false), chol), SolverError);  // negative definite
  const SpMat A5 = spd(n, 4.0, false);
  EXPECT_TRUE(s.refactor(A5, chol));
  EXPECT_LT(residual(A5, s.solve(b), b), 1e-12);
}

}  // namespace
