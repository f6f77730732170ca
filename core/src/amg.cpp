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
    for (int k = p[i]; k < p[i + 1]; ++k) s += static_cast<double>(v[k]) * x[c[k]];
    y[i] = s;
  }
}

/// M with its values rounded to float (the pattern moved, not copied).
inline Csr<float> rounded(Csr<double>&& M) {
  Csr<float> F;
  F.rows = M.rows;
  F.cols = M.cols;
  F.ptr = std::move(M.ptr);
  F.col = std::move(M.col);
  F.val.assign(M.val.begin(), M.val.end());
  M = Csr<double>();
  return F;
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
  explicit SplitView(const SplitCsr<R>& M) : SplitView(M, M) {}
  /// The pattern of `pat` with the values of `vals` (the same pattern, other precision).
  template <class P>
  SplitView(const SplitCsr<P>& pat, const SplitCsr<R>& vals)
      : p(pat.re.ptr.data()), c(pat.re.col.data()), ip(pat.im.ptr.data()), ic(pat.im.col.data()),
        dpos(pat.dpos.data()), v(vals.re.val.data()), iv(vals.im.val.data()) {}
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

/// y = M x for a split matrix, and the sum over i of re(conj(x_i) y_i) in chunked_sum's fixed
/// chunks (the same value chunked_sum would give, for any number of threads).
template <class R, class T>
double spmv_dot(const SplitCsr<R>& M, const T* x, T* y) {
  const SplitView<R> w(M);
  const int *p = w.p, *c = w.c, *ip = w.ip, *ic = w.ic;
  const R *v = w.v, *iv = w.iv;
  return chunked_sum(M.rows(), [&](int i) {
    T s(0);
    for (int k = p[i]; k < p[i + 1]; ++k) s += static_cast<double>(v[k]) * x[c[k]];
    for (int k = ip[i]; k < ip[i + 1]; ++k) s += times_i(iv[k], x[ic[k]]);
    y[i] = s;
    return re(conj_(x[i]) * s);
  });
}

/// f(chunk, lo, hi) for rows [lo, hi) of n cut into kChunks fixed blocks, the blocks side by side
/// on the OpenMP threads: what a block computes never depends on the thread count.
constexpr int kSetupChunks = 8;
template <class F>
void for_row_chunks(int n, F&& f) {
#pragma omp parallel for schedule(static, 1) if (n >= kParallelRows)
  for (int c = 0; c < kSetupChunks; ++c) {
    int lo, hi;
    block_range(n, kSetupChunks, c, lo, hi);
    f(c, lo, hi);
  }
}

/// The imaginary part of entry k (column j) of row i of a split matrix, walking the row's sorted
/// imaginary columns with the cursor q (start at M.im.ptr[i]; columns visited in increasing order).
inline double imag_at(const SplitCsr<double>& M, int i, int j, int& q) {
  const int qe = M.im.ptr[i + 1];
  while (q < qe && M.im.col[q] < j) ++q;
  return q < qe && M.im.col[q] == j ? M.im.val[q] : 0.0;
}

/// Row i of the result is column perm[i] of A, conjugated (A is Hermitian: that is row perm[i]),
/// its columns renumbered by inv and sorted, split into real and imaginary parts. A: compressed.
template <class S>
SplitCsr<double> permuted_split(const Eigen::SparseMatrix<S, Eigen::ColMajor, int>& A, const std::vector<int>& perm,
                                const std::vector<int>& inv) {
  const int n = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const S* vals = A.valuePtr();
  SplitCsr<double> o;
  o.re.rows = o.re.cols = o.im.rows = o.im.cols = n;
  o.re.ptr.resize(n + 1);
  o.re.ptr[0] = 0;
  for (int i = 0; i < n; ++i) o.re.ptr[i + 1] = o.re.ptr[i] + (outer[perm[i] + 1] - outer[perm[i]]);
  o.re.col.resize(o.re.ptr.back());
  o.re.val.resize(o.re.ptr.back());
  o.dpos.assign(n, -1);
  // Imaginary entries (seam couplings: few) per chunk as (column, value), rows in order.
  std::vector<std::vector<std::pair<int, double>>> imag(kSetupChunks);
  std::vector<int> imag_count(n, 0);
  for_row_chunks(n, [&](int chunk, int lo, int hi) {
    std::vector<std::pair<int, S>> row;
    for (int i = lo; i < hi; ++i) {
      const int j = perm[i];
      row.clear();
      for (int k = outer[j]; k < outer[j + 1]; ++k) row.emplace_back(inv[inner[k]], conj_(vals[k]));
      std::sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      const int base = o.re.ptr[i];
      for (size_t q = 0; q < row.size(); ++q) {
        o.re.col[base + q] = row[q].first;
        o.re.val[base + q] = real_part(row[q].second);
        if (row[q].first == i) o.dpos[i] = base + static_cast<int>(q);
        const double im = imag_part(row[q].second);
        if (im != 0) {
          imag[chunk].emplace_back(row[q].first, im);
          ++imag_count[i];
        }
      }
    }
  });
  o.im.ptr.assign(n + 1, 0);
  for (int i = 0; i < n; ++i) o.im.ptr[i + 1] = o.im.ptr[i] + imag_count[i];
  for (const auto& part : imag)
    for (const auto& e : part) {
      o.im.col.push_back(e.first);
      o.im.val.push_back(e.second);
    }
  return o;
}

/// Row-by-row part of R M P for one real CSR-like operand M (ptr/col/val arrays), R = P^T, with a
/// dense accumulator over the coarse columns: rows [lo, hi) of the product into col/val, their
/// ends into end[I] (relative to the chunk's start). Symbolic zeros are kept when keep_zeros.
inline void galerkin_rows(const Csr<double>& R, const int* mp, const int* mc, const double* mv, const Csr<double>& P,
                          int lo, int hi, bool keep_zeros, std::vector<int>& mark, std::vector<double>& acc,
                          std::vector<int>& cols, std::vector<int>& col, std::vector<double>& val, int* end) {
  for (int I = lo; I < hi; ++I) {
    cols.clear();
    for (int kr = R.ptr[I]; kr < R.ptr[I + 1]; ++kr) {
      const int i = R.col[kr];
      const double ri = R.val[kr];
      for (int ka = mp[i]; ka < mp[i + 1]; ++ka) {
        const int j = mc[ka];
        const double ra = ri * mv[ka];
        for (int kp = P.ptr[j]; kp < P.ptr[j + 1]; ++kp) {
          const int J = P.col[kp];
          if (mark[J] != I) { mark[J] = I; acc[J] = 0.0; cols.push_back(J); }
          acc[J] += ra * P.val[kp];
        }
      }
    }
    std::sort(cols.begin(), cols.end());
    for (int J : cols)
      if (keep_zeros || acc[J] != 0) { col.push_back(J); val.push_back(acc[J]); }
    end[I] = static_cast<int>(col.size());
  }
}

/// Galerkin coarse operator R A P (R = P^T, P real) of a split matrix: the real part over the
/// whole symbolic pattern, the imaginary part R Im(A) P where it is nonzero. Because P is real this
/// is exactly the complex product's real and imaginary parts, summed in the same order.
SplitCsr<double> galerkin(const Csr<double>& R, const SplitCsr<double>& A, const Csr<double>& P) {
  SplitCsr<double> C;
  const int nc = R.rows;
  C.re.rows = C.re.cols = C.im.rows = C.im.cols = nc;
  for (int part = 0; part < 2; ++part) {
    const Csr<double>& M = part == 0 ? A.re : A.im;
    Csr<double>& out = part == 0 ? C.re : C.im;
    if (part == 1 && M.col.empty()) {
      out.ptr.assign(nc + 1, 0);
      continue;
    }
    std::vector<std::vector<int>> ccol(kSetupChunks);
    std::vector<std::vector<double>> cval(kSetupChunks);
    std::vector<int> end(nc, 0);
    for_row_chunks(nc, [&](int chunk, int lo, int hi) {
      std::vector<int> mark(P.cols, -1), cols;
      std::vector<double> acc(P.cols, 0.0);
      if (part == 0) {
        ccol[chunk].reserve(static_cast<size_t>(hi - lo) * 16);
        cval[chunk].reserve(static_cast<size_t>(hi - lo) * 16);
      }
      galerkin_rows(R, M.ptr.data(), M.col.data(), M.val.data(), P, lo, hi, part == 0, mark, acc, cols, ccol[chunk],
                    cval[chunk], end.data());
    });
    out.ptr.assign(nc + 1, 0);
    size_t total = 0;
    for (int c = 0; c < kSetupChunks; ++c) {
      int lo, hi;
      block_range(nc, kSetupChunks, c, lo, hi);
      for (int I = lo; I < hi; ++I) out.ptr[I + 1] = static_cast<int>(total) + end[I];
      total += ccol[c].size();
    }
    out.col.reserve(total);
    out.val.reserve(total);
    for (int c = 0; c < kSetupChunks; ++c) {
      out.col.insert(out.col.end(), ccol[c].begin(), ccol[c].end());
      out.val.insert(out.val.end(), cval[c].begin(), cval[c].end());
      std::vector<int>().swap(ccol[c]);
      std::vector<double>().swap(cval[c]);
    }
  }
  C.dpos.assign(nc, -1);
  for (int i = 0; i < nc; ++i)
    for (int k = C.re.ptr[i]; k < C.re.ptr[i + 1]; ++k)
      if (C.re.col[k] == i) C.dpos[i] = k;
  return C;
}

/// The values of a split matrix rounded to R (the pattern is not copied).
template <class R>
void round_values(const SplitCsr<double>& M, SplitCsr<R>& out) {
  out.re.rows = out.re.cols = out.im.rows = out.im.cols = M.rows();
  out.re.val.resize(M.re.val.size());
  out.im.val.assign(M.im.val.begin(), M.im.val.end());
  const double* src = M.re.val.data();
  R* dst = out.re.val.data();
  const long nnz = static_cast<long>(M.re.val.size());
#pragma omp parallel for schedule(static) if (nnz >= 8L * kParallelRows)
  for (long k = 0; k < nnz; ++k) dst[k] = static_cast<R>(src[k]);
}

}  // namespace

