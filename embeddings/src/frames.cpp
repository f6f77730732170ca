#include "orbifold/embeddings/frames.h"
#include <cmath>
#include <map>
#include <string>
#include "orbifold/core/errors.h"

namespace orb {

namespace {
/// nv vertices, every one fixed at the origin (no unknowns yet).
ConstraintFrames fixed_at_origin(int nv) {
  ConstraintFrames fr;
  fr.k.assign(nv, 0);
  fr.offset.assign(nv, -1);
  fr.P.assign(nv, Eigen::Matrix2d::Zero());
  fr.q.assign(nv, Eigen::Vector2d::Zero());
  return fr;
}
void set_axes(ConstraintFrames& fr) {
  fr.axis.assign(fr.n, -1);
  for (int v = 0; v < fr.num_vertices(); ++v)
    for (int i = 0; i < fr.k[v]; ++i) {
      const Eigen::Vector2d d = fr.P[v].col(i);
      fr.axis[fr.offset[v] + i] = std::abs(d.y()) < 1e-15 ? 0 : std::abs(d.x()) < 1e-15 ? 1 : -1;
    }
}
}  // namespace

bool ConstraintFrames::same_directions(const ConstraintFrames& o) const {
  if (k != o.k) return false;
  for (size_t v = 0; v < P.size(); ++v)
    if ((P[v] - o.P[v]).norm() >= 1e-12) return false;
  return true;
}

Isometry conjugate(const Isometry& g, const Eigen::Matrix2d& D) { return Isometry{D * g.A * D.inverse(), D * g.t}; }

Tile mapped_tile(const Tile& tile, const Eigen::Matrix2d& D) {
  Tile t = tile;
  const Eigen::Matrix2d Di = D.inverse();
  for (auto& v : t.vertices) v.pos = D * v.pos;
  for (auto& s : t.sides) s.g = Isometry{D * s.g.A * Di, D * s.g.t};
  return t;
}

ConstraintFrames orbifold_frames(const OrbifoldCut& oc, int nv, const Eigen::Matrix2d& D) {
  ORB_ASSERT(static_cast<int>(oc.kind.size()) == nv && static_cast<int>(oc.reference_copy.size()) == nv,
             "orbifold_frames: vertex count does not match the cut");
  ConstraintFrames fr = fixed_at_origin(nv);
  const Tile t = mapped_tile(oc.tile, D);
  // Pins by mesh vertex.
  std::map<int, std::vector<Eigen::Vector2d>> pin_dirs;  // the few pinned vertices
  for (const Pin& p : t.pins) {
    auto it = oc.role_vertex.find(p.role);
    ORB_ASSERT(it != oc.role_vertex.end(), "pin role has no vertex");
    for (const auto& d : p.directions) pin_dirs[it->second].push_back(d);
  }
  int n = 0;
  for (int v = 0; v < nv; ++v) {
    const int r = oc.reference_copy[v];
    if (r < 0 || oc.kind[v] == VertexKind::Fixed) continue;
    std::vector<Eigen::Vector2d> rows;
    std::vector<double> vals;
    if (oc.kind[v] == VertexKind::Sliding) {
      const MirrorSide& ms = oc.mirrors[oc.mirror_side_of[r]];
      const Eigen::Vector2d p = D * ms.point, d = (D * ms.dir).normalized();
      const Eigen::Vector2d nrm(-d.y(), d.x());
      rows.push_back(nrm);
      vals.push_back(nrm.dot(p));
    }
    if (const auto pd = pin_dirs.find(v); pd != pin_dirs.end() && !pd->second.empty()) {
      ORB_ASSERT(oc.tile_vertex[r] >= 0, "pinned reference copy is not at a tile vertex");
      const Eigen::Vector2d pos = t.vertices[oc.tile_vertex[r]].pos;
      for (const auto& e : pd->second) { rows.push_back(e); vals.push_back(e.dot(pos)); }
    }
    if (rows.empty()) {
      fr.k[v] = 2;
      fr.P[v] = Eigen::Matrix2d::Identity();
    } else if (rows.size() == 1) {
      const Eigen::Vector2d nr = rows[0].normalized();
      fr.k[v] = 1;
      fr.P[v].col(0) = Eigen::Vector2d(-nr.y(), nr.x());
      fr.q[v] = nr * (vals[0] / rows[0].norm());
    } else {
      ORB_ASSERT(rows.size() == 2, "more than two constraints on one vertex");
      Eigen::Matrix2d C;
      C.row(0) = rows[0].transpose();
      C.row(1) = rows[1].transpose();
      ORB_ASSERT(std::abs(C.determinant()) > 1e-12, "parallel constraints on one vertex");
      fr.k[v] = 0;
      fr.q[v] = C.inverse() * Eigen::Vector2d(vals[0], vals[1]);
    }
    if (fr.k[v] > 0) { fr.offset[v] = n; n += fr.k[v]; }
  }
  fr.n = n;
  set_axes(fr);
  return fr;
}

CopyMaps orbifold_copy_maps(const OrbifoldCut& oc, const ConstraintFrames& fr, const Eigen::Matrix2d& D) {
  const Tile t = mapped_tile(oc.tile, D);
  const int nvc = oc.cut.num_vertices();
  CopyMaps m;
  m.vertex.assign(oc.cut.orig.begin(), oc.cut.orig.begin() + nvc);
  m.A.resize(nvc);
  m.B.resize(nvc);
  m.b.resize(nvc);
  for (int c = 0; c < nvc; ++c) {
    const int v = oc.cut.orig[c];
    const Isometry g = conjugate(oc.copy_map[c], D);
    m.A[c] = g.A;
    if (oc.kind[v] == VertexKind::Fixed) {
      ORB_ASSERT(oc.tile_vertex[c] >= 0, "fixed copy not at a tile vertex");
      m.b[c] = t.vertices[oc.tile_vertex[c]].pos;
      m.B[c].setZero();
    } else if (fr.k[v] == 0) {
      m.b[c] = g(fr.q[v]);
      m.B[c].setZero();
    } else {
      m.B[c] = g.A * fr.P[v];
      m.b[c] = g.A * fr.q[v] + g.t;
    }
  }
  return m;
}

ConstraintFrames pinned_frames(const std::vector<char>& pinned, const RowMat2d& pos) {
  const int nv = static_cast<int>(pinned.size());
  if (pos.rows() != nv)
    throw InputError("pinned_frames: " + std::to_string(pos.rows()) + " positions for " + std::to_string(nv) +
                     " vertices");
  ConstraintFrames fr = fixed_at_origin(nv);
  int n = 0;
  for (int v = 0; v < nv; ++v) {
    if (pinned[v]) {
      fr.q[v] = pos.row(v).transpose();
      continue;
    }
    fr.k[v] = 2;
    fr.P[v] = Eigen::Matrix2d::Identity();
    fr.offset[v] = n;
    n += 2;
  }
  fr.n = n;
  set_axes(fr);
  return fr;
}

CopyMaps identity_copy_maps(const ConstraintFrames& fr) {
  const int nv = fr.num_vertices();
  CopyMaps m;
  m.vertex.resize(nv);
  m.A.assign(nv, Eigen::Matrix2d::Identity());
  m.B.resize(nv);
  m.b.resize(nv);
  for (int v = 0; v < nv; ++v) {
    m.vertex[v] = v;
    m.B[v] = fr.P[v];
    m.b[v] = fr.q[v];
  }
  return m;
}

}  // namespace orb
