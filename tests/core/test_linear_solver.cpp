// The linear-system solver strategy: every form and path solves K z = b; fall-backs and the
// memory budget behave as documented.
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <complex>
#include <string>
#include "orbifold/core/errors.h"
#include "orbifold/core/linear_solver.h"

using namespace orb;

namespace {

/// SPD path-graph Laplacian plus a diagonal shift: tridiagonal, n by n.
SpMat laplacian_1d(int n, double shift) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 + shift + 0.01 * i);
    if (i + 1 < n) { t.emplace_back(i, i + 1, -1.0); t.emplace_back(i + 1, i, -1.0); }
  }
  SpMat A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  return A;
}

Eigen::VectorXd rhs_of(int n) {
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b[i] = std::sin(0.3 * i) + 0.1 * i;
  return b;
}

/// Complex form: a Hermitian chain, diagonal 2.5 + slope i, a rotation e^{0.1 i k} on coupling k.
LinearSystem rotated_chain(int m, double slope) {
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  for (int i = 0; i < m; ++i) {
    t.emplace_back(i, i, 2.5 + slope * i);
    if (i + 1 < m) {
      const std::complex<double> r = std::polar(1.0, 0.1 * i);
      t.emplace_back(i, i + 1, -r);
      t.emplace_back(i + 1, i, -std::conj(r));
    }
  }
  LinearSystem s;
  s.form = LinearSystem::Form::Complex;
  s.H.resize(m, m);
  s.H.setFromTriplets(t.begin(), t.end());
  return s;
}

/// The split form with one real m by m chain Laplacian for both coordinates (x_i = 2i, y_i = 2i+1).
LinearSystem split_identical_chain(int m) {
  LinearSystem sp;
  sp.form = LinearSystem::Form::Split;
  for (int i = 0; i < m; ++i) { sp.xs.push_back(2 * i); sp.ys.push_back(2 * i + 1); }
  sp.Kx = laplacian_1d(m, 0.3);
  sp.identical = true;
  return sp;
}

/// Auto with the multigrid threshold below s's size: AMG-CG, with CHOLMOD as its fall-back.
LinearSystemSolver auto_amg_solver(const LinearSystem& s) {
  LinearSystemSolverOptions o;
  o.amg_min_unknowns = 100;
  LinearSystemSolver ls;
  ls.setup(LinearSystem(s), o);
  return ls;
}

double rel_residual(const LinearSystem& s, const Eigen::VectorXd& z, const Eigen::VectorXd& b) {
  return (s.multiply(z) - b).norm() / b.norm();
}

TEST(LinearSystemSolver, FormTableNamesEveryForm) {
  std::vector<std::string> names;
  for (LinearSystem::Form f : all_system_forms()) names.push_back(to_string(f));
  EXPECT_EQ(names, (std::vector<std::string>{"whole", "split", "complex"}));
}

TEST(LinearSystemSolver, WholeFormEveryKindSolves) {
  const int n = 200;
  const Eigen::VectorXd b = rhs_of(n);
  for (LinearSolver k : all_linear_solvers()) {
    LinearSystem s;
    s.K = laplacian_1d(n, 0.5);
    const LinearSystem copy = s;
    LinearSystemSolverOptions o;
    o.kind = k;
    LinearSystemSolver ls;
    ls.setup(std::move(s), o);
    const Eigen::VectorXd z = ls.solve(b);
    EXPECT_LT(rel_residual(copy, z, b), 1e-9) << to_string(k) << ": " << ls.description();
    EXPECT_EQ(ls.unknowns(), n);
  }
}

TEST(LinearSystemSolver, SplitFormSolvesBothBlocksWithAndWithoutSharedMatrix) {
  const int m = 150;
  // Interleaved unknowns: x at even ids, y at odd ids.
  LinearSystem s;
  s.form = LinearSystem::Form::Split;
  for (int i = 0; i < m; ++i) { s.xs.push_back(2 * i); s.ys.push_back(2 * i + 1); }
  s.Kx = laplacian_1d(m, 0.3);
  s.Ky = laplacian_1d(m, 0.7);
  const Eigen::VectorXd b = rhs_of(2 * m);
  for (bool identical : {false, true}) {
    LinearSystem t = s;
    if (identical) { t.identical = true; t.Ky = SpMat(); }
    const LinearSystem copy = t;
    for (LinearSolver k : {LinearSolver::Cholmod, LinearSolver::AmgCG, LinearSolver::UmfpackLU}) {
      LinearSystemSolverOptions o;
      o.kind = k;
      LinearSystemSolver ls;
      ls.setup(LinearSystem(t), o);
      EXPECT_LT(rel_residual(copy, ls.solve(b), b), 1e-9) << identical << " " << ls.description();
      EXPECT_NE(ls.description().find("decoupled"), std::string::npos);
    }
  }
}