template <class T>
struct AmgSolver<T>::Impl {
  AmgOptions opt;
  struct Level {
    SplitCsr<double> A;        // coarse levels, during setup only (the fine level's is `fine`)
    SplitCsr<float> S;         // the smoother's and the residual's copy (level 0: values only, `fine`'s pattern)
    std::vector<double> dinv;  // 1 / a_ii
    // Prolongator (n by nc) and its transpose, rounded to float (the Galerkin product used the
    // double ones; R is still exactly P^T, so the V-cycle stays symmetric).
    Csr<float> P, R;
    // Work vectors: x and b are the coarse problem of the level above (none on level 0: the
    // caller's), r the residual (none on the coarsest level).
    mutable std::vector<T> x, b, r, xold;
    // The smoother's row blocks (levels of kParallelRows+ rows; one block otherwise): block b is
    // rows [bound[b], bound[b+1]); iface[b] its rows with a column outside it. Block b reads the
    // columns [reach[b].left, bound[b]) and [bound[b+1], reach[b].right) of other blocks, which a
    // sweep keeps in xold from reach[b].left_at and reach[b].right_at on (only those).
    struct Reach {
      int left, right, left_at, right_at;
    };
    std::vector<int> bound;
    std::vector<std::vector<int>> iface;
    std::vector<Reach> reach;
    int rows() const { return static_cast<int>(dinv.size()); }
    int blocks() const { return static_cast<int>(bound.size()) - 1; }
  };
  std::vector<Level> levels;
  Block coarse_dense;
  Eigen::LLT<Block> coarse;
  int coarse_sweeps = 0;  // > 0: the coarsest level is smoothed, not solved
  static constexpr int kDenseLimit = 3000;
  long fine_nnz = 0;
  std::string released_description;  // description() after release_levels()
  SplitCsr<double> fine;       // the fine matrix for CG (in the locality order below)
  std::vector<int> perm;       // locality order: internal row i is the caller's row perm[i]

