#include "orbifold/core/amg.h"
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include "orbifold/core/errors.h"

namespace orb {

bool AmgOptions::valid(std::string* why) const {
  auto fail = [&](const char* m) { if (why) *why = m; return false; };
  if (!(strength >= 0 && strength < 1)) return fail("amg strength must be in [0, 1)");
  if (coarse_size < 1 || coarse_size > 20000) return fail("amg coarse_size must be in [1, 20000]");
  if (max_levels < 1) return fail("amg max_levels must be >= 1");
  if (!(jacobi_omega >= 0 && jacobi_omega < 2)) return fail("amg jacobi_omega must be in [0, 2)");
  if (sweeps < 1 || sweeps > 10) return fail("amg sweeps must be in [1, 10]");
  return true;
}

namespace {

inline double re(double a) { return a; }
inline double re(std::complex<double> a) { return a.real(); }
inline double conj_(double a) { return a; }
inline std::complex<double> conj_(std::complex<double> a) { return std::conj(a); }
/// A coupling inside one sheet: a negative real number (no seam rotation in it).
inline bool negative_real(double a) { return a < 0; }
inline bool negative_real(std::complex<double> a) {
  return a.real() < 0 && std::abs(a.imag()) <= 1e-9 * -a.real();
}
inline double mag2(double a) { return a * a; }
inline double mag2(std::complex<double> a) { return std::norm(a); }

/// Row-major sparse matrix, the layout every kernel below walks.
template <class S>
struct Csr {
  int rows = 0, cols = 0;
  std::vector<int> ptr, col;
  std::vector<S> val;
  long nnz() const { return static_cast<long>(col.size()); }
  double bytes() const { return static_cast<double>(ptr.size()) * sizeof(int) + col.size() * (sizeof(int) + sizeof(S)); }
};

template <class S>
Csr<S> from_eigen(Eigen::SparseMatrix<S, Eigen::RowMajor, int> M) {
  M.makeCompressed();
  Csr<S> c;
  c.rows = static_cast<int>(M.rows());
  c.cols = static_cast<int>(M.cols());
  c.ptr.assign(M.outerIndexPtr(), M.outerIndexPtr() + c.rows + 1);
  c.col.assign(M.innerIndexPtr(), M.innerIndexPtr() + M.nonZeros());
  c.val.assign(M.valuePtr(), M.valuePtr() + M.nonZeros());
  return c;
}

template <class S>
Eigen::SparseMatrix<S, Eigen::RowMajor, int> to_eigen(const Csr<S>& c) {
  Eigen::SparseMatrix<S, Eigen::RowMajor, int> M(c.rows, c.cols);
  M.resizeNonZeros(c.nnz());
  std::copy(c.ptr.begin(), c.ptr.end(), M.outerIndexPtr());
  std::copy(c.col.begin(), c.col.end(), M.innerIndexPtr());
  std::copy(c.val.begin(), c.val.end(), M.valuePtr());
  return M;
}

/// y = M x (or y += M x).
template <class S, class T>
void spmv(const Csr<S>& M, const T* x, T* y, bool add) {
  const int* p = M.ptr.data();
  const int* c = M.col.data();
  const S* v = M.val.data();
  for (int i = 0; i < M.rows; ++i) {
    T s = add ? y[i] : T(0);
    for (int k = p[i]; k < p[i + 1]; ++k) s += v[k] * x[c[k]];
    y[i] = s;
  }
}

}  // namespace

template <class T>
struct AmgSolver<T>::Impl {
  AmgOptions opt;
  struct Level {
    Csr<T> A;
    std::vector<double> dinv;  // 1 / a_ii
    Csr<double> P, R;          // prolongator (n by nc) and its transpose
    mutable std::vector<T> x, b, r;
  };
  std::vector<Level> levels;
  Block coarse_dense;
  Eigen::LLT<Block> coarse;
  int coarse_sweeps = 0;  // > 0: the coarsest level is smoothed, not solved
  static constexpr int kDenseLimit = 3000;
  long fine_nnz = 0;

