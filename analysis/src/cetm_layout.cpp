#include "orbifold/analysis/cetm_layout.h"
#include <algorithm>
#include <cmath>
#include <complex>
#include <deque>
#include <unordered_map>
#include <Eigen/Dense>
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/frames.h"
#include "orbifold/embeddings/measure.h"

namespace orb {
namespace {

using cplx = std::complex<double>;

/// Breadth-first development of the cut disk (positions before the fit to the tile).
RowMat2d develop(const CetmProblem& p, const Eigen::VectorXd& u, const CutMesh& cut) {
  const int nf = static_cast<int>(cut.F.rows()), nc = cut.num_vertices();
  const CetmAngles ang = cetm_angles(p, u);
  // New lambda of every side, shifted by one global constant (lengths <= 1, same scale everywhere).
  RowMat3dA lam(nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) lam(f, k) = p.lambda(f, k) + u[p.F(f, (k + 1) % 3)] + u[p.F(f, (k + 2) % 3)];
  const double shift = nf ? lam.maxCoeff() : 0.0;
  // Mesh corner of every cut corner.
  auto mesh_corner = [&](int f, int k) {
    const int v = cut.orig[cut.F(f, k)];
    for (int j = 0; j < 3; ++j)
      if (p.F(f, j) == v) return j;
    ORB_ASSERT(false, "CETM layout: cut face does not match the mesh face");
    return 0;
  };
  auto length_opposite = [&](int f, int k) { return std::exp(0.5 * (lam(f, mesh_corner(f, k)) - shift)); };
  std::unordered_map<long long, int> half_edge;
  half_edge.reserve(static_cast<size_t>(nf) * 3);
  auto key = [nc](int a, int b) { return static_cast<long long>(a) * nc + b; };
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) half_edge[key(cut.F(f, k), cut.F(f, (k + 1) % 3))] = f;
  RowMat2d X = RowMat2d::Zero(nc, 2);
  std::vector<char> placed(nc, 0), done(nf, 0);
  if (nf == 0) return X;
  {  // first face: corner 0 at the origin, corner 1 on the x axis
    const int a = cut.F(0, 0), b = cut.F(0, 1), c = cut.F(0, 2);
    const double lab = length_opposite(0, 2), lac = length_opposite(0, 1), alpha = ang.angle(0, mesh_corner(0, 0));
    X.row(a) << 0, 0;
    X.row(b) << lab, 0;
    X.row(c) << lac * std::cos(alpha), lac * std::sin(alpha);
    placed[a] = placed[b] = placed[c] = 1;
  }
  std::deque<int> queue{0};
  done[0] = 1;
  int reached = 1;
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (int k = 0; k < 3; ++k) {
      const int pk = cut.F(f, k), qk = cut.F(f, (k + 1) % 3);
      const auto it = half_edge.find(key(qk, pk));
      if (it == half_edge.end() || done[it->second]) continue;
      const int g = it->second;
      done[g] = 1;
      ++reached;
      queue.push_back(g);
      // In g the edge runs p -> q = pk... find the corner of g at which the unplaced vertex sits.
      for (int m = 0; m < 3; ++m) {
        const int a = cut.F(g, m), b = cut.F(g, (m + 1) % 3), r = cut.F(g, (m + 2) % 3);
        if (!placed[a] || !placed[b] || placed[r]) continue;
        const Eigen::Vector2d pa = X.row(a).transpose(), pb = X.row(b).transpose();
        const Eigen::Vector2d dir = (pb - pa).normalized();
        const double alpha = ang.angle(g, mesh_corner(g, m));
        const double lar = length_opposite(g, (m + 1) % 3);
        const Eigen::Vector2d rot(std::cos(alpha) * dir.x() - std::sin(alpha) * dir.y(),
                                  std::sin(alpha) * dir.x() + std::cos(alpha) * dir.y());
        X.row(r) = (pa + lar * rot).transpose();
        placed[r] = 1;
      }
    }
  }
  if (reached != nf) throw InternalError("CETM layout: the cut disk is not connected across its edges");
  return X;
}

}  // namespace

