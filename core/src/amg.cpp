#include "orbifold/core/amg.h"
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <sstream>
#include "orbifold/core/errors.h"
#include "orbifold/core/fork_safety.h"
#include "orbifold/core/progress.h"

namespace orb {

bool AmgOptions::valid(std::string* why) const {
  auto fail = [&](const char* m) { if (why) *why = m; return false; };
  if (!(strength >= 0 && strength < 1)) return fail("amg strength must be in [0, 1)");
  if (coarse_size < 1 || coarse_size > 20000) return fail("amg coarse_size must be in [1, 20000]");
  if (max_levels < 1) return fail("amg max_levels must be >= 1");
  if (!(jacobi_omega >= 0 && jacobi_omega < 2)) return fail("amg jacobi_omega must be in [0, 2)");
  if (sweeps < 1 || sweeps > 10) return fail("amg sweeps must be in [1, 10]");
  if (smoother_blocks < 1 || smoother_blocks > 256) return fail("amg smoother_blocks must be in [1, 256]");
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

/// A Hermitian matrix as a real part over the whole pattern and an imaginary part over the few
/// entries that have one (seam couplings carrying a rotation; none for real matrices): the
/// kernels stream R-sized values instead of complex ones. R = double for CG's products, float for
/// the V-cycle (arithmetic stays double): the smoother and the residual stream the matrix, and the
/// preconditioner is then an exact symmetric V-cycle of the rounded matrix, which is all CG needs.
template <class R>
struct SplitCsr {
  Csr<R> re;                 // full pattern
  Csr<R> im;                 // rows of all n, entries only where the imaginary part is nonzero
  std::vector<int> dpos;     // per row, position of the diagonal entry in re
  int rows() const { return re.rows; }
  long nnz() const { return re.nnz(); }
  double bytes() const { return re.bytes() + im.bytes() + dpos.size() * sizeof(int); }
};

inline double real_part(double a) { return a; }
inline double real_part(std::complex<double> a) { return a.real(); }
inline double imag_part(double) { return 0; }
inline double imag_part(std::complex<double> a) { return a.imag(); }
/// i v x (only reached for complex vectors: real matrices have no imaginary entries).
inline double times_i(double, double) { return 0; }
inline std::complex<double> times_i(double v, std::complex<double> x) { return {-v * x.imag(), v * x.real()}; }

template <class R, class S>
SplitCsr<R> split(const Csr<S>& M) {
  SplitCsr<R> o;
  o.re.rows = o.re.cols = o.im.rows = o.im.cols = M.rows;
  o.re.ptr = M.ptr;
  o.re.col = M.col;
  o.re.val.resize(M.val.size());
  o.im.ptr.assign(M.rows + 1, 0);
  o.dpos.assign(M.rows, -1);
  for (int i = 0; i < M.rows; ++i) {
    for (int k = M.ptr[i]; k < M.ptr[i + 1]; ++k) {
      o.re.val[k] = static_cast<R>(real_part(M.val[k]));
      if (M.col[k] == i) o.dpos[i] = k;
      const double im = imag_part(M.val[k]);
      if (im != 0) {
        o.im.col.push_back(M.col[k]);
        o.im.val.push_back(static_cast<R>(im));
      }
    }
    o.im.ptr[i + 1] = static_cast<int>(o.im.col.size());
  }
  return o;
}

/// Transpose of a CSR matrix (columns sorted in each row of the result).
Csr<double> transpose(const Csr<double>& M) {
  Csr<double> T;
  T.rows = M.cols;
  T.cols = M.rows;
  T.ptr.assign(T.rows + 1, 0);
  for (int c : M.col) ++T.ptr[c + 1];
  for (int i = 0; i < T.rows; ++i) T.ptr[i + 1] += T.ptr[i];
  T.col.resize(M.col.size());
  T.val.resize(M.col.size());
  std::vector<int> fill(T.ptr.begin(), T.ptr.end() - 1);
  for (int i = 0; i < M.rows; ++i)
    for (int k = M.ptr[i]; k < M.ptr[i + 1]; ++k) {
      const int q = fill[M.col[k]]++;
      T.col[q] = i;
      T.val[q] = M.val[k];
    }
  return T;
}

/// R A P for R = P^T, row by row with a dense accumulator over the coarse columns.
template <class S>
Csr<S> galerkin(const Csr<double>& R, const Csr<S>& A, const Csr<double>& P) {
  Csr<S> C;
  C.rows = C.cols = R.rows;
  C.ptr.assign(C.rows + 1, 0);
  C.col.reserve(static_cast<size_t>(R.rows) * 12);
  C.val.reserve(static_cast<size_t>(R.rows) * 12);
  std::vector<int> mark(P.cols, -1);
  std::vector<S> acc(P.cols, S(0));
  std::vector<int> cols;
  for (int I = 0; I < R.rows; ++I) {
    cols.clear();
    for (int kr = R.ptr[I]; kr < R.ptr[I + 1]; ++kr) {
      const int i = R.col[kr];
      const double ri = R.val[kr];
      for (int ka = A.ptr[i]; ka < A.ptr[i + 1]; ++ka) {
        const int j = A.col[ka];
        const S ra = ri * A.val[ka];
        for (int kp = P.ptr[j]; kp < P.ptr[j + 1]; ++kp) {
          const int J = P.col[kp];
          if (mark[J] != I) { mark[J] = I; acc[J] = S(0); cols.push_back(J); }
          acc[J] += ra * P.val[kp];
        }
      }
    }
    std::sort(cols.begin(), cols.end());
    for (int J : cols) { C.col.push_back(J); C.val.push_back(acc[J]); }
    C.ptr[I + 1] = static_cast<int>(C.col.size());
  }
  return C;
}

/// Rows from which the kernels split work between threads.
constexpr int kParallelRows = 20000;

/// y = M x (or y += M x).
template <class S, class T>
void spmv(const Csr<S>& M, const T* x, T* y, bool add) {
  const int* p = M.ptr.data();
  const int* c = M.col.data();
  const S* v = M.val.data();
#pragma omp parallel for schedule(static) if (M.rows >= kParallelRows)
  for (int i = 0; i < M.rows; ++i) {
    T s = add ? y[i] : T(0);
    for (int k = p[i]; k < p[i + 1]; ++k) s += v[k] * x[c[k]];
    y[i] = s;
  }
}

/// Cuthill-McKee order of a square matrix's graph: breadth-first from a far vertex of each
/// component (the last vertex of a first sweep), neighbours in increasing degree.
inline std::vector<int> bfs_order(int n, const int* ptr, const int* col) {
  struct {
    const int* ptr;
    const int* col;
  } A{ptr, col};
  std::vector<int> order, seen(n, 0), level(n, -1);
  order.reserve(n);
  std::vector<int> nb;
  auto sweep = [&](int root, std::vector<int>& out, std::vector<int>& mark, int stamp) {
    size_t head = out.size();
    out.push_back(root);
    mark[root] = stamp;
    while (head < out.size()) {
      const int v = out[head++];
      nb.clear();
      for (int k = A.ptr[v]; k < A.ptr[v + 1]; ++k)
        if (mark[A.col[k]] != stamp) { mark[A.col[k]] = stamp; nb.push_back(A.col[k]); }
      std::sort(nb.begin(), nb.end(), [&](int a, int b) {
        const int da = A.ptr[a + 1] - A.ptr[a], db = A.ptr[b + 1] - A.ptr[b];
        return da != db ? da < db : a < b;
      });
      out.insert(out.end(), nb.begin(), nb.end());
    }
  };
  std::vector<int> probe;
  for (int r = 0; r < n; ++r) {
    if (seen[r]) continue;
    probe.clear();
    sweep(r, probe, level, r + 1);  // first sweep: find a far vertex of this component
    sweep(probe.back(), order, seen, 1);
  }
  return order;
}

/// The raw arrays of a split matrix, as the kernels walk them.
template <class R>
struct SplitView {
  const int *p, *c, *ip, *ic, *dpos;
  const R *v, *iv;
  explicit SplitView(const SplitCsr<R>& M)
      : p(M.re.ptr.data()), c(M.re.col.data()), ip(M.im.ptr.data()), ic(M.im.col.data()), dpos(M.dpos.data()),
        v(M.re.val.data()), iv(M.im.val.data()) {}
};

/// Rows [lo, hi) of block blk when n rows are cut into nb contiguous blocks.
inline void block_range(int n, int nb, int blk, int& lo, int& hi) {
  lo = static_cast<int>(static_cast<long>(n) * blk / nb);
  hi = static_cast<int>(static_cast<long>(n) * (blk + 1) / nb);
}

/// sum over i of f(i), in 16 fixed chunks added in order: parallel, and the same result whatever
/// the number of threads. f may also update entry i (each i is visited once).
template <class F>
double chunked_sum(int n, F&& f) {
  constexpr int kChunks = 16;
  double part[kChunks] = {};
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (int c = 0; c < kChunks; ++c) {
    int lo, hi;
    block_range(n, kChunks, c, lo, hi);
    double s = 0;
    for (int i = lo; i < hi; ++i) s += f(i);
    part[c] = s;
  }
  double s = 0;
  for (double v : part) s += v;
  return s;
}

/// y = M x for a split matrix.
template <class R, class T>
void spmv(const SplitCsr<R>& M, const T* x, T* y) {
  const SplitView<R> w(M);
  const int *p = w.p, *c = w.c, *ip = w.ip, *ic = w.ic;
  const R *v = w.v, *iv = w.iv;
  const int n = M.rows();
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
  for (int i = 0; i < n; ++i) {
    T s(0);
    for (int k = p[i]; k < p[i + 1]; ++k) s += static_cast<double>(v[k]) * x[c[k]];
    for (int k = ip[i]; k < ip[i + 1]; ++k) s += times_i(iv[k], x[ic[k]]);
    y[i] = s;
  }
}

}  // namespace

template <class T>
struct AmgSolver<T>::Impl {
  AmgOptions opt;
  struct Level {
    Csr<T> A;                  // during setup only
    SplitCsr<float> S;         // the smoother's and the residual's copy
    std::vector<double> dinv;  // 1 / a_ii
    Csr<double> P, R;          // prolongator (n by nc) and its transpose
    mutable std::vector<T> x, b, r, xold;
    int rows() const { return static_cast<int>(dinv.size()); }
  };
  std::vector<Level> levels;
  Block coarse_dense;
  Eigen::LLT<Block> coarse;
  int coarse_sweeps = 0;  // > 0: the coarsest level is smoothed, not solved
  static constexpr int kDenseLimit = 3000;
  long fine_nnz = 0;
  SplitCsr<double> fine;       // the fine matrix for CG (in the locality order below)
  std::vector<int> perm;       // locality order: internal row i is the caller's row perm[i]