  void gauss_seidel(const Level& L, const T* b, T* x, bool forward, bool zero_start) const {
    const int n = L.A.rows;
    const int* p = L.A.ptr.data();
    const int* c = L.A.col.data();
    const T* v = L.A.val.data();
    const double* dinv = L.dinv.data();
    auto row = [&](int i) {
      T s = b[i];
      for (int k = p[i]; k < p[i + 1]; ++k) {
        const int j = c[k];
        if (j != i) s -= v[k] * x[j];
      }
      x[i] = s * dinv[i];
    };
    if (zero_start) std::fill(x, x + n, T(0));
    if (forward) for (int i = 0; i < n; ++i) row(i);
    else for (int i = n - 1; i >= 0; --i) row(i);
  }

  void vcycle(size_t l, const T* b, T* x) const {
    const Level& L = levels[l];
    const int n = L.A.rows;
    if (l + 1 == levels.size() && coarse_sweeps > 0) {
      for (int s = 0; s < coarse_sweeps; ++s) {
        gauss_seidel(L, b, x, true, s == 0);
        gauss_seidel(L, b, x, false, false);
      }
      return;
    }
    if (l + 1 == levels.size()) {
      Eigen::Map<const Vec> bb(b, n);
      Eigen::Map<Vec> xx(x, n);
      xx = coarse.solve(bb);
      return;
    }
    for (int s = 0; s < opt.sweeps; ++s) gauss_seidel(L, b, x, true, s == 0);
    // r = b - A x; coarse rhs = R r
    T* r = L.r.data();
    spmv(L.A, x, r, false);
    for (int i = 0; i < n; ++i) r[i] = b[i] - r[i];
    const Level& C = levels[l + 1];
    spmv(L.R, r, C.b.data(), false);
    vcycle(l + 1, C.b.data(), C.x.data());
    spmv(L.P, C.x.data(), x, true);
    for (int s = 0; s < opt.sweeps; ++s) gauss_seidel(L, b, x, false, false);
  }

  /// Aggregates of the strong-coupling graph (three passes: seeds with all-free neighbourhoods,
  /// then attach to the strongest aggregated neighbour, then leftovers group among themselves).
  /// Returns the number of aggregates; agg[i] is i's aggregate.
  int aggregate(const Csr<T>& A, const std::vector<double>& d, double strength, std::vector<int>& sptr,
                std::vector<int>& scol, std::vector<double>& sval, std::vector<int>& agg) const {
    const int n = A.rows;
    const double th2 = strength * strength;
    sptr.assign(n + 1, 0);
    scol.clear();
    sval.clear();
    scol.reserve(A.nnz());
    sval.reserve(A.nnz());
    for (int i = 0; i < n; ++i) {
      for (int k = A.ptr[i]; k < A.ptr[i + 1]; ++k) {
        const int j = A.col[k];
        if (j == i) continue;
        const T a = A.val[k];
        if (negative_real(a) && mag2(a) >= th2 * d[i] * d[j]) {
          scol.push_back(j);
          sval.push_back(-re(a));
        }
      }
      sptr[i + 1] = static_cast<int>(scol.size());
    }
    agg.assign(n, -1);
    int na = 0;
    for (int i = 0; i < n; ++i) {
      if (agg[i] >= 0 || sptr[i] == sptr[i + 1]) continue;
      bool free = true;
      for (int k = sptr[i]; k < sptr[i + 1] && free; ++k) free = agg[scol[k]] < 0;
      if (!free) continue;
      agg[i] = na;
      for (int k = sptr[i]; k < sptr[i + 1]; ++k) agg[scol[k]] = na;
      ++na;
    }
    std::vector<int> seeded = agg;
    for (int i = 0; i < n; ++i) {
      if (agg[i] >= 0) continue;
      double best = 0;
      int pick = -1;
      for (int k = sptr[i]; k < sptr[i + 1]; ++k)
        if (seeded[scol[k]] >= 0 && sval[k] > best) { best = sval[k]; pick = seeded[scol[k]]; }
      if (pick >= 0) agg[i] = pick;
    }
    for (int i = 0; i < n; ++i) {
      if (agg[i] >= 0) continue;
      agg[i] = na;
      for (int k = sptr[i]; k < sptr[i + 1]; ++k)
        if (agg[scol[k]] < 0) agg[scol[k]] = na;
      ++na;
    }
    return na;
  }