  /// The smoother's view of level l: level 0's float values on `fine`'s pattern.
  SplitView<float> smoother_view(const Level& L) const {
    return &L == &levels.front() ? SplitView<float>(fine, L.S) : SplitView<float>(L.S);
  }
  long level_nnz(const Level& L) const { return &L == &levels.front() ? fine.nnz() : L.S.nnz(); }

  /// One Gauss-Seidel sweep (forward or backward). Large levels split their rows into
  /// opt.smoother_blocks contiguous blocks swept side by side: Gauss-Seidel inside a block, the
  /// other blocks' values from before the sweep. Backward mirrors forward, so the V-cycle stays
  /// symmetric; the result depends on the block count, never on the thread count.
  void gauss_seidel(const Level& L, const T* b, T* x, bool forward, bool zero_start) const {
    const int n = L.rows();
    const SplitView<float> w = smoother_view(L);
    const int *p = w.p, *c = w.c, *ip = w.ip, *ic = w.ic;
    const float *v = w.v, *iv = w.iv;
    const double* dinv = L.dinv.data();
    const int nb = L.blocks();
    if (zero_start) std::fill(x, x + n, T(0));
    T* xold = L.xold.data();
    // Only the columns some block reads from outside itself.
    if (nb > 1 && !zero_start)
      for (int blk = 0; blk < nb; ++blk) {
        const typename Level::Reach& g = L.reach[blk];
        std::copy(x + g.left, x + L.bound[blk], xold + g.left_at);
        std::copy(x + L.bound[blk + 1], x + g.right, xold + g.right_at);
      }
#pragma omp parallel for schedule(static, 1) if (nb > 1)
    for (int blk = 0; blk < nb; ++blk) {
      const int lo = L.bound[blk], hi = L.bound[blk + 1];
      // Inside the block the newest values; outside it the values from before the sweep (0 from a zero start).
      const typename Level::Reach& g = L.reach[nb > 1 ? blk : 0];
      auto value = [&](int j) -> T {
        if (j >= lo && j < hi) return x[j];
        if (zero_start) return T(0);
        return j < lo ? xold[g.left_at + (j - g.left)] : xold[g.right_at + (j - hi)];
      };
      auto row = [&](int i) {
        T s = b[i];
        // Rows away from the block's borders (sorted columns, the imaginary ones among the real
        // ones: the first and last column tell) read x directly.
        if (nb == 1 || (p[i] < p[i + 1] && c[p[i]] >= lo && c[p[i + 1] - 1] < hi)) {
          for (int k = p[i]; k < p[i + 1]; ++k) {
            const int j = c[k];
            if (j != i) s -= static_cast<double>(v[k]) * x[j];
          }
          for (int k = ip[i]; k < ip[i + 1]; ++k) s -= times_i(iv[k], x[ic[k]]);
        } else {
          for (int k = p[i]; k < p[i + 1]; ++k) {
            const int j = c[k];
            if (j != i) s -= static_cast<double>(v[k]) * value(j);
          }
          for (int k = ip[i]; k < ip[i + 1]; ++k) s -= times_i(iv[k], value(ic[k]));
        }
        x[i] = s * dinv[i];
      };
      if (forward) for (int i = lo; i < hi; ++i) row(i);
      else for (int i = hi - 1; i >= lo; --i) row(i);
    }
  }

