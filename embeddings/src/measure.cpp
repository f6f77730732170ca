#include "orbifold/embeddings/measure.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include "orbifold/core/distortion.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/orient2d.h"

namespace orb {

double tile_diameter(const Tile& t) {
  double diam = 0;
  for (const auto& a : t.vertices)
    for (const auto& b : t.vertices) diam = std::max(diam, (a.pos - b.pos).norm());
  return diam;
}

double glued_harmonic_residual(const GluedEquations& eq, const ConstraintFrames& fr,
                               const std::vector<Eigen::Matrix2d>& A, const std::vector<int>& copy_vertex,
                               const RowMat2d& uv, double scale) {
  const int nv = fr.num_vertices();
  std::vector<Eigen::Vector2d> acc(nv, Eigen::Vector2d::Zero());
  std::vector<double> wsum(nv, 0.0);
  std::vector<Eigen::Matrix2d> At(A.size());
  for (size_t c = 0; c < A.size(); ++c) At[c] = A[c].transpose();
  for_each_contribution(eq.W, eq.corner_copy, [&](int a, int b, double w) {
    const int va = copy_vertex[a];
    if (fr.k[va] == 0) return;
    acc[va] += w * (At[a] * (Eigen::Vector2d(uv.row(b)) - Eigen::Vector2d(uv.row(a))));
    wsum[va] += std::abs(w);
  });
  double res = 0;
  for (int v = 0; v < nv; ++v) {
    if (fr.k[v] == 0) continue;
    const Eigen::VectorXd rv = fr.P[v].leftCols(fr.k[v]).transpose() * acc[v];
    res = std::max(res, rv.norm() / (wsum[v] * scale));
  }
  return res;
}

double collapsed_area_bound(double scale) {
  const double u = std::numeric_limits<double>::epsilon() * scale;
  return 1e4 * u * u;
}

FaceOrientation face_orientation(const RowMat3i& F, const RowMat2d& uv, double scale) {
  FaceOrientation o;
  const double min_det = collapsed_area_bound(scale);
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = uv.row(F(f, 0)), b = uv.row(F(f, 1)), c = uv.row(F(f, 2));
    o.total_area += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    switch (classify_triangle(a, b, c, min_det)) {
      case TriangleOrientation::Positive: break;
      case TriangleOrientation::Collapsed: o.collapsed_ids.push_back(f); break;
      case TriangleOrientation::Degenerate: o.degenerate_ids.push_back(f); break;
      case TriangleOrientation::Flipped: o.flipped_ids.push_back(f); break;
    }
  }
  o.flipped = static_cast<int>(o.flipped_ids.size());
  o.degenerate = static_cast<int>(o.degenerate_ids.size());
  o.collapsed = static_cast<int>(o.collapsed_ids.size());
  return o;
}

FaceDistortion face_conformal_distortion(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv,
                                         const RowMat3i& Fuv) {
  ORB_ASSERT(F3.rows() == Fuv.rows(), "3D and plane faces differ in number");
  return face_conformal_distortion(face_jacobians(face_jacobian_bases(V, F3), uv, Fuv), face_areas(V, F3));
}

FaceDistortion face_conformal_distortion(const std::vector<Eigen::Matrix2d>& J, const Eigen::VectorXd& area3) {
  ORB_ASSERT(static_cast<Eigen::Index>(J.size()) == area3.size(), "Jacobians and areas differ in number");
  FaceDistortion d;
  d.per_face.resize(area3.size());
  double wsum = 0, mean = 0, mx = 0;
  for (Eigen::Index f = 0; f < area3.size(); ++f) {
    const double k = conformal_distortion(J[f]);
    d.per_face[f] = k;
    mx = std::max(mx, k);
    if (std::isfinite(k)) { mean += area3[f] * k; wsum += area3[f]; }
  }
  d.mean = wsum > 0 ? mean / wsum : 0;
  d.max = mx;
  return d;
}

RowMat3i faces_in_mesh_ids(const CutMesh& cut) {
  const RowMat3i& F = cut.F;
  RowMat3i F3(F.rows(), 3);
  for (int f = 0; f < F.rows(); ++f)
    for (int j = 0; j < 3; ++j) F3(f, j) = cut.orig[F(f, j)];
  return F3;
}

Residuals orbifold_residuals(const OrbifoldCut& oc, const GluedEquations& eq, const ConstraintFrames& fr,
                             const RowMat2d& uv, const Tile& t, const Eigen::Matrix2d& D) {
  const double diam = tile_diameter(t);
  Residuals res;
  for (const SeamPair& sp : oc.seams) {
    const Isometry g = conjugate(sp.g, D);
    for (size_t i = 0; i < sp.a.size(); ++i) {
      const Eigen::Vector2d ua = uv.row(sp.a[i]), ub = uv.row(sp.b[i]);
      res.twin = std::max(res.twin, (ub - g(ua)).norm());
    }
  }
  for (int c = 0; c < oc.cut.num_vertices(); ++c)
    if (oc.kind[oc.cut.orig[c]] == VertexKind::Fixed)
      res.fixed = std::max(res.fixed, (Eigen::Vector2d(uv.row(c)) - t.vertices[oc.tile_vertex[c]].pos).norm());
  for (const MirrorSide& ms : oc.mirrors) {
    const Eigen::Vector2d p = D * ms.point, d = (D * ms.dir).normalized();
    const Eigen::Vector2d nrm(-d.y(), d.x());
    for (int c : ms.vertices) res.mirror = std::max(res.mirror, std::abs(nrm.dot(Eigen::Vector2d(uv.row(c)) - p)));
  }
  std::vector<Eigen::Matrix2d> A(oc.cut.num_vertices());
  for (int c = 0; c < oc.cut.num_vertices(); ++c) A[c] = conjugate(oc.copy_map[c], D).A;
  res.harmonic = glued_harmonic_residual(eq, fr, A, oc.cut.orig, uv, diam);
  double total = 0;
  const RowMat3i& F = oc.cut.F;
  for (int f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d a = uv.row(F(f, 0)), b = uv.row(F(f, 1)), c = uv.row(F(f, 2));
    total += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  }
  const double tile_area = t.area();
  res.area = std::abs(total - tile_area) / tile_area;
  return res;
}

}  // namespace orb
