#include "orbifold/analysis/quad_mesh.h"
#include <algorithm>
#include <cmath>
#include <unordered_map>
#include "orbifold/analysis/point_location.h"
#include "orbifold/core/errors.h"
#include "orbifold/groups/group_elements.h"

namespace orb {

bool QuadMeshOptions::valid(std::string* why) const {
  if (resolution < 1 || resolution > 4096) {
    if (why) *why = "resolution must be 1..4096 grid cells per tile unit, found " + std::to_string(resolution);
    return false;
  }
  if (!(tolerance >= 0 && tolerance < 0.1)) {
    if (why) *why = "tolerance must be in [0, 0.1), found " + std::to_string(tolerance);
    return false;
  }
  return true;
}

nlohmann::json QuadMeshResult::to_json() const {
  int min_val = 0, max_val = 0;
  if (!valence.empty()) {
    min_val = *std::min_element(valence.begin(), valence.end());
    max_val = *std::max_element(valence.begin(), valence.end());
  }
  std::vector<int> mark_valence;
  for (int v : mark_vertex) mark_valence.push_back(v >= 0 ? valence[static_cast<size_t>(v)] : -1);
  return {{"vertices", V.rows()},
          {"quads", quads.size()},
          {"euler_characteristic", euler_characteristic},
          {"closed_manifold", closed_manifold()},
          {"boundary_edges", boundary_edges},
          {"nonmanifold_edges", nonmanifold_edges},
          {"unlocated_grid_points", unlocated},
          {"irregular_vertices_off_marks", irregular_vertices},
          {"inverted_quads", inverted_quads},
          {"folded_quads", folded_quads},
          {"mark_vertices", mark_vertex},
          {"mark_valence", mark_valence},
          {"valence_min", min_val},
          {"valence_max", max_val}};
}

namespace {

/// 3D points up to a tolerance: hashed on a grid of cell 10 x tol, neighbours searched.
class PointSet {
public:
  explicit PointSet(double tol) : tol_(tol), cell_(10 * tol) {}
  int find(const Eigen::Vector3d& x) const {
    const auto k = key(x);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = map_.find(hash(k[0] + dx, k[1] + dy, k[2] + dz));
          if (it == map_.end()) continue;
          for (int i : it->second)
            if ((pts_[static_cast<size_t>(i)] - x).norm() <= tol_) return i;
        }
    return -1;
  }
  int add(const Eigen::Vector3d& x) {
    const auto k = key(x);
    const int id = static_cast<int>(pts_.size());
    pts_.push_back(x);
    map_[hash(k[0], k[1], k[2])].push_back(id);
    return id;
  }
  int size() const { return static_cast<int>(pts_.size()); }
  const Eigen::Vector3d& at(int i) const { return pts_[static_cast<size_t>(i)]; }

private:
  std::array<long, 3> key(const Eigen::Vector3d& x) const {
    return {static_cast<long>(std::floor(x.x() / cell_)), static_cast<long>(std::floor(x.y() / cell_)),
            static_cast<long>(std::floor(x.z() / cell_))};
  }
  static unsigned long long hash(long a, long b, long c) {
    return (static_cast<unsigned long long>(a) * 73856093ull) ^ (static_cast<unsigned long long>(b) * 19349663ull) ^
           (static_cast<unsigned long long>(c) * 83492791ull);
  }
  double tol_, cell_;
  std::vector<Eigen::Vector3d> pts_;
  std::unordered_map<unsigned long long, std::vector<int>> map_;
};

}  // namespace

