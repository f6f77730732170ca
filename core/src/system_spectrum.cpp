#include "orbifold/core/system_spectrum.h"
#include <Eigen/Dense>
#include <Spectra/SymEigsSolver.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include "orbifold/core/errors.h"

namespace orb {

bool SpectrumOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (ncv < 3) return fail("spectrum ncv must be >= 3, found " + std::to_string(ncv));
  if (max_restarts < 1) return fail("spectrum max_restarts must be >= 1");
  if (!(tolerance > 0) || tolerance >= 1) return fail("spectrum tolerance must be in (0, 1)");
  return true;
}

namespace {

/// Spectra operator y = K x (K the system's real form).
struct ProductOp {
  using Scalar = double;
  const LinearSystem* sys;
  int n;
  mutable int count = 0;
  Eigen::Index rows() const { return n; }
  Eigen::Index cols() const { return n; }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, n) = sys->multiply(Eigen::Map<const Eigen::VectorXd>(x, n));
    ++count;
  }
};

/// Spectra operator y = K^-1 x through the factored solver.
struct InverseOp {
  using Scalar = double;
  LinearSystemSolver* solver;
  int n;
  mutable int count = 0;
  Eigen::Index rows() const { return n; }
  Eigen::Index cols() const { return n; }
  void perform_op(const double* x, double* y) const {
    Eigen::Map<Eigen::VectorXd>(y, n) = solver->solve(Eigen::Map<const Eigen::VectorXd>(x, n));
    ++count;
  }
};

/// The largest eigenvalue of op; false if Spectra did not converge.
template <class Op>
bool largest(Op& op, const SpectrumOptions& o, double* value) {
  const int ncv = std::min<int>(o.ncv, static_cast<int>(op.rows()));
  Spectra::SymEigsSolver<Op> eigs(op, 1, ncv);
  // A fixed start vector: the estimate does not depend on a random seed.
  Eigen::VectorXd start = Eigen::VectorXd::LinSpaced(op.rows(), 1.0, 2.0);
  eigs.init(start.data());
  eigs.compute(Spectra::SortRule::LargestAlge, o.max_restarts, o.tolerance, Spectra::SortRule::LargestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful) return false;
  *value = eigs.eigenvalues()[0];
  return true;
}

}  // namespace

SystemSpectrum system_spectrum(const LinearSystem& sys, LinearSystemSolver& solver, const SpectrumOptions& o) {
  std::string why;
  if (!o.valid(&why)) throw InputError(why);
  const int n = sys.unknowns();
  if (solver.unknowns() != n)
    throw InputError("system spectrum: the solver holds " + std::to_string(solver.unknowns()) + " unknowns, the system " +
                     std::to_string(n));
  const auto t0 = std::chrono::steady_clock::now();
  SystemSpectrum s;
  if (n == 0) {
    s.message = "no unknowns";
    return s;
  }
  s.computed = true;
  if (n <= o.ncv) {
    // Too small for a Lanczos basis: the dense matrix, column by column.
    Eigen::MatrixXd K(n, n);
    for (int i = 0; i < n; ++i) K.col(i) = sys.multiply(Eigen::VectorXd::Unit(n, i));
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (K + K.transpose()), Eigen::EigenvaluesOnly);
    s.lambda_min = es.eigenvalues()[0];
    s.lambda_max = es.eigenvalues()[n - 1];
    s.products = n;
    s.converged = true;
  } else {
    ProductOp prod{&sys, n};
    InverseOp inv{&solver, n};
    double inv_max = 0;
    const bool a = largest(prod, o, &s.lambda_max), b = largest(inv, o, &inv_max);
    s.lambda_min = inv_max != 0 ? 1.0 / inv_max : 0.0;
    s.products = prod.count;
    s.solves = inv.count;
    s.converged = a && b;
    if (!a) s.message = "Lanczos did not converge for the largest eigenvalue";
    if (!b) s.message += std::string(s.message.empty() ? "" : "; ") + "Lanczos did not converge for the smallest eigenvalue";
  }
  s.condition = s.lambda_min > 0 ? s.lambda_max / s.lambda_min : std::numeric_limits<double>::infinity();
  if (!(s.lambda_min > 0)) s.message += std::string(s.message.empty() ? "" : "; ") + "the system is not positive definite";
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace orb