CetmLayout cetm_layout(const CetmProblem& p, const Eigen::VectorXd& u, const OrbifoldCut& oc,
                       const WallpaperGroup& group) {
  ORB_ASSERT(p.F.rows() == oc.cut.F.rows(), "CETM layout: problem and cut have different faces");
  const RowMat2d X = develop(p, u, oc.cut);
  const int nc = oc.cut.num_vertices();
  std::vector<Eigen::Vector2d> tp, xp;
  for (int c = 0; c < nc; ++c)
    if (oc.tile_vertex[c] >= 0) {
      tp.push_back(oc.tile.vertices.at(oc.tile_vertex[c]).pos);
      xp.push_back(X.row(c).transpose());
    }
  ORB_ASSERT(tp.size() >= 3, "CETM layout: fewer than three tile-vertex copies");
  const int n = static_cast<int>(tp.size());
  CetmLayout L;
  Eigen::Matrix2d lin;  // uv = lin (x - x0)
  Eigen::Vector2d x0;
  if (group.moduli == 0) {
    // Similarity x = a t + b (complex least squares), then uv = (x - b) / a.
    cplx tm = 0, xm = 0;
    for (int i = 0; i < n; ++i) {
      tm += cplx(tp[i].x(), tp[i].y());
      xm += cplx(xp[i].x(), xp[i].y());
    }
    tm /= double(n);
    xm /= double(n);
    cplx num = 0;
    double den = 0;
    for (int i = 0; i < n; ++i) {
      const cplx dt = cplx(tp[i].x(), tp[i].y()) - tm, dx = cplx(xp[i].x(), xp[i].y()) - xm;
      num += std::conj(dt) * dx;
      den += std::norm(dt);
    }
    const cplx a = num / den, b = xm - a * tm, ia = 1.0 / a;
    lin << ia.real(), -ia.imag(), ia.imag(), ia.real();
    x0 << b.real(), b.imag();
  } else {
    // Affine x = M t + b; M = R P (polar); uv = R^T (x - b) / s with s = sqrt(det P), D = P / s.
    Eigen::MatrixXd A(n, 3), B(n, 2);
    for (int i = 0; i < n; ++i) {
      A.row(i) << tp[i].x(), tp[i].y(), 1;
      B.row(i) = xp[i].transpose();
    }
    const Eigen::MatrixXd S = A.colPivHouseholderQr().solve(B);  // 3 by 2
    const Eigen::Matrix2d M = S.topRows(2).transpose();
    x0 = S.row(2).transpose();
    if (!(M.determinant() > 0)) throw InternalError("CETM layout: the fit to the tile reverses orientation");
    Eigen::JacobiSVD<Eigen::Matrix2d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Matrix2d R = svd.matrixU() * svd.matrixV().transpose();
    const Eigen::Matrix2d P = svd.matrixV() * svd.singularValues().asDiagonal() * svd.matrixV().transpose();
    const double s = std::sqrt(P.determinant());
    L.shape_map = P / s;
    lin = R.transpose() / s;
  }
  ORB_ASSERT(lin.determinant() > 0, "CETM layout: the map to the tile reverses orientation");
  L.uv.resize(nc, 2);
  for (int c = 0; c < nc; ++c) L.uv.row(c) = (lin * (X.row(c).transpose() - x0)).transpose();
  L.tile = mapped_tile(oc.tile, L.shape_map);
  const double diam = std::max(tile_diameter(L.tile), 1e-300);
  auto at = [&](int c) { return Eigen::Vector2d(L.uv.row(c).transpose()); };
  for (int c = 0; c < nc; ++c)
    if (oc.tile_vertex[c] >= 0)
      L.corner_residual = std::max(L.corner_residual, (at(c) - L.tile.vertices[oc.tile_vertex[c]].pos).norm() / diam);
  for (const SeamPair& sp : oc.seams) {
    const Isometry& g = L.tile.sides.at(sp.side).g;
    for (size_t i = 0; i < sp.a.size(); ++i)
      L.seam_residual = std::max(L.seam_residual, (at(sp.b[i]) - g(at(sp.a[i]))).norm() / diam);
  }
  for (const MirrorSide& ms : oc.mirrors) {
    const Eigen::Vector2d pt = L.shape_map * ms.point, d = (L.shape_map * ms.dir).normalized();
    for (int c : ms.vertices) {
      const Eigen::Vector2d w = at(c) - pt;
      L.mirror_residual = std::max(L.mirror_residual, std::abs(d.x() * w.y() - d.y() * w.x()) / diam);
    }
  }
  return L;
}

}  // namespace orb
