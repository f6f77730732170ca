// Extreme eigenvalues of a factored system (Spectra's Lanczos through the system's own products
// and solves) against a dense Eigen eigen-solve of the same matrix, in every system form.
#include <gtest/gtest.h>
#include <Eigen/Dense>
#include <complex>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/system_spectrum.h"

using namespace orb;

namespace {

/// Cotan Laplacian of a closed mesh with vertex 0 pinned (its row and column dropped): SPD,
/// #V-1 by #V-1, with the spread of a mesh Laplacian's spectrum.
SpMat pinned_cotan_laplacian(const TriMesh& m) {
  std::vector<Eigen::Triplet<double>> t;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = m.F(f, k), j = m.F(f, (k + 1) % 3), o = m.F(f, (k + 2) % 3);
      const Eigen::Vector3d u = m.V.row(i) - m.V.row(o), v = m.V.row(j) - m.V.row(o);
      const double w = 0.5 * u.dot(v) / u.cross(v).norm();
      auto add = [&](int a, int b, double s) {
        if (a > 0 && b > 0) t.emplace_back(a - 1, b - 1, s);
      };
      add(i, i, w), add(j, j, w), add(i, j, -w), add(j, i, -w);
    }
  const int n = m.num_vertices() - 1;
  SpMat L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

/// The dense real matrix of the system (columns K e_i) and its extreme eigenvalues.
std::pair<double, double> dense_extremes(const LinearSystem& s) {
  const int n = s.unknowns();
  Eigen::MatrixXd K(n, n);
  for (int i = 0; i < n; ++i) K.col(i) = s.multiply(Eigen::VectorXd::Unit(n, i));
  EXPECT_LT((K - K.transpose()).norm(), 1e-12 * K.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K, Eigen::EigenvaluesOnly);
  return {es.eigenvalues()[0], es.eigenvalues()[n - 1]};
}

void expect_matches_dense(const LinearSystem& s, double rel) {
  const auto [lo, hi] = dense_extremes(s);
  LinearSystemSolver solver;
  solver.setup(LinearSystem(s), {});
  const SystemSpectrum sp = system_spectrum(s, solver);
  ASSERT_TRUE(sp.computed);
  EXPECT_TRUE(sp.converged) << sp.message;
  EXPECT_NEAR(sp.lambda_min, lo, rel * lo);
  EXPECT_NEAR(sp.lambda_max, hi, rel * hi);
  EXPECT_NEAR(sp.condition, hi / lo, 10 * rel * hi / lo);
  EXPECT_GT(sp.condition, 10.0);  // a mesh Laplacian: far from the identity
}

TEST(SystemSpectrum, WholeFormMatchesADenseEigenSolve) {
  LinearSystem s;
  s.K = pinned_cotan_laplacian(make_icosphere(2, 0.2));  // 161 unknowns: Lanczos, not the dense path
  ASSERT_GT(s.unknowns(), SpectrumOptions().ncv);
  expect_matches_dense(s, 1e-7);
}

TEST(SystemSpectrum, SplitAndComplexFormsMatchADenseEigenSolve) {
  const SpMat L = pinned_cotan_laplacian(make_icosphere(1, 0.1));
  const int n = static_cast<int>(L.rows());
  LinearSystem split;
  split.form = LinearSystem::Form::Split;
  split.identical = true;
  split.Kx = L;
  for (int i = 0; i < n; ++i) split.xs.push_back(2 * i), split.ys.push_back(2 * i + 1);
  expect_matches_dense(split, 1e-7);
  // Hermitian H = L + i S with S antisymmetric (one couple per edge): a complex-form system.
  std::vector<Eigen::Triplet<std::complex<double>>> t;
  for (int c = 0; c < L.outerSize(); ++c)
    for (SpMat::InnerIterator it(L, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      const double s = r == c ? 0.0 : (r < c ? 0.05 : -0.05) * std::abs(it.value());
      t.emplace_back(r, c, std::complex<double>(it.value(), s));
    }
  LinearSystem cx;
  cx.form = LinearSystem::Form::Complex;
  cx.H.resize(n, n);
  cx.H.setFromTriplets(t.begin(), t.end());
  expect_matches_dense(cx, 1e-7);
}

TEST(SystemSpectrum, SmallSystemsUseTheDenseMatrixAndBadInputIsRefused) {
  LinearSystem s;
  s.K = pinned_cotan_laplacian(make_icosphere(0));  // 11 unknowns <= ncv: dense path
  const auto [lo, hi] = dense_extremes(s);
  LinearSystemSolver solver;
  solver.setup(LinearSystem(s), {});
  const SystemSpectrum sp = system_spectrum(s, solver);
  EXPECT_NEAR(sp.lambda_min, lo, 1e-12 * hi);
  EXPECT_NEAR(sp.lambda_max, hi, 1e-12 * hi);
  EXPECT_EQ(sp.solves, 0);
  SpectrumOptions bad;
  bad.ncv = 2;
  EXPECT_THROW(system_spectrum(s, solver, bad), InputError);
  LinearSystem other;
  other.K = pinned_cotan_laplacian(make_icosphere(1));
  EXPECT_THROW(system_spectrum(other, solver), InputError);  // the solver holds another system
}

}  // namespace