  /// One forward sweep from x = 0 and the residual r = b - A x of its result, in one pass over
  /// the matrix. The sweep solves (D + L_block) x = b, so r = -(U_block + off-block) x. Row i's
  /// in-block upper part is the conjugate of the lower parts of the rows after it (A is
  /// Hermitian), so each row, once its x_i is known, subtracts conj(a_ij) x_i from r_j for its
  /// in-block lower entries j; the off-block columns are added afterwards over the interface
  /// rows. Reads only the rows' lower parts for the sweep: the matrix is streamed once, not twice.
  void forward_with_residual(const Level& L, const T* b, T* x, T* r) const {
    const SplitView<float> w = smoother_view(L);
    const int *p = w.p, *c = w.c, *ip = w.ip, *ic = w.ic, *dpos = w.dpos;
    const float *v = w.v, *iv = w.iv;
    const double* dinv = L.dinv.data();
    const int nb = L.blocks();
#pragma omp parallel if (nb > 1)
    {
#pragma omp for schedule(static, 1)
      for (int blk = 0; blk < nb; ++blk) {
        const int lo = L.bound[blk], hi = L.bound[blk + 1];
        for (int i = lo; i < hi; ++i) {
          T s = b[i];
          const int d = dpos[i];
          int k0 = p[i];
          while (k0 < d && c[k0] < lo) ++k0;  // left of the block: x is 0 there (zero start)
          for (int k = k0; k < d; ++k) s -= static_cast<double>(v[k]) * x[c[k]];
          int q0 = ip[i], q1;
          const int qe = ip[i + 1];
          while (q0 < qe && ic[q0] < lo) ++q0;
          for (q1 = q0; q1 < qe && ic[q1] < i; ++q1) s -= times_i(iv[q1], x[ic[q1]]);
          const T xi = s * dinv[i];
          x[i] = xi;
          r[i] = T(0);
          for (int k = k0; k < d; ++k) r[c[k]] -= static_cast<double>(v[k]) * xi;
          for (int q = q0; q < q1; ++q) r[ic[q]] += times_i(iv[q], xi);  // conj: the imaginary part flips
        }
      }
#pragma omp for schedule(static, 1)
      for (int blk = 0; blk < nb; ++blk) {
        const int lo = L.bound[blk], hi = L.bound[blk + 1];
        for (int i : L.iface[blk]) {
          T s(0);
          for (int k = p[i]; k < p[i + 1]; ++k)
            if (c[k] < lo || c[k] >= hi) s += static_cast<double>(v[k]) * x[c[k]];
          for (int k = ip[i]; k < ip[i + 1]; ++k)
            if (ic[k] < lo || ic[k] >= hi) s += times_i(iv[k], x[ic[k]]);
          r[i] -= s;
        }
      }
    }
  }