  /// Smoothed prolongator P = (I - w D_f^-1 A_f) P0, with A_f the strong couplings lumped so
  /// that its rows sum to zero (P keeps the constant vector on every aggregate).
  Csr<double> prolongator(int n, int na, const std::vector<int>& sptr, const std::vector<int>& scol,
                          const std::vector<double>& sval, const std::vector<int>& agg) const {
    Csr<double> P;
    P.rows = n;
    P.cols = na;
    P.ptr.assign(n + 1, 0);
    P.col.reserve(static_cast<size_t>(n) * 3);
    P.val.reserve(static_cast<size_t>(n) * 3);
    const double w = opt.jacobi_omega;
    for (int i = 0; i < n; ++i) {
      const size_t start = P.col.size();
      double s = 0;
      for (int k = sptr[i]; k < sptr[i + 1]; ++k) s += sval[k];
      auto add = [&](int c, double v) {
        for (size_t q = start; q < P.col.size(); ++q)
          if (P.col[q] == c) { P.val[q] += v; return; }
        P.col.push_back(c);
        P.val.push_back(v);
      };
      if (s <= 0 || w == 0) {
        add(agg[i], 1.0);
      } else {
        add(agg[i], 1.0 - w);
        for (int k = sptr[i]; k < sptr[i + 1]; ++k) add(agg[scol[k]], w * sval[k] / s);
      }
      // Sorted columns within the row.
      std::vector<std::pair<int, double>> row;
      for (size_t q = start; q < P.col.size(); ++q) if (P.val[q] != 0) row.emplace_back(P.col[q], P.val[q]);
      std::sort(row.begin(), row.end());
      P.col.resize(start);
      P.val.resize(start);
      for (auto& e : row) { P.col.push_back(e.first); P.val.push_back(e.second); }
      P.ptr[i + 1] = static_cast<int>(P.col.size());
    }
    return P;
  }
};

template <class T>
AmgSolver<T>::AmgSolver(AmgOptions opt) : impl_(new Impl) {
  std::string why;
  if (!opt.valid(&why)) throw InputError(why);
  impl_->opt = opt;
}
template <class T> AmgSolver<T>::~AmgSolver() = default;
template <class T> AmgSolver<T>::AmgSolver(AmgSolver&&) noexcept = default;
template <class T> AmgSolver<T>& AmgSolver<T>::operator=(AmgSolver&&) noexcept = default;

template <class T>
void AmgSolver<T>::setup(const Mat& A) {
  Impl& s = *impl_;
  if (A.rows() != A.cols()) throw InputError("amg: the matrix must be square");
  s.levels.clear();
  const int n0 = static_cast<int>(A.rows());
  // Column-major storage of a Hermitian A read as rows is conj(A): copy and conjugate.
  typename Impl::Level L0;
  {
    Csr<T>& c = L0.A;
    c.rows = c.cols = n0;
    c.ptr.resize(n0 + 1);
    c.ptr[0] = 0;
    for (int j = 0; j < n0; ++j) c.ptr[j + 1] = c.ptr[j] + (A.isCompressed() ? A.outerIndexPtr()[j + 1] - A.outerIndexPtr()[j] : A.innerNonZeroPtr()[j]);
    c.col.resize(c.ptr.back());
    c.val.resize(c.ptr.back());
    for (int j = 0, k = 0; j < n0; ++j)
      for (typename Mat::InnerIterator it(A, j); it; ++it, ++k) {
        c.col[k] = static_cast<int>(it.row());
        c.val[k] = conj_(it.value());
      }
  }
  s.levels.push_back(std::move(L0));
  s.fine_nnz = s.levels[0].A.nnz();
  bool stalled = false;
  while (true) {
    typename Impl::Level& L = s.levels.back();
    const int n = L.A.rows;
    std::vector<double> d(n, 0.0);
    for (int i = 0; i < n; ++i)
      for (int k = L.A.ptr[i]; k < L.A.ptr[i + 1]; ++k)
        if (L.A.col[k] == i) d[i] = re(L.A.val[k]);
    L.dinv.resize(n);
    for (int i = 0; i < n; ++i) {
      if (!(d[i] > 0) || !std::isfinite(d[i]))
        throw SolverError("amg: diagonal entry " + std::to_string(i) + " of the level-" + std::to_string(s.levels.size() - 1) +
                          " matrix is not positive (" + std::to_string(d[i]) + "): the system is not positive definite");
      L.dinv[i] = 1.0 / d[i];
    }
    L.x.assign(n, T(0));
    L.b.assign(n, T(0));
    L.r.assign(n, T(0));
    if (stalled || n <= s.opt.coarse_size || static_cast<int>(s.levels.size()) >= s.opt.max_levels) break;
    std::vector<int> sptr, scol, agg;
    std::vector<double> sval;
    int na = s.aggregate(L.A, d, s.opt.strength, sptr, scol, sval, agg);
    // Too few strong couplings at this threshold (weights of very different sizes): every
    // in-sheet coupling counts.
    if (na > 0.9 * n && s.opt.strength > 0) na = s.aggregate(L.A, d, 0.0, sptr, scol, sval, agg);
    if (na >= n || na == 0) break;  // nothing to coarsen (no in-sheet couplings)
    L.P = s.prolongator(n, na, sptr, scol, sval, agg);
    // Galerkin coarse operator R A P with R = P^T (P real, so P^T = P^H).
    using RM = Eigen::SparseMatrix<T, Eigen::RowMajor, int>;
    using RD = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
    const RD Pd = to_eigen(L.P);
    RD Rd = Pd.transpose();
    L.R = from_eigen(Rd);
    const RM Pt = Pd.template cast<T>();
    const RM Rt = Rd.template cast<T>();
    const RM AP = to_eigen(L.A) * Pt;
    RM Ac = Rt * AP;
    Ac.makeCompressed();
    typename Impl::Level C;
    C.A = from_eigen(Ac);
    stalled = na > 0.9 * n;  // little gained: this coarse level is the last
    s.levels.push_back(std::move(C));
  }
  // Dense Cholesky of the coarsest level; if coarsening stalled above kDenseLimit unknowns, the
  // coarsest level gets symmetric Gauss-Seidel sweeps instead (still a symmetric preconditioner).
  const typename Impl::Level& Lc = s.levels.back();
  const int nc = Lc.A.rows;
  s.coarse_sweeps = 0;
  if (nc > Impl::kDenseLimit) {
    s.coarse_sweeps = 4;
    return;
  }
  s.coarse_dense = Block::Zero(nc, nc);
  for (int i = 0; i < nc; ++i)
    for (int k = Lc.A.ptr[i]; k < Lc.A.ptr[i + 1]; ++k) s.coarse_dense(i, Lc.A.col[k]) = Lc.A.val[k];
  s.coarse.compute(s.coarse_dense);
  if (s.coarse.info() != Eigen::Success)
    throw SolverError("amg: the coarsest " + std::to_string(nc) + "x" + std::to_string(nc) +
                      " matrix is not positive definite");
  s.coarse_dense = Block();
}

template <class T>
void AmgSolver<T>::apply(const Vec& r, Vec& z) const {
  const Impl& s = *impl_;
  ORB_ASSERT(!s.levels.empty(), "amg: setup() first");
  ORB_ASSERT(r.size() == s.levels[0].A.rows, "amg: vector size");
  z.resize(r.size());
  s.vcycle(0, r.data(), z.data());
}

template <class T>
CgReport AmgSolver<T>::solve(const Block& B, Block& X, const CgOptions& cg, const Block* X0) const {
  const Impl& s = *impl_;
  ORB_ASSERT(!s.levels.empty(), "amg: setup() first");
  const Csr<T>& A = s.levels[0].A;
  const int n = A.rows;
  ORB_ASSERT(B.rows() == n, "amg: right-hand side size");
  X.resize(n, B.cols());
  CgReport worst;
  worst.converged = true;
  Vec r(n), z(n), p(n), q(n);
  for (int col = 0; col < B.cols(); ++col) {
    Eigen::Map<const Vec> b(B.col(col).data(), n);
    Vec x = X0 ? Vec(X0->col(col)) : Vec::Zero(n);
    const double bnorm = b.norm();
    CgReport rep;
    if (bnorm == 0) {
      x.setZero();
      rep.converged = true;
    } else {
      spmv(A, x.data(), q.data(), false);
      r = b - q;
      const double target = cg.tolerance * bnorm;
      double rnorm = r.norm();
      int it = 0;
      if (rnorm > target) {
        apply(r, z);
        p = z;
        double rz = re(r.dot(z));
        for (; it < cg.max_iterations; ++it) {
          spmv(A, p.data(), q.data(), false);
          const double pq = re(p.dot(q));
          if (!(pq > 0)) break;  // breakdown: not positive definite (or exactly converged)
          const double alpha = rz / pq;
          x += alpha * p;
          r -= alpha * q;
          rnorm = r.norm();
          if (rnorm <= target) { ++it; break; }
          apply(r, z);
          const double rz2 = re(r.dot(z));
          p = z + (rz2 / rz) * p;
          rz = rz2;
        }
      }
      spmv(A, x.data(), q.data(), false);
      rep.iterations = it;
      rep.relative_residual = (b - q).norm() / bnorm;
      // The recurrence can drift below the true residual; allow the true one a factor of 10.
      rep.converged = std::isfinite(rep.relative_residual) && rep.relative_residual <= 10 * cg.tolerance;
    }
    X.col(col) = x;
    worst.iterations = std::max(worst.iterations, rep.iterations);
    worst.relative_residual = std::max(worst.relative_residual, rep.relative_residual);
    worst.converged = worst.converged && rep.converged;
  }
  return worst;
}

template <class T> int AmgSolver<T>::levels() const { return static_cast<int>(impl_->levels.size()); }
template <class T> std::vector<int> AmgSolver<T>::level_sizes() const {
  std::vector<int> v;
  for (const auto& L : impl_->levels) v.push_back(L.A.rows);
  return v;
}
template <class T> double AmgSolver<T>::operator_complexity() const {
  double total = 0;
  for (const auto& L : impl_->levels) total += static_cast<double>(L.A.nnz());
  return impl_->fine_nnz ? total / static_cast<double>(impl_->fine_nnz) : 0;
}
template <class T> double AmgSolver<T>::bytes() const {
  double b = 0;
  for (const auto& L : impl_->levels)
    b += L.A.bytes() + L.P.bytes() + L.R.bytes() + L.dinv.size() * sizeof(double) + 3.0 * L.A.rows * sizeof(T);
  if (!impl_->levels.empty() && impl_->coarse_sweeps == 0) {
    const double nc = impl_->levels.back().A.rows;
    b += nc * nc * sizeof(T);
  }
  return b;
}
template <class T> std::string AmgSolver<T>::description() const {
  std::ostringstream s;
  s << "SA-AMG " << levels() << " levels (";
  const auto sz = level_sizes();
  for (size_t i = 0; i < sz.size(); ++i) s << (i ? "/" : "") << sz[i];
  s.precision(3);
  s << "), operator complexity " << operator_complexity();
  if (impl_->coarse_sweeps > 0) s << ", coarsening stalled (coarsest level smoothed)";
  return s.str();
}

template class AmgSolver<double>;
template class AmgSolver<std::complex<double>>;

}  // namespace orb
