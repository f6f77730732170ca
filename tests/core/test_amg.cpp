// The AMG-preconditioned CG: converges to its target, agrees with a direct solve, is a symmetric
// positive preconditioner, coarsens across in-sheet couplings only, and reports bad input.
#include <gtest/gtest.h>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <complex>
#include <random>
#include "orbifold/core/amg.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/mesh.h"
#ifdef _OPENMP
#include <omp.h>
#endif

using namespace orb;
using Cplx = std::complex<double>;

namespace {

/// Weighted graph Laplacian of a noisy icosphere (random positive edge weights) with vertex 0
/// removed (a Dirichlet pin): SPD, (V-1) by (V-1).
Eigen::SparseMatrix<double> pinned_laplacian(int subdivisions, unsigned seed) {
  const TriMesh m = make_icosphere(subdivisions, 0.2, seed);
  const EdgeTopology topo(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> wdist(0.2, 5.0);
  const int n = m.num_vertices() - 1;
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diag(m.num_vertices(), 0.0);
  for (const auto& e : topo.edge_v) {
    const double w = wdist(rng);
    diag[e[0]] += w;
    diag[e[1]] += w;
    if (e[0] > 0 && e[1] > 0) {
      t.emplace_back(e[0] - 1, e[1] - 1, -w);
      t.emplace_back(e[1] - 1, e[0] - 1, -w);
    }
  }
  for (int v = 1; v < m.num_vertices(); ++v) t.emplace_back(v - 1, v - 1, diag[v]);
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(t.begin(), t.end());
  return L;
}

/// H = D^* L D for the given diagonal D (phase: one entry per row of L).
Eigen::SparseMatrix<Cplx> rotated_by(const Eigen::SparseMatrix<double>& L, const std::vector<Cplx>& phase) {
  const int n = static_cast<int>(L.rows());
  Eigen::SparseMatrix<Cplx> H = L.cast<Cplx>();
  for (int c = 0; c < n; ++c)
    for (Eigen::SparseMatrix<Cplx>::InnerIterator it(H, c); it; ++it)
      it.valueRef() = std::conj(phase[it.row()]) * it.value() * phase[c];
  return H;
}

/// rotated_by with D a diagonal of quarter turns (1, i, -1, -i) constant on large patches: the
/// shape of a 442 system, whose seam entries carry a rotation.
Eigen::SparseMatrix<Cplx> rotated(const Eigen::SparseMatrix<double>& L, std::vector<Cplx>& phase) {
  const int n = static_cast<int>(L.rows());
  phase.resize(n);
  const Cplx quarter[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (int i = 0; i < n; ++i) phase[i] = quarter[(i / 97) % 4];
  return rotated_by(L, phase);
}

/// Quarter turns constant on the four longitude wedges of the unit sphere around the z axis
/// (seams along four meridians, as a 442 cut's few seams), for pinned_laplacian(subdivisions,
/// seed)'s unknowns (vertex v is unknown v - 1).
std::vector<Cplx> wedge_phases(int subdivisions, unsigned seed) {
  const TriMesh m = make_icosphere(subdivisions, 0.2, seed);
  const Cplx quarter[4] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  std::vector<Cplx> phase(m.num_vertices() - 1);
  for (int v = 1; v < m.num_vertices(); ++v) {
    const double a = std::atan2(m.V(v, 1), m.V(v, 0)) + M_PI;  // [0, 2 pi]
    phase[v - 1] = quarter[std::min(3, static_cast<int>(a / (M_PI / 2)))];
  }
  return phase;
}

Eigen::VectorXcd random_complex(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> nd;
  Eigen::VectorXcd v(n);
  for (int i = 0; i < n; ++i) v[i] = {nd(rng), nd(rng)};
  return v;
}

AmgOptions small_coarse() {
  AmgOptions o;
  o.coarse_size = 40;  // several levels even on test-sized matrices
  return o;
}

TEST(Amg, RealLaplacianMatchesDirectSolveAndUsesSeveralLevels) {
  const auto L = pinned_laplacian(5, 3);  // 10241 unknowns
  AmgSolver<double> amg(small_coarse());
  amg.setup(L);
  EXPECT_GE(amg.levels(), 3);
  const auto sizes = amg.level_sizes();
  for (size_t i = 1; i < sizes.size(); ++i) EXPECT_LT(sizes[i], sizes[i - 1] / 3) << "level " << i;
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  Eigen::MatrixXd B(L.rows(), 2);
  for (int i = 0; i < B.size(); ++i) B.data()[i] = nd(rng);
  Eigen::MatrixXd X;
  CgOptions cg;
  cg.tolerance = 1e-12;
  const CgReport r = amg.solve(B, X, cg);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.relative_residual, 1e-11);
  // A multigrid preconditioner needs few iterations; plain CG would need hundreds here.
  EXPECT_LE(r.iterations, 60);
  const Eigen::MatrixXd Xd = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>(L).solve(B);
  EXPECT_LT((X - Xd).norm() / Xd.norm(), 1e-9);
  // The reported residual is the true one.
  EXPECT_NEAR((B.col(0) - L * X.col(0)).norm() / B.col(0).norm(), r.relative_residual, 1e-11);
}

TEST(Amg, ComplexRotatedSystemMatchesTheGaugedRealSolve) {
  const auto L = pinned_laplacian(4, 5);
  std::vector<Cplx> phase;
  const auto H = rotated(L, phase);
  AmgSolver<Cplx> amg(small_coarse());
  amg.setup(H);
  EXPECT_GE(amg.levels(), 2);
  const int n = static_cast<int>(H.rows());
  const Eigen::VectorXcd b = random_complex(n, 9);
  Eigen::MatrixXcd X;
  const CgReport r = amg.solve(b, X, CgOptions{});
  ASSERT_TRUE(r.converged) << r.relative_residual;
  EXPECT_LE(r.iterations, 60);
  // H x = b  <=>  L (D x) = D b.
  Eigen::VectorXcd Db(n);
  for (int i = 0; i < n; ++i) Db[i] = phase[i] * b[i];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(L);
  const Eigen::VectorXd yr = direct.solve(Db.real()), yi = direct.solve(Db.imag());
  double err = 0, ref = 0;
  for (int i = 0; i < n; ++i) {
    const Cplx x = std::conj(phase[i]) * Cplx(yr[i], yi[i]);
    err += std::norm(x - X(i, 0));
    ref += std::norm(x);
  }
  EXPECT_LT(std::sqrt(err / ref), 1e-9);
}

TEST(Amg, VCycleIsSymmetricAndPositive) {
  const auto L = pinned_laplacian(4, 11);
  std::vector<Cplx> phase;
  const auto H = rotated(L, phase);
  AmgSolver<Cplx> amg(small_coarse());
  amg.setup(H);
  const int n = static_cast<int>(H.rows());
  for (unsigned trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXcd r1 = random_complex(n, 2 + 2 * trial), r2 = random_complex(n, 3 + 2 * trial);
    Eigen::VectorXcd z1, z2;
    amg.apply(r1, z1);
    amg.apply(r2, z2);
    const Cplx a = r2.dot(z1), b = z2.dot(r1);  // <r2, M r1> and <M r2, r1>
    EXPECT_LT(std::abs(a - b), 1e-10 * std::abs(a));
    EXPECT_GT(r1.dot(z1).real(), 0.0);
    EXPECT_LT(std::abs(r1.dot(z1).imag()), 1e-10 * r1.dot(z1).real());
  }
}

TEST(Amg, RotatedCouplingsNeverJoinAnAggregate) {
  // Every off-diagonal entry rotated by a half turn is positive: nothing is in-sheet, so nothing
  // coarsens; the solver still converges (the coarsest level is the whole matrix).
  auto L = pinned_laplacian(2, 1);  // 161 unknowns
  Eigen::SparseMatrix<double> P = L;
  for (int c = 0; c < P.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(P, c); it; ++it)
      if (it.row() != c) it.valueRef() = -it.value();
  AmgSolver<double> amg(small_coarse());
  amg.setup(P);
  EXPECT_EQ(amg.levels(), 1);
  AmgSolver<double> plain(small_coarse());
  plain.setup(L);
  EXPECT_GE(plain.levels(), 2);
  Eigen::MatrixXd X;
  EXPECT_TRUE(amg.solve(Eigen::MatrixXd::Ones(P.rows(), 1), X, CgOptions{}).converged);
}

TEST(Amg, StalledCoarseningAboveTheDenseLimitStillConverges) {
  // A large matrix with no in-sheet couplings at all: the coarsest level is smoothed, not factored.
  auto L = pinned_laplacian(5, 2);
  for (int c = 0; c < L.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, c); it; ++it)
      if (it.row() != c) it.valueRef() = -0.1 * it.value();
  AmgSolver<double> amg;
  amg.setup(L);
  EXPECT_NE(amg.description().find("stalled"), std::string::npos) << amg.description();
  Eigen::MatrixXd X;
  const CgReport r = amg.solve(Eigen::MatrixXd::Ones(L.rows(), 1), X, CgOptions{});
  EXPECT_TRUE(r.converged) << r.relative_residual;
}

TEST(Amg, BadInputIsReported) {
  Eigen::SparseMatrix<double> A(3, 3);
  A.insert(0, 0) = 1;
  A.insert(1, 1) = -2;
  A.insert(2, 2) = 1;
  AmgSolver<double> amg;
  try {
    amg.setup(A);
    ADD_FAILURE() << "no error";
  } catch (const SolverError& e) {
    EXPECT_NE(std::string(e.what()).find("not positive"), std::string::npos) << e.what();
  }
  A.coeffRef(1, 1) = std::nan("");
  EXPECT_THROW(amg.setup(A), SolverError);
  EXPECT_THROW(amg.setup(Eigen::SparseMatrix<double>(3, 4)), InputError);
  AmgOptions bad;
  bad.strength = 1.5;
  std::string why;
  EXPECT_FALSE(bad.valid(&why));
  EXPECT_NE(why.find("strength"), std::string::npos);
  EXPECT_THROW(AmgSolver<double>{bad}, InputError);
  for (auto f : {+[](AmgOptions& o) { o.coarse_size = 0; }, +[](AmgOptions& o) { o.sweeps = 0; },
                 +[](AmgOptions& o) { o.jacobi_omega = 2; }, +[](AmgOptions& o) { o.max_levels = 0; }}) {
    AmgOptions o;
    f(o);
    EXPECT_FALSE(o.valid());
  }
  EXPECT_TRUE(AmgOptions{}.valid());
}

TEST(Amg, NonConvergenceIsReportedNotHidden) {
  const auto L = pinned_laplacian(4, 4);
  AmgSolver<double> amg(small_coarse());
  amg.setup(L);
  Eigen::MatrixXd X;
  CgOptions cg;
  cg.max_iterations = 2;
  cg.tolerance = 1e-14;
  const CgReport r = amg.solve(Eigen::MatrixXd::Ones(L.rows(), 1), X, cg);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_GT(r.relative_residual, 1e-14);
}

}  // namespace