  /// One Gauss-Seidel sweep (forward or backward). Large levels split their rows into
  /// opt.smoother_blocks contiguous blocks swept side by side: Gauss-Seidel inside a block, the
  /// other blocks' values from before the sweep. Backward mirrors forward, so the V-cycle stays
  /// symmetric; the result depends on the block count, never on the thread count.
  void gauss_seidel(const Level& L, const T* b, T* x, bool forward, bool zero_start) const {
    const int n = L.rows();
    const SplitView<float> w(L.S);
    const int *p = w.p, *c = w.c, *ip = w.ip, *ic = w.ic;
    const float *v = w.v, *iv = w.iv;
    const double* dinv = L.dinv.data();
    const int nb = n >= kParallelRows ? opt.smoother_blocks : 1;
    if (zero_start) std::fill(x, x + n, T(0));
    T* xold = L.xold.data();
    if (nb > 1 && !zero_start) std::copy(x, x + n, xold);
#pragma omp parallel for schedule(static, 1) if (nb > 1)
    for (int blk = 0; blk < nb; ++blk) {
      int lo, hi;
      block_range(n, nb, blk, lo, hi);
      // Inside the block the newest values; outside it the values from before the sweep (0 from a zero start).
      auto value = [&](int j) -> T { return (j >= lo && j < hi) ? x[j] : (zero_start ? T(0) : xold[j]); };
      auto row = [&](int i) {
        T s = b[i];
        for (int k = p[i]; k < p[i + 1]; ++k) {
          const int j = c[k];
          if (j != i) s -= static_cast<double>(v[k]) * (nb == 1 ? x[j] : value(j));
        }
        for (int k = ip[i]; k < ip[i + 1]; ++k) s -= times_i(iv[k], nb == 1 ? x[ic[k]] : value(ic[k]));
        x[i] = s * dinv[i];
      };
      if (forward) for (int i = lo; i < hi; ++i) row(i);
      else for (int i = hi - 1; i >= lo; --i) row(i);
    }
  }