  /// The smoother's row blocks of level L, whose matrix is A (see Level::bound).
  void build_blocks(Level& L, const SplitCsr<double>& A) const {
    const int n = L.rows();
    const int nb = n >= kParallelRows ? opt.smoother_blocks : 1;
    L.bound.resize(nb + 1);
    for (int b = 0; b < nb; ++b) block_range(n, nb, b, L.bound[b], L.bound[b + 1]);
    L.iface.assign(nb, {});
    L.reach.assign(nb, {0, n, 0, 0});
    if (nb == 1) return;
    const int* ptr = A.re.ptr.data();
    const int* col = A.re.col.data();
    std::vector<int> lo_col(nb), hi_col(nb);
    // Columns are sorted within a row and the imaginary pattern lies inside the real one, so a
    // row's first and last real columns bound all it reads.
#pragma omp parallel for schedule(static, 1)
    for (int b = 0; b < nb; ++b) {
      const int lo = L.bound[b], hi = L.bound[b + 1];
      int mn = lo, mx = hi;
      for (int i = lo; i < hi; ++i) {
        if (ptr[i] == ptr[i + 1]) continue;
        const int first = col[ptr[i]], last = col[ptr[i + 1] - 1];
        if (first < lo || last >= hi) L.iface[b].push_back(i);
        mn = std::min(mn, first);
        mx = std::max(mx, last + 1);
      }
      lo_col[b] = mn;
      hi_col[b] = mx;
    }
    int at = 0;
    for (int b = 0; b < nb; ++b) {
      typename Level::Reach& g = L.reach[b];
      g.left = lo_col[b];
      g.right = hi_col[b];
      g.left_at = at;
      at += L.bound[b] - g.left;
      g.right_at = at;
      at += g.right - L.bound[b + 1];
    }
    L.xold.assign(at, T(0));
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
    // Pre-smoothing and r = b - A x; coarse rhs = R r
    T* r = L.r.data();
    if (opt.sweeps == 1) {
      forward_with_residual(L, b, x, r);
    } else {
      for (int s = 0; s < opt.sweeps; ++s) gauss_seidel(L, b, x, true, s == 0);
      const SplitView<float> w = smoother_view(L);
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
      for (int i = 0; i < n; ++i) {
        T s(0);
        for (int k = w.p[i]; k < w.p[i + 1]; ++k) s += static_cast<double>(w.v[k]) * x[w.c[k]];
        for (int k = w.ip[i]; k < w.ip[i + 1]; ++k) s += times_i(w.iv[k], x[w.ic[k]]);
        r[i] = b[i] - s;
      }
    }
    const Level& C = levels[l + 1];
    spmv(L.R, r, C.b.data(), false);
    vcycle(l + 1, C.b.data(), C.x.data());
    spmv(L.P, C.x.data(), x, true);
    for (int s = 0; s < opt.sweeps; ++s) gauss_seidel(L, b, x, false, false);
  }

  /// Level 0 from the caller's matrix (S = double or complex): the locality order and `fine`.
  template <class S>
  void build_fine(const Eigen::SparseMatrix<S, Eigen::ColMajor, int>& A) {
    note_openmp_may_have_started();  // the kernels below split rows between OpenMP threads
    if (A.rows() != A.cols()) throw InputError("amg: the matrix must be square");
    levels.clear();
    released_description.clear();
    fine = SplitCsr<double>();
    perm.clear();
    const int n0 = static_cast<int>(A.rows());
    Eigen::SparseMatrix<S, Eigen::ColMajor, int> compressed;
    const Eigen::SparseMatrix<S, Eigen::ColMajor, int>* Ap = &A;
    if (!A.isCompressed()) {
      compressed = A;
      compressed.makeCompressed();
      Ap = &compressed;
    }
    // Breadth-first (Cuthill-McKee) order: neighbours get nearby indices, so the kernels' gathers
    // hit the cache whatever order the mesh came in, and the smoother's row blocks are two compact
    // regions with a short interface. (The pattern of a Hermitian matrix is symmetric: its columns
    // are its rows.)
    std::vector<int> order = bfs_order(n0, Ap->outerIndexPtr(), Ap->innerIndexPtr());
    std::vector<int> inv(n0);
    for (int i = 0; i < n0; ++i) inv[order[i]] = i;
    fine = permuted_split(*Ap, order, inv);
    perm = std::move(order);
    fine_nnz = fine.nnz();
  }

  /// A coarse level keeps only its smoother's copy: the pattern moves from A into S.
  static void keep_smoother_only(Level& L) {
    L.S.re.ptr = std::move(L.A.re.ptr);
    L.S.re.col = std::move(L.A.re.col);
    L.S.im.ptr = std::move(L.A.im.ptr);
    L.S.im.col = std::move(L.A.im.col);
    L.S.dpos = std::move(L.A.dpos);
    L.A = SplitCsr<double>();
  }

  static T compose(double re, double im) { return T(re) + times_i(im, T(1)); }