QuadMeshResult extract_quads(const MappedSurface& s, const WallpaperGroup& group, const QuadMeshOptions& o) {
  std::string why;
  if (!o.valid(&why)) throw InputError("invalid quad options: " + why);
  if (group.conway != "2222" && group.conway != "442")
    throw InputError("quads: group " + group.conway + " is not supported (2222 or 442: their side maps are symmetries of Z^2)");
  const EmbedResult& e = s.embedding;
  for (const TileVertex& v : e.tile.vertices)
    if ((v.pos - v.pos.array().round().matrix()).norm() > 1e-9)
      throw InputError("quads: the tile's vertex (" + std::to_string(v.pos.x()) + ", " + std::to_string(v.pos.y()) +
                       ") is not an integer point (was the shape fix or a tile shape applied?)");
  const double N = o.resolution;
  const RowMat2d uv = e.uv * N;
  Tile T = e.tile;
  for (auto& v : T.vertices) v.pos *= N;
  for (auto& sd : T.sides) sd.g.t *= N;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& v : T.vertices) c += v.pos / static_cast<double>(T.vertices.size());
  double r = 0;
  for (int i = 0; i < uv.rows(); ++i) r = std::max(r, (Eigen::Vector2d(uv.row(i)) - c).norm());
  const GroupPointLocator loc(uv, e.uv_faces, group_elements_near(T, 2 * r + 4));
  const double diag = std::max(s.diagonal(), 1e-300);
  const double same = 1e-7 * diag;
  QuadMeshResult out;
  PointSet verts(same), centres(same);
  std::vector<SurfacePoint> vpoint;
  std::vector<Eigen::Vector2d> vuv;
  // Grid points inside the embedding itself: one representative of every vertex orbit (the disk
  // covers a fundamental domain; points on its boundary appear once per copy and are merged).
  const Eigen::Vector2d lo = uv.colwise().minCoeff().transpose(), hi = uv.colwise().maxCoeff().transpose();
  for (long j = static_cast<long>(std::floor(lo.y())); j <= static_cast<long>(std::ceil(hi.y())); ++j)
    for (long i = static_cast<long>(std::floor(lo.x())); i <= static_cast<long>(std::ceil(hi.x())); ++i) {
      const Eigen::Vector2d q(static_cast<double>(i), static_cast<double>(j));
      Eigen::Vector3d l;
      const int f = loc.locate_face(q, &l, o.tolerance);
      if (f < 0) continue;
      SurfacePoint sp = s.point_of(f, l);
      sp.bary /= sp.bary.sum();
      const Eigen::Vector3d x = s.position(sp);
      if (verts.find(x) >= 0) continue;
      verts.add(x);
      vpoint.push_back(sp);
      vuv.push_back(q);
    }
  // A grid point in a flipped (or degenerate) face of the embedding: its quad is inverted there.
  const auto flipped_uv = [&](int f) {
    const Eigen::Vector2d a = uv.row(e.uv_faces(f, 0)), b = uv.row(e.uv_faces(f, 1)), c2 = uv.row(e.uv_faces(f, 2));
    return (b - a).x() * (c2 - a).y() - (b - a).y() * (c2 - a).x() <= 0;
  };
  bool hit_flipped = false;
  const auto locate_3d = [&](const Eigen::Vector2d& p, int* face) -> Eigen::Vector3d {
    const PlaneLocation l = loc.locate(p, o.tolerance);
    if (!l.found) return Eigen::Vector3d::Constant(std::nan(""));
    if (flipped_uv(l.face)) hit_flipped = true;
    SurfacePoint sp = s.point_of(l.face, l.barycentric);
    sp.bary /= sp.bary.sum();
    if (face) *face = sp.face;
    return s.position(sp);
  };
  const int nv = verts.size();
  const Eigen::Vector2d ex(1, 0), ey(0, 1);
  std::vector<Eigen::Vector2d> quad_ll;  // the plane cell each quad was made from (lower-left corner)
  for (int v = 0; v < nv; ++v) {
    for (int dy = -1; dy <= 0; ++dy)
      for (int dx = -1; dx <= 0; ++dx) {
        const Eigen::Vector2d ll = vuv[static_cast<size_t>(v)] + Eigen::Vector2d(dx, dy);
        int cface = -1;
        hit_flipped = false;
        const Eigen::Vector3d xc = locate_3d(ll + Eigen::Vector2d(0.5, 0.5), &cface);
        if (!xc.allFinite()) {
          ++out.unlocated;
          continue;
        }
        if (centres.find(xc) >= 0) continue;
        centres.add(xc);
        std::array<int, 4> q{};
        std::array<Eigen::Vector3d, 4> X;
        bool ok = true;
        const Eigen::Vector2d corner[4] = {ll, ll + ex, ll + ex + ey, ll + ey};
        for (int k = 0; k < 4 && ok; ++k) {
          X[static_cast<size_t>(k)] = locate_3d(corner[k], nullptr);
          q[static_cast<size_t>(k)] = X[static_cast<size_t>(k)].allFinite() ? verts.find(X[static_cast<size_t>(k)]) : -1;
          ok = q[static_cast<size_t>(k)] >= 0;
        }
        if (!ok) {
          ++out.unlocated;
          continue;
        }
        if (hit_flipped) ++out.inverted_quads;
        // Folded: the quad's 3D orientation (CCW in the plane) against the surface normal at its
        // centre (a coarse quad over a sharp crease); reported, not an error.
        const TriMesh& M = s.mesh;
        const Eigen::Vector3d a = M.V.row(M.F(cface, 0)), b = M.V.row(M.F(cface, 1)), cc = M.V.row(M.F(cface, 2));
        Eigen::Vector3d n = (b - a).cross(cc - a);
        if (e.cut.orientation_reversed) n = -n;
        const Eigen::Vector3d qn = (X[2] - X[0]).cross(X[3] - X[1]);
        if (qn.dot(n) < 0) ++out.folded_quads;
        out.quads.push_back(q);
        quad_ll.push_back(ll);
      }
  }
  out.V.resize(nv, 3);
  for (int v = 0; v < nv; ++v) out.V.row(v) = verts.at(v).transpose();
  out.vertex_point = vpoint;
  out.vertex_uv = vuv;
  // Edges, valences, Euler characteristic. An edge is identified by its midpoint on the surface,
  // not by its two vertex ids: at an order-4 cone two different edges join the same two vertices.
  PointSet edges(same);
  std::vector<int> edge_use;
  std::vector<std::array<int, 2>> edge_ends;
  for (size_t f = 0; f < out.quads.size(); ++f) {
    const Eigen::Vector2d ll = quad_ll[f];
    const Eigen::Vector2d corner[4] = {ll, ll + ex, ll + ex + ey, ll + ey};
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d xm = locate_3d(0.5 * (corner[k] + corner[(k + 1) % 4]), nullptr);
      if (!xm.allFinite()) {
        ++out.unlocated;
        continue;
      }
      int id = edges.find(xm);
      if (id < 0) {
        id = edges.add(xm);
        edge_use.push_back(0);
        edge_ends.push_back({out.quads[f][static_cast<size_t>(k)], out.quads[f][static_cast<size_t>((k + 1) % 4)]});
      }
      ++edge_use[static_cast<size_t>(id)];
    }
  }
  out.valence.assign(static_cast<size_t>(nv), 0);
  for (size_t e2 = 0; e2 < edge_use.size(); ++e2) {
    if (edge_use[e2] == 1) ++out.boundary_edges;
    if (edge_use[e2] > 2) ++out.nonmanifold_edges;
    ++out.valence[static_cast<size_t>(edge_ends[e2][0])];
    ++out.valence[static_cast<size_t>(edge_ends[e2][1])];
  }
  const int num_edges = static_cast<int>(edge_use.size());
  out.euler_characteristic = nv - num_edges + static_cast<int>(out.quads.size());
  std::vector<char> is_mark(static_cast<size_t>(nv), 0);
  for (const std::string& role : e.cut.mark_roles) {
    const int mv = e.cut.role_vertex.at(role);
    const int id = mv < s.mesh.num_vertices() ? verts.find(s.mesh.V.row(mv).transpose()) : -1;
    out.mark_vertex.push_back(id);
    if (id >= 0) is_mark[static_cast<size_t>(id)] = 1;
  }
  for (int v = 0; v < nv; ++v)
    if (!is_mark[static_cast<size_t>(v)] && out.valence[static_cast<size_t>(v)] != 4) ++out.irregular_vertices;
  return out;
}

}  // namespace orb