TEST(LinearSystemSolver, ComplexFormMatchesADenseHermitianSolve) {
  const int m = 120;
  const LinearSystem s = rotated_chain(m, 0.0);
  const Eigen::VectorXd b = rhs_of(2 * m);
  const Eigen::MatrixXcd Hd = Eigen::MatrixXcd(s.H);
  Eigen::VectorXcd bc(m);
  for (int i = 0; i < m; ++i) bc[i] = {b[2 * i], b[2 * i + 1]};
  const Eigen::VectorXcd x = Hd.ldlt().solve(bc);
  for (LinearSolver k : {LinearSolver::Cholmod, LinearSolver::AmgCG}) {
    LinearSystemSolverOptions o;
    o.kind = k;
    LinearSystemSolver ls;
    ls.setup(LinearSystem(s), o);
    const Eigen::VectorXd z = ls.solve(b);
    double err = 0;
    for (int i = 0; i < m; ++i) err = std::max(err, std::abs(std::complex<double>(z[2 * i], z[2 * i + 1]) - x[i]));
    EXPECT_LT(err, 1e-9 * x.cwiseAbs().maxCoeff()) << ls.description();
    EXPECT_NE(ls.description().find("complex Hermitian"), std::string::npos);
  }
  // A direct solver without a complex path is refused with a named error.
  LinearSystemSolverOptions o;
  o.kind = LinearSolver::UmfpackLU;
  LinearSystemSolver ls;
  EXPECT_THROW(ls.setup(LinearSystem(s), o), InputError);
}

TEST(LinearSystemSolver, AutoChoosesByTheSizeThresholdAndCanFallBack) {
  const int n = 300;
  const Eigen::VectorXd b = rhs_of(n);
  LinearSystemSolverOptions o;
  o.amg_min_unknowns = 100;
  LinearSystemSolver ls;
  ls.setup(laplacian_1d(n, 0.2), o);
  ASSERT_TRUE(ls.can_fall_back()) << ls.description();
  EXPECT_NE(ls.description().find("SA-AMG"), std::string::npos) << ls.description();
  const Eigen::VectorXd z1 = ls.solve(b);
  EXPECT_GT(ls.iterations(), 0);
  double ta = 0, tf = 0;
  ls.use_direct(&ta, &tf, "test asked");
  EXPECT_FALSE(ls.can_fall_back());
  EXPECT_NE(ls.description().find("test asked; fell back to CHOLMOD"), std::string::npos) << ls.description();
  const Eigen::VectorXd z2 = ls.solve(b);
  EXPECT_EQ(ls.iterations(), 0);
  EXPECT_LT((z1 - z2).norm() / z2.norm(), 1e-9);
  // Below the threshold auto is CHOLMOD with no fall-back; non-symmetric systems UMFPACK.
  LinearSystemSolver small;
  o.amg_min_unknowns = 1000;
  small.setup(laplacian_1d(n, 0.2), o);
  EXPECT_FALSE(small.can_fall_back());
  EXPECT_NE(small.description().find("CHOLMOD"), std::string::npos) << small.description();
  LinearSystemSolver lu;
  o.symmetric = false;
  lu.setup(laplacian_1d(n, 0.2), o);
  EXPECT_NE(lu.description().find("UMFPACK"), std::string::npos) << lu.description();
}

TEST(LinearSystemSolver, MemoryBudgetAndBadInputAreNamedErrors) {
  LinearSystemSolverOptions o;
  o.kind = LinearSolver::Cholmod;
  o.memory_budget_mb = 1e-6;
  LinearSystemSolver ls;
  try {
    ls.setup(laplacian_1d(2000, 0.1), o);
    ADD_FAILURE() << "no exception";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("memory budget"), std::string::npos) << e.what();
  }
  LinearSystemSolverOptions bad;
  bad.cg_tolerance = 2;
  std::string why;
  EXPECT_FALSE(bad.valid(&why));
  EXPECT_NE(why.find("cg_tolerance"), std::string::npos);
  EXPECT_THROW(ls.setup(laplacian_1d(10, 0.1), bad), InputError);
  LinearSystemSolver ok;
  ok.setup(laplacian_1d(10, 0.1), LinearSystemSolverOptions{});
  EXPECT_THROW(ok.solve(Eigen::VectorXd::Ones(9)), InputError);
  // Not positive definite: a SolverError, not a crash.
  LinearSystemSolver neg;
  LinearSystemSolverOptions chol;
  chol.kind = LinearSolver::Cholmod;
  EXPECT_THROW(neg.setup(SpMat(-laplacian_1d(10, 0.1)), chol), SolverError);
}

}  // namespace

