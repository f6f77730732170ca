#include "orbifold/embeddings/glued_system.h"
#include <algorithm>
#include <cmath>
#include <complex>
#include "orbifold/core/errors.h"

namespace orb {

std::vector<int> cut_corner_copies(const CutMesh& cut, const TriMesh& mesh) {
  const int nf = mesh.num_faces();
  ORB_ASSERT(cut.F.rows() == nf, "cut mesh and mesh have different face counts");
  std::vector<int> cc(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) {
      const int j = cut.flipped[f] ? (c == 0 ? 0 : 3 - c) : c;
      cc[3 * f + c] = cut.F(f, j);
      ORB_ASSERT(cut.orig[cc[3 * f + c]] == mesh.F(f, c), "corner map");
    }
  return cc;
}

std::vector<int> identity_corner_copies(const TriMesh& mesh) {
  const int nf = mesh.num_faces();
  std::vector<int> cc(3 * static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) cc[3 * f + c] = mesh.F(f, c);
  return cc;
}

LinearSystem::Form choose_glued_form(const ConstraintFrames& fr, const CopyMaps& copies, bool decouple,
                                     bool complex_ok) {
  if (!decouple || fr.n == 0) return LinearSystem::Form::Whole;
  bool diagonal = true, rotation = fr.n % 2 == 0;
  for (int a : fr.axis) diagonal = diagonal && a >= 0;
  for (size_t v = 0; v < fr.k.size() && rotation; ++v)
    rotation = fr.k[v] == 0 ||
               (fr.k[v] == 2 && fr.offset[v] % 2 == 0 && (fr.P[v] - Eigen::Matrix2d::Identity()).norm() < 1e-15);
  const double tol = 1e-14;
  for (int c = 0; c < copies.size() && (diagonal || rotation); ++c) {
    if (fr.k[copies.vertex[c]] == 0) continue;
    const Eigen::Matrix2d& A = copies.A[c];
    if (std::abs(A(0, 1)) > tol || std::abs(A(1, 0)) > tol) diagonal = false;
    if (std::abs(A(0, 0) - A(1, 1)) > tol || std::abs(A(0, 1) + A(1, 0)) > tol) rotation = false;
  }
  if (diagonal) return LinearSystem::Form::Split;
  if (rotation && complex_ok) return LinearSystem::Form::Complex;
  return LinearSystem::Form::Whole;
}

namespace {

/// Sorted neighbourhoods {w} + neighbours of w, restricted to vertices with has(x), in CSR.
template <class Has>
void neighbourhoods(const EdgeTopology& topo, int nv, Has&& has, std::vector<int>& nb_start, std::vector<int>& nb_vert) {
  nb_start.assign(nv + 1, 0);
  nb_vert.clear();
  nb_vert.reserve(static_cast<size_t>(topo.vert_edge.size()) + nv);
  std::vector<int> tmp;
  for (int w = 0; w < nv; ++w) {
    if (has(w)) {
      tmp.assign(1, w);
      for (int i = topo.vert_edge_start[w]; i < topo.vert_edge_start[w + 1]; ++i) {
        const int e = topo.vert_edge[i];
        const int x = topo.edge_v[e][0] == w ? topo.edge_v[e][1] : topo.edge_v[e][0];
        if (has(x)) tmp.push_back(x);
      }
      std::sort(tmp.begin(), tmp.end());
      nb_vert.insert(nb_vert.end(), tmp.begin(), tmp.end());
    }
    nb_start[w + 1] = static_cast<int>(nb_vert.size());
  }
}

/// A scalar system over the vertices with idx[v] >= 0 (one unknown each, idx increasing with v):
/// column idx[w] holds rows idx[x] for x in {w} and w's neighbours, sorted, written straight into
/// the matrix. Each contribution (a, b, w) adds w coef(a, a) at (va, va) and -w coef(a, b) at (va, vb).
template <class S, class Coef>
Eigen::SparseMatrix<S, Eigen::ColMajor, int> assemble_scalar(const GluedEquations& eq, const CopyMaps& copies,
                                                             const std::vector<int>& idx, int m, Coef&& coef) {
  const int nv = static_cast<int>(idx.size());
  const EdgeTopology& topo = eq.topo;
  auto other = [&](int e, int w) { return topo.edge_v[e][0] == w ? topo.edge_v[e][1] : topo.edge_v[e][0]; };
  Eigen::SparseMatrix<S, Eigen::ColMajor, int> M(m, m);
  int* outer = M.outerIndexPtr();
  outer[0] = 0;
  for (int w = 0; w < nv; ++w) {
    if (idx[w] < 0) continue;
    int n = 1;
    for (int i = topo.vert_edge_start[w]; i < topo.vert_edge_start[w + 1]; ++i) n += idx[other(topo.vert_edge[i], w)] >= 0;
    outer[idx[w] + 1] = n;
  }
  for (int c = 0; c < m; ++c) outer[c + 1] += outer[c];
  M.resizeNonZeros(static_cast<Eigen::Index>(outer[m]));
  int* inner = M.innerIndexPtr();
  S* val = M.valuePtr();
  std::vector<int> diag(static_cast<size_t>(m));  // position of (c, c)
  for (int w = 0; w < nv; ++w) {
    if (idx[w] < 0) continue;
    int* const b = inner + outer[idx[w]];
    int* e = b;
    *e++ = idx[w];
    for (int i = topo.vert_edge_start[w]; i < topo.vert_edge_start[w + 1]; ++i) {
      const int x = other(topo.vert_edge[i], w);
      if (idx[x] >= 0) *e++ = idx[x];
    }
    std::sort(b, e);
    diag[static_cast<size_t>(idx[w])] = static_cast<int>(std::lower_bound(b, e, idx[w]) - inner);
  }
  std::fill(val, val + outer[m], S(0));
  auto slot = [&](int row, int col) {
    const int* b = inner + outer[col];
    const int* e = inner + outer[col + 1];
    const int* it = std::lower_bound(b, e, row);
    ORB_ASSERT(it != e && *it == row, "matrix pattern misses a mesh edge");
    return static_cast<int>(it - inner);
  };
  const std::vector<int>& orig = copies.vertex;
  for_each_contribution(eq.W, eq.corner_copy, [&](int a, int b, double w) {
    const int ra = idx[orig[a]];
    if (ra < 0) return;
    val[diag[static_cast<size_t>(ra)]] += w * coef(a, a);
    const int rb = idx[orig[b]];
    if (rb < 0) return;
    val[slot(ra, rb)] -= w * coef(a, b);
  });
  return M;
}

/// The real n x n system (form Whole): direct CSC assembly on the vertex-adjacency pattern (no
/// triplet sort): column (w, j) holds rows (v, i) for v in {w} + neighbours of w with unknowns.
SpMat assemble_whole(const GluedEquations& eq, const ConstraintFrames& fr, const CopyMaps& copies) {
  const std::vector<int>& k = fr.k;
  const std::vector<int>& offset = fr.offset;
  const std::vector<Eigen::Matrix2d>& B = copies.B;
  const int n = fr.n;
  const int nv = fr.num_vertices();
  std::vector<int> nb_start, nb_vert, nb_row;
  neighbourhoods(eq.topo, nv, [&](int x) { return k[x] > 0; }, nb_start, nb_vert);
  nb_row.resize(nb_vert.size());
  for (int w = 0; w < nv; ++w) {
    int rows = 0;
    for (int q = nb_start[w]; q < nb_start[w + 1]; ++q) { nb_row[q] = rows; rows += k[nb_vert[q]]; }
  }
  SpMat K(n, n);
  std::vector<int> colptr(n + 1, 0);
  for (int w = 0; w < nv; ++w) {
    if (k[w] == 0) continue;
    int rows = 0;
    for (int q = nb_start[w]; q < nb_start[w + 1]; ++q) rows += k[nb_vert[q]];
    for (int j = 0; j < k[w]; ++j) colptr[offset[w] + j + 1] = rows;
  }
  for (int c = 0; c < n; ++c) colptr[c + 1] += colptr[c];
  K.resizeNonZeros(colptr[n]);
  int* outer = K.outerIndexPtr();
  int* inner = K.innerIndexPtr();
  double* val = K.valuePtr();
  for (int c = 0; c <= n; ++c) outer[c] = colptr[c];
  for (int w = 0; w < nv; ++w) {
    if (k[w] == 0) continue;
    for (int j = 0; j < k[w]; ++j) {
      int pos = colptr[offset[w] + j];
      for (int q = nb_start[w]; q < nb_start[w + 1]; ++q)
        for (int i = 0; i < k[nb_vert[q]]; ++i) inner[pos++] = offset[nb_vert[q]] + i;
    }
  }
  std::fill(val, val + colptr[n], 0.0);
  auto slot = [&](int row_vertex, int col_vertex) {
    // Row offset of row_vertex's block within col_vertex's columns.
    const int* b = nb_vert.data() + nb_start[col_vertex];
    const int* e = nb_vert.data() + nb_start[col_vertex + 1];
    const int* it = std::lower_bound(b, e, row_vertex);
    ORB_ASSERT(it != e && *it == row_vertex, "matrix pattern misses a mesh edge");
    return nb_row[it - nb_vert.data()];
  };
  const std::vector<int>& orig = copies.vertex;
  for_each_contribution(eq.W, eq.corner_copy, [&](int a, int b, double w) {
    const int va = orig[a], vb = orig[b];
    if (k[va] == 0) return;
    const Eigen::Matrix2d BaBa = B[a].transpose() * B[a];
    const int s_aa = slot(va, va);
    for (int j = 0; j < k[va]; ++j)
      for (int i = 0; i < k[va]; ++i) val[colptr[offset[va] + j] + s_aa + i] += w * BaBa(i, j);
    if (k[vb] == 0) return;
    const Eigen::Matrix2d BaBb = B[a].transpose() * B[b];
    const int s_ab = slot(va, vb);
    for (int j = 0; j < k[vb]; ++j)
      for (int i = 0; i < k[va]; ++i) val[colptr[offset[vb] + j] + s_ab + i] -= w * BaBb(i, j);
  });
  return K;
}

}  // namespace

LinearSystem assemble_glued_matrix(const GluedEquations& eq, const ConstraintFrames& fr, const CopyMaps& copies,
                                   LinearSystem::Form form) {
  ORB_ASSERT(eq.W.rows() * 3 == static_cast<Eigen::Index>(eq.corner_copy.size()), "corner_copy is not 3 #F");
  const std::vector<Eigen::Matrix2d>& B = copies.B;
  LinearSystem sys;
  sys.form = form;
  const int nv = fr.num_vertices();
  if (form == LinearSystem::Form::Whole) {
    take_matrix(sys.K, assemble_whole(eq, fr, copies));
    return sys;
  }
  if (form == LinearSystem::Form::Complex) {
    std::vector<int> idx(nv, -1);
    for (int v = 0; v < nv; ++v) {
      ORB_ASSERT(fr.k[v] == 0 || fr.k[v] == 2, "complex form needs free pairs");
      if (fr.k[v] == 2) idx[v] = fr.offset[v] / 2;
    }
    std::vector<std::complex<double>> z(B.size());
    for (size_t c = 0; c < B.size(); ++c) z[c] = {B[c](0, 0), B[c](1, 0)};
    take_matrix(sys.H, assemble_scalar<std::complex<double>>(eq, copies, idx, fr.n / 2,
                                                             [&](int a, int b) { return std::conj(z[a]) * z[b]; }));
    return sys;
  }
  // Split: per vertex the frame column along x and along y.
  std::vector<int> col[2] = {std::vector<int>(nv, -1), std::vector<int>(nv, -1)};
  std::vector<int> idx[2] = {col[0], col[1]};
  for (int v = 0; v < nv; ++v)
    for (int i = 0; i < fr.k[v]; ++i) {
      const int ax = fr.axis[fr.offset[v] + i];
      ORB_ASSERT(ax == 0 || ax == 1, "split form needs axis-aligned unknowns");
      col[ax][v] = i;
      idx[ax][v] = static_cast<int>((ax == 0 ? sys.xs : sys.ys).size());
      (ax == 0 ? sys.xs : sys.ys).push_back(fr.offset[v] + i);
    }
  const std::vector<int>& orig = copies.vertex;
  auto component = [&](int ax) {
    return assemble_scalar<double>(eq, copies, idx[ax], static_cast<int>((ax == 0 ? sys.xs : sys.ys).size()),
                                   [&](int a, int b) {
                                     return B[a].col(col[ax][orig[a]]).dot(B[b].col(col[ax][orig[b]]));
                                   });
  };
  take_matrix(sys.Kx, component(0));
  // Identical when every vertex has both unknowns and the two matrices agree entry by entry.
  bool both = sys.xs.size() == sys.ys.size();
  for (int v = 0; v < nv && both; ++v) both = (col[0][v] >= 0) == (col[1][v] >= 0);
  take_matrix(sys.Ky, component(1));
  if (both) {
    const double diff = (sys.Kx - sys.Ky).norm(), ref = sys.Kx.norm();
    sys.identical = diff <= 1e-14 * ref;
    if (sys.identical) release_matrix(sys.Ky);
  }
  return sys;
}

Eigen::VectorXd assemble_glued_rhs(const GluedEquations& eq, const ConstraintFrames& fr, const CopyMaps& copies) {
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(fr.n);
  const std::vector<int>& orig = copies.vertex;
  for_each_contribution(eq.W, eq.corner_copy, [&](int a, int b, double w) {
    const int va = orig[a];
    if (fr.k[va] == 0) return;
    const Eigen::Vector2d r = w * (copies.B[a].transpose() * (copies.b[b] - copies.b[a]));
    for (int i = 0; i < fr.k[va]; ++i) rhs[fr.offset[va] + i] += r[i];
  });
  return rhs;
}

RowMat2d reconstruct_copies(const ConstraintFrames& fr, const CopyMaps& copies, const Eigen::VectorXd& z) {
  ORB_ASSERT(z.size() == fr.n, "reconstruct: z is not of length n");
  const int nc = copies.size();
  RowMat2d uv(nc, 2);
  for (int c = 0; c < nc; ++c) {
    const int v = copies.vertex[c];
    Eigen::Vector2d u = copies.b[c];
    for (int i = 0; i < fr.k[v]; ++i) u += copies.B[c].col(i) * z[fr.offset[v] + i];
    uv.row(c) = u.transpose();
  }
  return uv;
}

Eigen::VectorXd unknowns_from_positions(const ConstraintFrames& fr, const std::vector<Eigen::Vector2d>& u) {
  ORB_ASSERT(static_cast<int>(u.size()) == fr.num_vertices(), "one position per vertex");
  Eigen::VectorXd z(fr.n);
  for (int v = 0; v < fr.num_vertices(); ++v)
    for (int i = 0; i < fr.k[v]; ++i) z[fr.offset[v] + i] = fr.P[v].col(i).dot(u[v] - fr.q[v]);
  return z;
}

}  // namespace orb