TEST(Amg, FineMatrixGivesBackTheMatrixOfSetupExactly) {
  // Real and complex (with rotated seam-like couplings): fine_matrix() is what setup() was given,
  // entry by entry (the caller may then drop its own copy; the auto solver's fall-back uses it).
  const auto L = pinned_laplacian(3, 2);
  std::vector<Cplx> phase;
  const auto H = rotated(L, phase);
  AmgSolver<Cplx> z(small_coarse());
  EXPECT_EQ(z.fine_matrix().rows(), 0);  // nothing before setup
  z.setup(H);
  const Eigen::SparseMatrix<Cplx> Hz = z.fine_matrix();
  ASSERT_EQ(Hz.rows(), H.rows());
  EXPECT_EQ(Hz.nonZeros(), H.nonZeros());
  EXPECT_EQ((Hz - H).norm(), 0.0);
  AmgSolver<double> r(small_coarse());
  r.setup(L);
  EXPECT_EQ((r.fine_matrix() - L).norm(), 0.0);
  EXPECT_EQ(r.fine_matrix().nonZeros(), L.nonZeros());
}

TEST(Amg, MovedAndRealSetupsBuildTheSameHierarchyAndFreeTheInput) {
  // 41K unknowns: above the size from which the setup's row chunks run on several threads.
  const auto L = pinned_laplacian(6, 5);
  std::vector<Cplx> phase;
  const auto H = rotated(L, phase);
  const int n = static_cast<int>(L.rows());
  Eigen::MatrixXcd B(n, 1);
  B.col(0) = random_complex(n, 1);
  CgOptions cg;
  cg.tolerance = 1e-8;  // equal bits are asked of the solves, not a tight residual
  auto solve = [&](const AmgSolver<Cplx>& a) {
    Eigen::MatrixXcd X;
    EXPECT_TRUE(a.solve(B, X, cg).converged);
    return X;
  };
  // setup(H) and setup(std::move(H)): the same hierarchy, bit for bit; the moved matrix is freed.
  AmgSolver<Cplx> kept(small_coarse()), moved(small_coarse());
  kept.setup(H);
  Eigen::SparseMatrix<Cplx> Hm = H;
  moved.setup(std::move(Hm));
  EXPECT_EQ(Hm.rows(), 0);
  EXPECT_EQ(Hm.nonZeros(), 0);
  EXPECT_EQ(kept.description(), moved.description());
  EXPECT_GE(kept.levels(), 3);
  const Eigen::MatrixXcd Xk = solve(kept);
  EXPECT_EQ((Xk - solve(moved)).norm(), 0.0);
  EXPECT_LT((H * Xk - B).norm(), 1e-7 * B.norm());
  // setup_real(L) is setup(L.cast<complex>()) without the complex copy.
  AmgSolver<Cplx> cast(small_coarse()), real(small_coarse()), real_moved(small_coarse());
  cast.setup(Eigen::SparseMatrix<Cplx>(L.cast<Cplx>()));
  real.setup_real(L);
  Eigen::SparseMatrix<double> Lm = L;
  real_moved.setup_real(std::move(Lm));
  EXPECT_EQ(Lm.nonZeros(), 0);
  EXPECT_EQ(cast.description(), real.description());
  const Eigen::MatrixXcd Xc = solve(cast);
  EXPECT_EQ((Xc - solve(real)).norm(), 0.0);
  EXPECT_EQ((Xc - solve(real_moved)).norm(), 0.0);
  EXPECT_LT((L.cast<Cplx>() * Xc - B).norm(), 1e-7 * B.norm());
  EXPECT_EQ((real.fine_matrix() - L.cast<Cplx>()).norm(), 0.0);
}