TEST(LinearSystem, MovesHandTheMatricesOverWithoutCopying) {
  // Eigen 3.4's SparseMatrix has no move: a defaulted move of LinearSystem copied every matrix.
  LinearSystem s;
  s.K = laplacian_1d(50, 0.1);
  s.H = s.K.cast<std::complex<double>>();
  const double* k = s.K.valuePtr();
  const std::complex<double>* h = s.H.valuePtr();
  LinearSystem moved(std::move(s));
  EXPECT_EQ(moved.K.valuePtr(), k);
  EXPECT_EQ(moved.H.valuePtr(), h);
  EXPECT_EQ(s.K.rows(), 0);
  EXPECT_EQ(s.H.nonZeros(), 0);
  LinearSystem assigned;
  assigned.Kx = laplacian_1d(10, 0.2);
  assigned = std::move(moved);
  EXPECT_EQ(assigned.K.valuePtr(), k);
  EXPECT_EQ(assigned.Kx.rows(), 0);  // the target's old matrices are gone, not swapped back
  EXPECT_EQ(moved.K.rows(), 0);
  EXPECT_EQ(moved.Kx.data().allocatedSize(), 0);  // freed, not left in the source
  // Assigning an empty Eigen matrix keeps the value buffer; release_matrix frees it.
  SpMat big = laplacian_1d(1000, 0.1);
  big = SpMat();
  EXPECT_GT(big.data().allocatedSize(), 0);
  release_matrix(big);
  EXPECT_EQ(big.data().allocatedSize(), 0);
}

TEST(LinearSystemSolver, AutoAmgFallsBackOnTheComplexAndSplitFormsAfterReleasingTheMatrix) {
  // Auto's complex AMG does not keep the caller's matrix: the fall-back to CHOLMOD rebuilds it
  // from the hierarchy and must give the direct solution.
  const int m = 300;
  const LinearSystem c = rotated_chain(m, 0.01);
  const LinearSystem sp = split_identical_chain(m);
  const Eigen::VectorXd b = rhs_of(2 * m);
  for (const LinearSystem& s : {c, sp}) {
    LinearSystemSolver ls = auto_amg_solver(s);
    ASSERT_TRUE(ls.can_fall_back()) << ls.description();
    const Eigen::VectorXd z1 = ls.solve(b);
    EXPECT_GT(ls.iterations(), 0) << ls.description();
    double ta = 0, tf = 0;
    ls.use_direct(&ta, &tf, "test asked");
    EXPECT_NE(ls.description().find("fell back to CHOLMOD"), std::string::npos) << ls.description();
    const Eigen::VectorXd z2 = ls.solve(b);
    EXPECT_EQ(ls.iterations(), 0);
    EXPECT_LT(rel_residual(s, z2, b), 1e-12) << to_string(s.form);
    EXPECT_LT((z1 - z2).norm() / z2.norm(), 1e-9) << to_string(s.form);
  }
}

TEST(LinearSystemSolver, ReleasedFactorizationRefusesSolvesAndStillFallsBack) {
  // release_factorization(): no solve until a new factorization; what auto's fall-back needs
  // stays, so use_direct() afterwards still gives the direct solution (complex, split and whole).
  const int m = 300;
  const LinearSystem c = rotated_chain(m, 0.01);
  const LinearSystem sp = split_identical_chain(m);
  LinearSystem wh;
  take_matrix(wh.K, laplacian_1d(2 * m, 0.3));
  const Eigen::VectorXd b = rhs_of(2 * m);
  for (const LinearSystem& s : {c, sp, wh}) {
    LinearSystemSolver ls = auto_amg_solver(s);
    ASSERT_TRUE(ls.can_fall_back()) << ls.description();
    const Eigen::VectorXd z1 = ls.solve(b);
    const std::string before = ls.description();
    ls.release_factorization();
    EXPECT_EQ(ls.description(), before);  // still names what ran
    EXPECT_THROW(ls.solve(b), InputError) << to_string(s.form);
    double ta = 0, tf = 0;
    ls.use_direct(&ta, &tf, "test asked");
    const Eigen::VectorXd z2 = ls.solve(b);
    EXPECT_LT(rel_residual(s, z2, b), 1e-12) << to_string(s.form);
    EXPECT_LT((z1 - z2).norm() / z2.norm(), 1e-9) << to_string(s.form);
  }
  // A direct factor is freed too: no solve after it.
  LinearSystemSolverOptions o;
  o.kind = LinearSolver::Cholmod;
  LinearSystemSolver direct;
  direct.setup(laplacian_1d(m, 0.3), o);
  EXPECT_EQ(direct.solve(rhs_of(m)).size(), m);
  direct.release_factorization();
  EXPECT_THROW(direct.solve(rhs_of(m)), InputError);
}