  /// The levels below `fine`, and the coarsest level's dense Cholesky factor.
  void build_levels() {
    levels.emplace_back();  // level 0: its matrix is `fine`
    bool stalled = false;
    while (true) {
      Level& L = levels.back();
      const bool first = levels.size() == 1;
      const SplitCsr<double>& A = first ? fine : L.A;
      const int n = A.rows();
      L.dinv.resize(n);
      for (int i = 0; i < n; ++i) {
        const double d = A.dpos[i] >= 0 ? A.re.val[A.dpos[i]] : 0.0;
        if (!(d > 0) || !std::isfinite(d))
          throw SolverError("amg: diagonal entry " + std::to_string(i) + " of the level-" + std::to_string(levels.size() - 1) +
                            " matrix is not positive (" + std::to_string(d) + "): the system is not positive definite");
        L.dinv[i] = 1.0 / d;
      }
      round_values(A, L.S);
      if (!first) {
        L.x.assign(n, T(0));
        L.b.assign(n, T(0));
      }
      build_blocks(L, A);
      if (stalled || n <= opt.coarse_size || static_cast<int>(levels.size()) >= opt.max_levels) break;
      std::vector<int> sptr, scol, agg;
      std::vector<double> sval;
      int na = aggregate(A, opt.strength, sptr, scol, sval, agg);
      // Too few strong couplings at this threshold (weights of very different sizes): every
      // in-sheet coupling counts.
      if (na > 0.9 * n && opt.strength > 0) na = aggregate(A, 0.0, sptr, scol, sval, agg);
      if (na >= n || na == 0) break;  // nothing to coarsen (no in-sheet couplings)
      // Poor coarsening on a level small enough to factor densely: factor it instead (a badly
      // aggregated last level costs more iterations than the dense solve costs time).
      if (na > n / 2 && n <= kDenseLimit) break;
      L.r.assign(n, T(0));
      Csr<double> P = prolongator(n, na, sptr, scol, sval, agg);
      std::vector<int>().swap(scol);
      std::vector<double>().swap(sval);
      // Galerkin coarse operator R A P with R = P^T (P real, so P^T = P^H).
      Csr<double> R = transpose(P);
      Level C;
      C.A = galerkin(R, A, P);
      L.P = rounded(std::move(P));
      L.R = rounded(std::move(R));
      stalled = na > 0.9 * n;  // little gained: this coarse level is the last
      if (!first) keep_smoother_only(L);
      levels.push_back(std::move(C));
    }
    // Dense Cholesky of the coarsest level; if coarsening stalled above kDenseLimit unknowns, the
    // coarsest level gets symmetric Gauss-Seidel sweeps instead (still a symmetric preconditioner).
    Level& Lc = levels.back();
    const bool first = levels.size() == 1;
    const SplitCsr<double>& Ac = first ? fine : Lc.A;
    const int nc = Ac.rows();
    coarse_sweeps = 0;
    if (nc > kDenseLimit) {
      coarse_sweeps = 4;
      if (!first) keep_smoother_only(Lc);
      return;
    }
    coarse_dense = Block::Zero(nc, nc);
    for (int i = 0; i < nc; ++i) {
      int q = Ac.im.ptr[i];
      for (int k = Ac.re.ptr[i]; k < Ac.re.ptr[i + 1]; ++k) {
        const int j = Ac.re.col[k];
        coarse_dense(i, j) = compose(Ac.re.val[k], imag_at(Ac, i, j, q));
      }
    }
    coarse.compute(coarse_dense);
    if (!first) keep_smoother_only(Lc);
    if (coarse.info() != Eigen::Success)
      throw SolverError("amg: the coarsest " + std::to_string(nc) + "x" + std::to_string(nc) +
                        " matrix is not positive definite");
    coarse_dense = Block();
  }