  /// r = b - A x right after one forward sweep from x = 0: the sweep solved (D + L_block) x = b,
  /// so r = -(U_block + off-block) x, i.e. row i's entries right of the diagonal and those left of
  /// its block: about half the matrix.
  void residual_after_forward(const Level& L, const T* x, T* r) const {
    const int n = L.rows();
    const SplitView<float> w(L.S);
    const int *p = w.p, *c = w.c, *ip = w.ip, *ic = w.ic, *dpos = w.dpos;
    const float *v = w.v, *iv = w.iv;
    const int nb = n >= kParallelRows ? opt.smoother_blocks : 1;
#pragma omp parallel for schedule(static, 1) if (nb > 1)
    for (int blk = 0; blk < nb; ++blk) {
      int lo, hi;
      block_range(n, nb, blk, lo, hi);
      for (int i = lo; i < hi; ++i) {
        T s(0);
        for (int k = p[i]; k < p[i + 1] && c[k] < lo; ++k) s += static_cast<double>(v[k]) * x[c[k]];
        for (int k = dpos[i] + 1; k < p[i + 1]; ++k) s += static_cast<double>(v[k]) * x[c[k]];
        for (int k = ip[i]; k < ip[i + 1]; ++k)
          if (ic[k] < lo || ic[k] > i) s += times_i(iv[k], x[ic[k]]);
        r[i] = -s;
      }
    }
  }

