// CETM energy (Springborn, Schroeder & Pinkall 2008): the Lobachevsky function against known
// values, the gradient against finite differences of the energy, the Hessian against finite
// differences of the gradient, also where faces violate the triangle inequality.
#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include "orbifold/analysis/cetm_energy.h"
#include "orbifold/analysis/lobachevsky.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"

using namespace orb;

namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::VectorXd random_vector(int n, double scale, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

/// A small problem with arbitrary (not Gauss-Bonnet) targets: the derivatives do not care.
CetmProblem small_problem(unsigned seed) {
  const TriMesh m = make_bumpy_blob(1, 0.3, seed);
  Eigen::VectorXd target = Eigen::VectorXd::Constant(m.num_vertices(), 2 * kPi);
  target += random_vector(m.num_vertices(), 0.5, seed + 7);
  return cetm_problem(m, target);
}

}  // namespace

TEST(Lobachevsky, KnownValues) {
  // Catalan's constant, Cl2(pi/3) (the maximum of Cl2) and the duplication Cl2(2t) = 2Cl2(t) - 2Cl2(pi - t).
  EXPECT_NEAR(clausen2(kPi / 2), 0.91596559417721901505, 1e-15);
  EXPECT_NEAR(clausen2(kPi / 3), 1.01494160640965362502, 1e-15);
  for (double t : {0.1, 0.7, 1.3, 2.9}) {
    EXPECT_NEAR(clausen2(2 * t), 2 * clausen2(t) - 2 * clausen2(kPi - t), 1e-14) << t;
    EXPECT_NEAR(clausen2(-t), -clausen2(t), 1e-15);
    EXPECT_NEAR(clausen2(t + 2 * kPi), clausen2(t), 1e-13);
  }
  EXPECT_EQ(clausen2(0), 0);
  EXPECT_NEAR(lobachevsky(kPi / 2), 0, 1e-15);
  EXPECT_NEAR(lobachevsky(kPi), 0, 1e-15);
  // L'(x) = -log|2 sin x|.
  for (double x : {0.05, 0.4, 1.0, 1.9, 3.0}) {
    const double h = 1e-5;
    EXPECT_NEAR((lobachevsky(x + h) - lobachevsky(x - h)) / (2 * h), -std::log(2 * std::sin(x)), 1e-8) << x;
  }
}

TEST(CetmEnergy, TriangleAnglesOfAnEquilateralAndAFlatTriangle) {
  Eigen::Vector3d a, hc;
  EXPECT_TRUE(cetm_triangle_angles(Eigen::Vector3d::Constant(0.3), a, hc));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a[k], kPi / 3, 1e-15);
    EXPECT_NEAR(hc[k], 0.5 / std::sqrt(3.0), 1e-15);
  }
  // Sides 1, 1, 3: no triangle; angle pi opposite the long side.
  EXPECT_FALSE(cetm_triangle_angles(Eigen::Vector3d(0, 2 * std::log(3.0), 0), a, hc));
  EXPECT_EQ(a, Eigen::Vector3d(0, kPi, 0));
  EXPECT_EQ(hc, Eigen::Vector3d::Zero());
}

TEST(CetmEnergy, GradientIsTargetMinusAngleSumAndMatchesFiniteDifferences) {
  const CetmProblem p = small_problem(3);
  const Eigen::VectorXd u = random_vector(p.num_vertices(), 0.3, 11);
  ASSERT_TRUE(cetm_angles(p, u).violated.empty());
  const Eigen::VectorXd g = cetm_gradient(p, u);
  // Angle sums recomputed from the angles, independently of the gradient's accumulation.
  const CetmAngles a = cetm_angles(p, u);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(p.num_vertices());
  for (int f = 0; f < p.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) theta[p.F(f, k)] += a.angle(f, k);
  EXPECT_LT((g - (p.target - theta)).cwiseAbs().maxCoeff(), 1e-13);
  const double h = 1e-6;
  for (int v = 0; v < p.num_vertices(); ++v) {
    Eigen::VectorXd up = u, um = u;
    up[v] += h;
    um[v] -= h;
    const double fd = (cetm_energy(p, up) - cetm_energy(p, um)) / (2 * h);
    EXPECT_NEAR(g[v], fd, 1e-6) << "vertex " << v;
  }
}

TEST(CetmEnergy, HessianMatchesFiniteDifferencesOfTheGradient) {
  const CetmProblem p = small_problem(5);
  const Eigen::VectorXd u = random_vector(p.num_vertices(), 0.3, 13);
  const Eigen::MatrixXd H = Eigen::MatrixXd(cetm_hessian(p, u));
  const double h = 1e-6;
  double worst = 0;
  for (int v = 0; v < p.num_vertices(); ++v) {
    Eigen::VectorXd up = u, um = u;
    up[v] += h;
    um[v] -= h;
    const Eigen::VectorXd fd = (cetm_gradient(p, up) - cetm_gradient(p, um)) / (2 * h);
    worst = std::max(worst, (H.col(v) - fd).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-7);
  // Symmetric, constants in the kernel, positive semidefinite (convex energy).
  EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((H * Eigen::VectorXd::Ones(p.num_vertices())).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(H);
  EXPECT_GT(es.eigenvalues().minCoeff(), -1e-12);
  EXPECT_GT(es.eigenvalues()[1], 1e-6);  // only the constants: the mesh is connected
}

TEST(CetmEnergy, ExtensionBeyondTheTriangleInequalityKeepsTheGradient) {
  const CetmProblem p = small_problem(7);
  const Eigen::VectorXd u = random_vector(p.num_vertices(), 2.5, 17);
  const CetmAngles a = cetm_angles(p, u);
  ASSERT_FALSE(a.violated.empty());
  for (int f : a.violated) {
    EXPECT_NEAR(a.angle.row(f).sum(), kPi, 1e-15);
    EXPECT_EQ(a.angle.row(f).maxCoeff(), kPi);
  }
  // E stays C1 where triangles degenerate: the gradient still matches the energy's differences.
  const Eigen::VectorXd g = cetm_gradient(p, u);
  const double h = 1e-7;
  for (int v = 0; v < p.num_vertices(); ++v) {
    Eigen::VectorXd up = u, um = u;
    up[v] += h;
    um[v] -= h;
    EXPECT_NEAR(g[v], (cetm_energy(p, up) - cetm_energy(p, um)) / (2 * h), 1e-5) << "vertex " << v;
  }
}

TEST(CetmEnergy, ScalingIsInTheKernel) {
  const CetmProblem p = small_problem(9);
  const Eigen::VectorXd u = random_vector(p.num_vertices(), 0.3, 19);
  const Eigen::VectorXd shifted = (u.array() + 0.8).matrix();
  EXPECT_LT((cetm_gradient(p, u) - cetm_gradient(p, shifted)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(CetmEnergy, BadInputIsTyped) {
  TriMesh m = make_bumpy_blob(1, 0.3, 1);
  EXPECT_THROW(cetm_problem(m, Eigen::VectorXd::Zero(3)), InputError);
  Eigen::VectorXd t = Eigen::VectorXd::Constant(m.num_vertices(), 2 * kPi);
  t[4] = std::nan("");
  EXPECT_THROW(cetm_problem(m, t), InputError);
  m.V.row(m.F(0, 1)) = m.V.row(m.F(0, 0));
  try {
    cetm_problem(m, Eigen::VectorXd::Constant(m.num_vertices(), 2 * kPi));
    FAIL() << "a zero-length edge was accepted";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("length 0"), std::string::npos) << e.what();
  }
}