  /// Aggregates of the strong-coupling graph (three passes: seeds with all-free neighbourhoods,
  /// then attach to the strongest aggregated neighbour, then leftovers group among themselves).
  /// Returns the number of aggregates; agg[i] is i's aggregate.
  int aggregate(const SplitCsr<double>& A, double strength, std::vector<int>& sptr,
                std::vector<int>& scol, std::vector<double>& sval, std::vector<int>& agg) const {
    const int n = A.rows();
    const double th2 = strength * strength;
    // The strong couplings of row i, in column order: emit(j, -a_ij). A coupling is strong when it
    // is a negative real number (no seam rotation: imaginary part below 1e-9 of it) and
    // |a_ij|^2 >= strength^2 a_ii a_jj.
    auto strong_row = [&](int i, auto&& emit) {
      int q = A.im.ptr[i];
      const double di = A.re.val[A.dpos[i]];
      for (int k = A.re.ptr[i]; k < A.re.ptr[i + 1]; ++k) {
        const int j = A.re.col[k];
        const double im = imag_at(A, i, j, q);
        if (j == i) continue;
        const double a = A.re.val[k];
        if (a < 0 && std::abs(im) <= 1e-9 * -a && a * a + im * im >= th2 * di * A.re.val[A.dpos[j]]) emit(j, -a);
      }
    };
    sptr.assign(n + 1, 0);
    for_row_chunks(n, [&](int, int lo, int hi) {
      for (int i = lo; i < hi; ++i) {
        int count = 0;
        strong_row(i, [&](int, double) { ++count; });
        sptr[i + 1] = count;
      }
    });
    for (int i = 0; i < n; ++i) sptr[i + 1] += sptr[i];
    scol.resize(sptr[n]);
    sval.resize(sptr[n]);
    for_row_chunks(n, [&](int, int lo, int hi) {
      for (int i = lo; i < hi; ++i) {
        int q = sptr[i];
        strong_row(i, [&](int j, double w) { scol[q] = j; sval[q] = w; ++q; });
      }
    });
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
  /// from a fixed pseudo-random start; in [1e-3, 2]. One pass per step: y = D_f^-1 A_f x and
  /// |y|^2 together (in chunked_sum's fixed chunks: the same for any number of threads), and no
  /// normalization (|y| / |x| is what is asked; 12 steps of a factor in [0, 2] cannot overflow).
  static double filtered_lambda_max(int n, const std::vector<int>& sptr, const std::vector<int>& scol,
                                    const std::vector<double>& sval) {
    std::vector<double> xv(n), yv(n), dsum(n, 0.0);
    double* x = xv.data();
    double* y = yv.data();
    const double den0 = chunked_sum(n, [&](int i) {
      double d = 0;
      for (int k = sptr[i]; k < sptr[i + 1]; ++k) d += sval[k];
      dsum[i] = d;
      x[i] = 1.0 + 0.5 * std::sin(12.9898 * i + 0.5);  // deterministic, not constant (A_f 1 = 0)
      return d > 0 ? x[i] * x[i] : 0.0;
    });
    double den = den0, lambda = 1.0;
    for (int it = 0; it < 12; ++it) {
      const double num = chunked_sum(n, [&](int i) {
        if (dsum[i] <= 0) { y[i] = 0; return 0.0; }
        double s = dsum[i] * x[i];
        for (int k = sptr[i]; k < sptr[i + 1]; ++k) s -= sval[k] * x[scol[k]];
        y[i] = s / dsum[i];
        return y[i] * y[i];
      });
      if (den == 0 || num == 0) return 1.0;
      lambda = std::sqrt(num / den);
      den = num;
      std::swap(x, y);
    }
    return std::min(2.0, std::max(lambda, 1e-3));
  }

  /// Smoothed prolongator P = (I - w D_f^-1 A_f) P0, with A_f the strong couplings lumped so
  /// that its rows sum to zero (P keeps the constant vector on every aggregate).
  Csr<double> prolongator(int n, int na, const std::vector<int>& sptr, const std::vector<int>& scol,
                          const std::vector<double>& sval, const std::vector<int>& agg) const {
    const double w = opt.jacobi_omega > 0 ? opt.jacobi_omega : 4.0 / (3.0 * filtered_lambda_max(n, sptr, scol, sval));
    // Row i into col/val (room for 1 + its strong couplings); returns its length.
    auto row = [&](int i, int* col, double* val) {
      int len = 0;
      double s = 0;
      for (int k = sptr[i]; k < sptr[i + 1]; ++k) s += sval[k];
      auto add = [&](int c, double v) {
        for (int q = 0; q < len; ++q)
          if (col[q] == c) { val[q] += v; return; }
        col[len] = c;
        val[len++] = v;
      };
      if (s <= 0 || w == 0) {
        add(agg[i], 1.0);
      } else {
        add(agg[i], 1.0 - w);
        for (int k = sptr[i]; k < sptr[i + 1]; ++k) add(agg[scol[k]], w * sval[k] / s);
      }
      // Sorted columns within the row (insertion sort: a handful of entries), zeros dropped.
      for (int a = 1; a < len; ++a)
        for (int b = a; b > 0 && col[b - 1] > col[b]; --b) {
          std::swap(col[b - 1], col[b]);
          std::swap(val[b - 1], val[b]);
        }
      int keep = 0;
      for (int q = 0; q < len; ++q)
        if (val[q] != 0) { col[keep] = col[q]; val[keep] = val[q]; ++keep; }
      return keep;
    };
    Csr<double> P;
    P.rows = n;
    P.cols = na;
    P.ptr.assign(n + 1, 0);
    int widest = 1;
    for (int i = 0; i < n; ++i) widest = std::max(widest, 1 + sptr[i + 1] - sptr[i]);
    // Two passes (lengths, then entries), each row computed the same way both times.
    for_row_chunks(n, [&](int, int lo, int hi) {
      std::vector<int> col(widest);
      std::vector<double> val(widest);
      for (int i = lo; i < hi; ++i) P.ptr[i + 1] = row(i, col.data(), val.data());
    });
    for (int i = 0; i < n; ++i) P.ptr[i + 1] += P.ptr[i];
    P.col.resize(P.ptr[n]);
    P.val.resize(P.ptr[n]);
    for_row_chunks(n, [&](int, int lo, int hi) {
      std::vector<int> col(widest);
      std::vector<double> val(widest);
      for (int i = lo; i < hi; ++i) {
        const int len = row(i, col.data(), val.data());
        std::copy(col.begin(), col.begin() + len, P.col.begin() + P.ptr[i]);
        std::copy(val.begin(), val.begin() + len, P.val.begin() + P.ptr[i]);
      }
    });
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
  impl_->build_fine(A);
  impl_->build_levels();
}

template <class T>
void AmgSolver<T>::setup(Mat&& A) {
  impl_->build_fine(A);
  Mat().swap(A);  // the hierarchy has its own copy (`fine`)
  impl_->build_levels();
}

template <class T>
void AmgSolver<T>::setup_real(const RealMat& A) {
  impl_->build_fine(A);
  impl_->build_levels();
}

template <class T>
void AmgSolver<T>::setup_real(RealMat&& A) {
  impl_->build_fine(A);
  RealMat().swap(A);
  impl_->build_levels();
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
  Vec r(n), z(n), p(n), q(n), x(n);  // no copy of b: r starts as b, the caller's B gives it back
  const std::vector<int>& perm = s.perm;
  for (int col = 0; col < B.cols(); ++col) {
    // Work in the internal order; the caller's order on the way in and out.
    for (int i = 0; i < n; ++i) r[i] = B(perm[i], col);
    if (X0) for (int i = 0; i < n; ++i) x[i] = (*X0)(perm[i], col);
    else x.setZero();
    const double bnorm = r.norm();
    CgReport rep;
    if (bnorm == 0) {
      x.setZero();
      rep.converged = true;
    } else {
      if (X0) {
        spmv(A, x.data(), q.data());
        r -= q;
      }
      const double target = cg.tolerance * bnorm;
      double rnorm = r.norm();
      int it = 0;
      if (rnorm > target) {
        s.vcycle(0, r.data(), z.data());
        p = z;
        double rz = re(r.dot(z));
        // x += alpha p is done in the pass that updates p (or at the end): one pass less.
        for (; it < cg.max_iterations; ++it) {
          const double pq = spmv_dot(A, p.data(), q.data());  // q = A p and p^H q in one pass
          if (!(pq > 0)) break;  // breakdown: not positive definite (or exactly converged)
          const double alpha = rz / pq;
          // r -= alpha q; |r|^2, in one pass
          const double rr = chunked_sum(n, [&](int i) {
            r[i] -= alpha * q[i];
            return mag2(r[i]);
          });
          auto advance_x = [&] {
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
            for (int i = 0; i < n; ++i) x[i] += alpha * p[i];
          };
          rnorm = std::sqrt(rr);
          if (progress_installed()) {
            // Done so far: the share of the residual reduction to the target (log scale), over
            // the columns.
            const double f = std::log(rnorm / bnorm) / std::log(cg.tolerance);
            progress_fraction((col + std::clamp(std::isfinite(f) ? f : 0.0, 0.0, 1.0)) / B.cols());
            progress_detail("AMG-CG iteration " + std::to_string(it + 1));
          }
          if (rnorm <= target || it + 1 == cg.max_iterations) {
            advance_x();
            if (rnorm <= target) { ++it; break; }
            continue;
          }
          s.vcycle(0, r.data(), z.data());
          const double rz2 = chunked_sum(n, [&](int i) { return re(conj_(r[i]) * z[i]); });
          const double beta = rz2 / rz;
          // x += alpha p with the old p, then p = z + beta p
#pragma omp parallel for schedule(static) if (n >= kParallelRows)
          for (int i = 0; i < n; ++i) {
            x[i] += alpha * p[i];
            p[i] = z[i] + beta * p[i];
          }
          rz = rz2;
        }
      }
      spmv(A, x.data(), q.data());
      for (int i = 0; i < n; ++i) q[i] = B(perm[i], col) - q[i];
      rep.iterations = it;
      rep.relative_residual = q.norm() / bnorm;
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

template <class T>
void AmgSolver<T>::release_levels() {
  Impl& s = *impl_;
  if (s.levels.empty()) return;
  s.released_description = description();
  std::vector<typename Impl::Level>().swap(s.levels);
  s.coarse = Eigen::LLT<Block>();
  s.coarse_dense = Block();
}

template <class T> int AmgSolver<T>::levels() const { return static_cast<int>(impl_->levels.size()); }
template <class T> std::vector<int> AmgSolver<T>::level_sizes() const {
  std::vector<int> v;
  for (const auto& L : impl_->levels) v.push_back(L.rows());
  return v;
}
template <class T> double AmgSolver<T>::operator_complexity() const {
  double total = 0;
  for (const auto& L : impl_->levels) total += static_cast<double>(impl_->level_nnz(L));
  return impl_->fine_nnz ? total / static_cast<double>(impl_->fine_nnz) : 0;
}
template <class T> double AmgSolver<T>::bytes() const {
  double b = impl_->fine.bytes();
  for (const auto& L : impl_->levels)
    b += (&L == &impl_->levels.front() ? (L.S.re.val.size() + L.S.im.val.size()) * sizeof(float) : L.S.bytes()) + L.P.bytes() + L.R.bytes() + L.dinv.size() * (sizeof(double) + sizeof(int)) +
         static_cast<double>(L.x.size() + L.b.size() + L.r.size() + L.xold.size()) * sizeof(T);
  if (!impl_->levels.empty() && impl_->coarse_sweeps == 0) {
    const double nc = impl_->levels.back().rows();
    b += nc * nc * sizeof(T);
  }
  return b;
}
template <class T> std::string AmgSolver<T>::description() const {
  if (impl_->levels.empty() && !impl_->released_description.empty()) return impl_->released_description;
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