  void vcycle(size_t l, const T* b, T* x) const {
    const Level& L = levels[l];
    const int n = L.rows();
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
    if (opt.sweeps == 1) {
      residual_after_forward(L, x, r);
    } else {
      spmv(L.S, x, r);
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
      for (int i = 0; i < n; ++i) r[i] = b[i] - r[i];
    }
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

  /// Largest eigenvalue of D_f^-1 A_f (the lumped strong-coupling matrix), by 12 power steps
  /// from a fixed pseudo-random start; in (0, 2].
  static double filtered_lambda_max(int n, const std::vector<int>& sptr, const std::vector<int>& scol,
                                    const std::vector<double>& sval) {
    std::vector<double> x(n), y(n), dsum(n, 0.0);
    for (int i = 0; i < n; ++i) {
      for (int k = sptr[i]; k < sptr[i + 1]; ++k) dsum[i] += sval[k];
      x[i] = 1.0 + 0.5 * std::sin(12.9898 * i + 0.5);  // deterministic, not constant (A_f 1 = 0)
    }
    double lambda = 1.0;
    for (int it = 0; it < 12; ++it) {
      double num = 0, den = 0;
      for (int i = 0; i < n; ++i) {
        if (dsum[i] <= 0) { y[i] = 0; continue; }
        double s = dsum[i] * x[i];
        for (int k = sptr[i]; k < sptr[i + 1]; ++k) s -= sval[k] * x[scol[k]];
        y[i] = s / dsum[i];
        num += y[i] * y[i];
        den += x[i] * x[i];
      }
      if (den == 0 || num == 0) return 1.0;
      lambda = std::sqrt(num / den);
      const double inv = 1.0 / std::sqrt(num);
      for (int i = 0; i < n; ++i) x[i] = y[i] * inv;
    }
    return std::min(2.0, std::max(lambda, 1e-3));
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
    const double w = opt.jacobi_omega > 0 ? opt.jacobi_omega : 4.0 / (3.0 * filtered_lambda_max(n, sptr, scol, sval));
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
      // Sorted columns within the row (insertion sort: a handful of entries), zeros dropped.
      for (size_t a = start + 1; a < P.col.size(); ++a)
        for (size_t b = a; b > start && P.col[b - 1] > P.col[b]; --b) {
          std::swap(P.col[b - 1], P.col[b]);
          std::swap(P.val[b - 1], P.val[b]);
        }
      size_t keep = start;
      for (size_t q = start; q < P.col.size(); ++q)
        if (P.val[q] != 0) { P.col[keep] = P.col[q]; P.val[keep] = P.val[q]; ++keep; }
      P.col.resize(keep);
      P.val.resize(keep);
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
  note_openmp_may_have_started();  // the kernels below split rows between OpenMP threads
  if (A.rows() != A.cols()) throw InputError("amg: the matrix must be square");
  s.levels.clear();
  const int n0 = static_cast<int>(A.rows());
  Mat compressed;
  const Mat* Ap = &A;
  if (!A.isCompressed()) {
    compressed = A;
    compressed.makeCompressed();
    Ap = &compressed;
  }
  const int* outer = Ap->outerIndexPtr();
  const int* inner = Ap->innerIndexPtr();
  const T* vals = Ap->valuePtr();
  // Breadth-first (Cuthill-McKee) order: neighbours get nearby indices, so the kernels' gathers
  // hit the cache whatever order the mesh came in, and the smoother's row blocks are two compact
  // regions with a short interface. (The pattern of a Hermitian matrix is symmetric: its columns
  // are its rows.)
  s.perm = bfs_order(n0, outer, inner);
  std::vector<int> inv(n0);
  for (int i = 0; i < n0; ++i) inv[s.perm[i]] = i;
  // Row i of the reordered matrix is column perm[i] of A, conjugated (A is Hermitian), with the
  // columns renumbered and sorted.
  typename Impl::Level L0;
  {
    Csr<T>& c = L0.A;
    c.rows = c.cols = n0;
    c.ptr.assign(n0 + 1, 0);
    for (int i = 0; i < n0; ++i) c.ptr[i + 1] = c.ptr[i] + (outer[s.perm[i] + 1] - outer[s.perm[i]]);
    c.col.resize(c.ptr.back());
    c.val.resize(c.ptr.back());
    std::vector<std::pair<int, T>> row;
    for (int i = 0; i < n0; ++i) {
      const int j = s.perm[i];
      row.clear();
      for (int k = outer[j]; k < outer[j + 1]; ++k) row.emplace_back(inv[inner[k]], conj_(vals[k]));
      std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (size_t q = 0; q < row.size(); ++q) {
        c.col[c.ptr[i] + q] = row[q].first;
        c.val[c.ptr[i] + q] = row[q].second;
      }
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
    L.S = split<float>(L.A);
    if (s.levels.size() == 1) s.fine = split<double>(L.A);
    L.x.assign(n, T(0));
    L.b.assign(n, T(0));
    L.r.assign(n, T(0));
    if (n >= kParallelRows && s.opt.smoother_blocks > 1) L.xold.assign(n, T(0));
    if (stalled || n <= s.opt.coarse_size || static_cast<int>(s.levels.size()) >= s.opt.max_levels) break;
    std::vector<int> sptr, scol, agg;
    std::vector<double> sval;
    int na = s.aggregate(L.A, d, s.opt.strength, sptr, scol, sval, agg);
    // Too few strong couplings at this threshold (weights of very different sizes): every
    // in-sheet coupling counts.
    if (na > 0.9 * n && s.opt.strength > 0) na = s.aggregate(L.A, d, 0.0, sptr, scol, sval, agg);
    if (na >= n || na == 0) break;  // nothing to coarsen (no in-sheet couplings)
    // Poor coarsening on a level small enough to factor densely: factor it instead (a badly
    // aggregated last level costs more iterations than the dense solve costs time).
    if (na > n / 2 && n <= Impl::kDenseLimit) break;
    L.P = s.prolongator(n, na, sptr, scol, sval, agg);
    // Galerkin coarse operator R A P with R = P^T (P real, so P^T = P^H).
    L.R = transpose(L.P);
    typename Impl::Level C;
    C.A = galerkin(L.R, L.A, L.P);
    stalled = na > 0.9 * n;  // little gained: this coarse level is the last
    L.A = Csr<T>();  // the level keeps its split copies only
    s.levels.push_back(std::move(C));
  }
  // Dense Cholesky of the coarsest level; if coarsening stalled above kDenseLimit unknowns, the
  // coarsest level gets symmetric Gauss-Seidel sweeps instead (still a symmetric preconditioner).
  const typename Impl::Level& Lc = s.levels.back();
  const int nc = Lc.A.rows;
  s.coarse_sweeps = 0;
  if (nc > Impl::kDenseLimit) {
    s.coarse_sweeps = 4;
    s.levels.back().A = Csr<T>();
    return;
  }
  s.coarse_dense = Block::Zero(nc, nc);
  for (int i = 0; i < nc; ++i)
    for (int k = Lc.A.ptr[i]; k < Lc.A.ptr[i + 1]; ++k) s.coarse_dense(i, Lc.A.col[k]) = Lc.A.val[k];
  s.coarse.compute(s.coarse_dense);
  s.levels.back().A = Csr<T>();
  if (s.coarse.info() != Eigen::Success)
    throw SolverError("amg: the coarsest " + std::to_string(nc) + "x" + std::to_string(nc) +
                      " matrix is not positive definite");
  s.coarse_dense = Block();
}

template <class T>
void AmgSolver<T>::apply(const Vec& r, Vec& z) const {
  const Impl& s = *impl_;
  ORB_ASSERT(!s.levels.empty(), "amg: setup() first");
  ORB_ASSERT(r.size() == s.levels[0].rows(), "amg: vector size");
  const int n = static_cast<int>(r.size());
  Vec rp(n), zp(n);
  for (int i = 0; i < n; ++i) rp[i] = r[s.perm[i]];
  s.vcycle(0, rp.data(), zp.data());
  z.resize(n);
  for (int i = 0; i < n; ++i) z[s.perm[i]] = zp[i];
}

template <class T>
CgReport AmgSolver<T>::solve(const Block& B, Block& X, const CgOptions& cg, const Block* X0) const {
  const Impl& s = *impl_;
  ORB_ASSERT(!s.levels.empty(), "amg: setup() first");
  const SplitCsr<double>& A = s.fine;
  const int n = A.rows();
  ORB_ASSERT(B.rows() == n, "amg: right-hand side size");
  X.resize(n, B.cols());
  CgReport worst;
  worst.converged = true;
  Vec r(n), z(n), p(n), q(n), b(n), x(n);
  const std::vector<int>& perm = s.perm;
  for (int col = 0; col < B.cols(); ++col) {
    // Work in the internal order; the caller's order on the way in and out.
    for (int i = 0; i < n; ++i) b[i] = B(perm[i], col);
    if (X0) for (int i = 0; i < n; ++i) x[i] = (*X0)(perm[i], col);
    else x.setZero();
    const double bnorm = b.norm();
    CgReport rep;
    if (bnorm == 0) {
      x.setZero();
      rep.converged = true;
    } else {
      spmv(A, x.data(), q.data());
      r = b - q;
      const double target = cg.tolerance * bnorm;
      double rnorm = r.norm();
      int it = 0;
      if (rnorm > target) {
        s.vcycle(0, r.data(), z.data());
        p = z;
        double rz = re(r.dot(z));
        for (; it < cg.max_iterations; ++it) {
          spmv(A, p.data(), q.data());
          const double pq = chunked_sum(n, [&](int i) { return re(conj_(p[i]) * q[i]); });
          if (!(pq > 0)) break;  // breakdown: not positive definite (or exactly converged)
          const double alpha = rz / pq;
          // x += alpha p; r -= alpha q; |r|^2, in one pass
          const double rr = chunked_sum(n, [&](int i) {
            x[i] += alpha * p[i];
            r[i] -= alpha * q[i];
            return mag2(r[i]);
          });
          rnorm = std::sqrt(rr);
          if (progress_installed()) {
            // Done so far: the share of the residual reduction to the target (log scale), over
            // the columns.
            const double f = std::log(rnorm / bnorm) / std::log(cg.tolerance);
            progress_fraction((col + std::clamp(std::isfinite(f) ? f : 0.0, 0.0, 1.0)) / B.cols());
            progress_detail("AMG-CG iteration " + std::to_string(it + 1));
          }
          if (rnorm <= target) { ++it; break; }
          s.vcycle(0, r.data(), z.data());
          const double rz2 = chunked_sum(n, [&](int i) { return re(conj_(r[i]) * z[i]); });
          const double beta = rz2 / rz;
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
          for (int i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
          rz = rz2;
        }
      }
      spmv(A, x.data(), q.data());
      rep.iterations = it;
      rep.relative_residual = (b - q).norm() / bnorm;
      // The recurrence can drift below the true residual; allow the true one a factor of 10.
      rep.converged = std::isfinite(rep.relative_residual) && rep.relative_residual <= 10 * cg.tolerance;
    }
    for (int i = 0; i < n; ++i) X(perm[i], col) = x[i];
    worst.iterations = std::max(worst.iterations, rep.iterations);
    worst.relative_residual = std::max(worst.relative_residual, rep.relative_residual);
    worst.converged = worst.converged && rep.converged;
  }
  return worst;
}

/// Row i of `fine` is the caller's row perm[i], its columns renumbered the same way (A_p(i, c) =
/// A(perm[i], perm[c])); the imaginary parts sit in `im` over a sorted subset of each row's columns.
template <class T>
typename AmgSolver<T>::Mat AmgSolver<T>::fine_matrix() const {
  const Impl& s = *impl_;
  const SplitCsr<double>& f = s.fine;
  const int n = f.rows();
  Mat A(n, n);
  if (n == 0 || s.perm.empty()) return A;
  std::vector<Eigen::Triplet<T, int>> t;
  t.reserve(static_cast<size_t>(f.nnz()));
  for (int i = 0; i < n; ++i) {
    int q = f.im.ptr[i];
    for (int k = f.re.ptr[i]; k < f.re.ptr[i + 1]; ++k) {
      const int c = f.re.col[k];
      T v = T(f.re.val[k]);
      if (q < f.im.ptr[i + 1] && f.im.col[q] == c) v += times_i(f.im.val[q++], T(1));
      t.emplace_back(s.perm[i], s.perm[c], v);
    }
    ORB_ASSERT(q == f.im.ptr[i + 1], "amg: an imaginary entry outside the real pattern");
  }
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

template <class T> int AmgSolver<T>::levels() const { return static_cast<int>(impl_->levels.size()); }
template <class T> std::vector<int> AmgSolver<T>::level_sizes() const {
  std::vector<int> v;
  for (const auto& L : impl_->levels) v.push_back(L.rows());
  return v;
}
template <class T> double AmgSolver<T>::operator_complexity() const {
  double total = 0;
  for (const auto& L : impl_->levels) total += static_cast<double>(L.S.nnz());
  return impl_->fine_nnz ? total / static_cast<double>(impl_->fine_nnz) : 0;
}
template <class T> double AmgSolver<T>::bytes() const {
  double b = impl_->fine.bytes();
  for (const auto& L : impl_->levels)
    b += L.S.bytes() + L.P.bytes() + L.R.bytes() + L.dinv.size() * (sizeof(double) + sizeof(int)) +
         (3.0 + (L.xold.empty() ? 0 : 1)) * L.rows() * sizeof(T);
  if (!impl_->levels.empty() && impl_->coarse_sweeps == 0) {
    const double nc = impl_->levels.back().rows();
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