TEST(Amg, RowBlocksOfLargeLevelsSolveToTheToleranceAndKeepTheCycleSymmetric) {
  // 41K unknowns, above the size from which a level's smoother sweeps row blocks side by side
  // (one pass for the forward sweep and its residual, interface rows added after it). Rotated
  // seam-like couplings put imaginary entries into the blocks and across their borders.
  const auto L = pinned_laplacian(6, 8);
  const std::vector<Cplx> phase = wedge_phases(6, 8);
  const auto H = rotated_by(L, phase);
  const int n = static_cast<int>(H.rows());
  const Eigen::VectorXcd b = random_complex(n, 4);
  Eigen::VectorXcd Db(n);
  for (int i = 0; i < n; ++i) Db[i] = phase[i] * b[i];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct(L);
  const Eigen::VectorXd yr = direct.solve(Db.real()), yi = direct.solve(Db.imag());
  for (int blocks : {1, 2, 3, 5}) {
    AmgOptions o;
    o.smoother_blocks = blocks;
    AmgSolver<Cplx> amg(o);
    amg.setup(H);
    Eigen::MatrixXcd X;
    const CgReport r = amg.solve(b, X, CgOptions{});
    ASSERT_TRUE(r.converged) << blocks << " blocks: " << r.relative_residual;
    EXPECT_LE(r.iterations, 40) << blocks << " blocks";
    EXPECT_LE((b - H * X.col(0)).norm(), 1e-11 * b.norm()) << blocks << " blocks";
    double err = 0, ref = 0;  // H x = b  <=>  L (D x) = D b
    for (int i = 0; i < n; ++i) {
      const Cplx x = std::conj(phase[i]) * Cplx(yr[i], yi[i]);
      err += std::norm(x - X(i, 0));
      ref += std::norm(x);
    }
    EXPECT_LT(std::sqrt(err / ref), 1e-9) << blocks << " blocks";
    const Eigen::VectorXcd r1 = random_complex(n, 20 + blocks), r2 = random_complex(n, 40 + blocks);
    Eigen::VectorXcd z1, z2;
    amg.apply(r1, z1);
    amg.apply(r2, z2);
    const Cplx a = r2.dot(z1), c = z2.dot(r1);
    EXPECT_LT(std::abs(a - c), 1e-10 * std::abs(a)) << blocks << " blocks";
    EXPECT_GT(r1.dot(z1).real(), 0.0);
  }
  // The real form through the same kernels.
  AmgSolver<double> real;
  real.setup(L);
  Eigen::MatrixXd X;
  const CgReport r = real.solve(Db.real(), X, CgOptions{});
  ASSERT_TRUE(r.converged);
  EXPECT_LT((X.col(0) - yr).norm(), 1e-9 * yr.norm());
}

#ifdef _OPENMP
TEST(Amg, SolutionDoesNotDependOnTheThreadCount) {
  // The row blocks and the CG's sums are fixed pieces: one thread or two give the same bits.
  const auto L = pinned_laplacian(6, 9);
  const auto H = rotated_by(L, wedge_phases(6, 9));
  const Eigen::MatrixXcd B = random_complex(static_cast<int>(H.rows()), 6);
  const int threads = omp_get_max_threads();
  auto run = [&](int t) {
    omp_set_num_threads(t);
    AmgSolver<Cplx> amg;
    amg.setup(H);
    Eigen::MatrixXcd X;
    const CgReport r = amg.solve(B, X, CgOptions{});
    EXPECT_TRUE(r.converged);
    return std::make_pair(X, r.iterations);
  };
  const auto one = run(1), two = run(2);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.second, two.second);
  EXPECT_EQ((one.first - two.first).norm(), 0.0);
}
#endif
