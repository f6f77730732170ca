#include "orbifold/embeddings/orbifold_cut.h"
#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include "orbifold/core/errors.h"

namespace orb {

namespace {
constexpr NameEntry<VertexKind> kKindNames[] = {{VertexKind::Free, "free"}, {VertexKind::Sliding, "sliding"}, {VertexKind::Fixed, "fixed"}};

std::vector<char> boundary_vertices(const TriMesh& m, const EdgeTopology& topo) {
  std::vector<char> b(m.num_vertices(), 0);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (topo.is_boundary(e)) b[topo.edge_v[e][0]] = b[topo.edge_v[e][1]] = 1;
  return b;
}

bool is_mark(RoleKind k) { return k == RoleKind::Cone || k == RoleKind::Corner; }

}  // namespace

ORB_DEFINE_NAME_TABLE(VertexKind, "vertex kind", kKindNames, all_vertex_kinds)

void validate_marks(const TriMesh& m, const EdgeTopology& topo, const WallpaperGroup& group,
                    const std::vector<int>& marks) {
  const auto want = group.marks();
  std::ostringstream s;
  if (marks.size() != want.size()) {
    s << "group " << group.conway << " (" << group.iuc << ") needs " << want.size() << " marked vertices ("
      << group.marks_string() << "), got " << marks.size();
    throw InputError(s.str());
  }
  const auto onb = boundary_vertices(m, topo);
  std::set<int> seen;
  for (size_t i = 0; i < marks.size(); ++i) {
    const int v = marks[i];
    if (v < 0 || v >= m.num_vertices()) {
      s << "marked vertex " << v << " (position " << i + 1 << ") is out of range: the mesh has "
        << m.num_vertices() << " vertices (ids are 0-based)";
      throw InputError(s.str());
    }
    if (!seen.insert(v).second) {
      s << "vertex " << v << " is marked twice";
      throw InputError(s.str());
    }
    if (want[i].kind == RoleKind::Cone && onb[v]) {
      s << "cone " << want[i].name << " (vertex " << v << ") lies on the mesh boundary; cones must be interior vertices";
      throw InputError(s.str());
    }
    if (want[i].kind == RoleKind::Corner && !onb[v]) {
      s << "corner " << want[i].name << " (vertex " << v << ") is an interior vertex; corners must lie on the mesh boundary";
      throw InputError(s.str());
    }
  }
}

namespace {

struct Cutter {
  const TriMesh& m;
  const EdgeTopology& topo;
  const WallpaperGroup& group;
  std::vector<char> on_boundary;
  std::vector<std::vector<int>> loops;
  std::vector<char> is_cut;
  std::vector<char> on_cut;       // vertices on the cut graph
  std::vector<char> role_vertex;  // vertices that are roles
  std::map<std::string, int> roles;
  std::vector<double> edge_length;  // empty = Euclidean

  Cutter(const TriMesh& mm, const EdgeTopology& t, const WallpaperGroup& g)
      : m(mm), topo(t), group(g), on_boundary(boundary_vertices(mm, t)), loops(boundary_vertex_sets(mm, t)),
        is_cut(t.num_edges(), 0), on_cut(mm.num_vertices(), 0), role_vertex(mm.num_vertices(), 0) {}

  void add_path(const std::vector<int>& path) {
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      const int e = topo.find_edge(path[i], path[i + 1]);
      ORB_ASSERT(e >= 0, "path step is not an edge");
      is_cut[e] = 1;
    }
    for (int v : path) on_cut[v] = 1;
  }

  std::vector<char> loop_mask(int loop) const {
    std::vector<char> t(m.num_vertices(), 0);
    if (loop < 0) {
      for (int v = 0; v < m.num_vertices(); ++v) t[v] = on_boundary[v];
    } else {
      for (int v : loops.at(loop)) t[v] = 1;
    }
    return t;
  }

  /// Interior path between two vertices, avoiding the boundary, other roles and the cut so far.
  std::vector<int> path_between(int a, int b, const std::string& what) {
    std::vector<char> target(m.num_vertices(), 0), blocked(m.num_vertices(), 0);
    target[b] = 1;
    for (int v = 0; v < m.num_vertices(); ++v) blocked[v] = on_boundary[v] || on_cut[v] || role_vertex[v];
    auto p = shortest_path(m, topo, {a}, target, blocked, nullptr, edge_length.empty() ? nullptr : &edge_length);
    if (p.empty()) {
      std::ostringstream s;
      s << "cannot cut from " << what << ": no path from vertex " << a << " to vertex " << b
        << " avoiding the boundary, the other marks and the cut so far (marks too close together?)";
      throw InputError(s.str());
    }
    return p;
  }

  /// Shortest interior path in the orientation double cover of the current cut surface from a
  /// lift of `base` copies on one cover boundary loop to one on another loop of the same cover
  /// component, projected back. Empty `base` = any boundary vertex.
  std::vector<int> essential_arc(const std::vector<int>& base, const std::string& what) {
    const CutMesh cm = cut_along_edges(m, topo, is_cut, /*orient=*/false);
    const TriMesh cmm = to_trimesh(cm, m);
    const EdgeTopology ct(cmm);
    const DoubleCover dc = orientation_double_cover(cmm, ct);
    const EdgeTopology dt(dc.mesh);
    const auto dloops = boundary_vertex_sets(dc.mesh, dt);
    std::vector<int> loop_of(dc.mesh.num_vertices(), -1);
    for (size_t l = 0; l < dloops.size(); ++l)
      for (int v : dloops[l]) loop_of[v] = static_cast<int>(l);
    std::vector<char> is_base(m.num_vertices(), base.empty() ? 1 : 0);
    for (int b : base) is_base[b] = 1;
    auto orig_of = [&](int dv) { return cm.orig[dc.base_vertex[dv]]; };
    std::vector<char> blocked(dc.mesh.num_vertices(), 0);
    for (int v = 0; v < dc.mesh.num_vertices(); ++v) blocked[v] = loop_of[v] >= 0 || role_vertex[orig_of(v)];
    std::vector<int> best;
    double best_len = std::numeric_limits<double>::infinity();
    for (size_t l = 0; l < dloops.size(); ++l) {
      std::vector<int> src;
      for (int v : dloops[l]) if (is_base[orig_of(v)]) src.push_back(v);
      if (src.empty()) continue;
      std::vector<char> target(dc.mesh.num_vertices(), 0);
      for (size_t l2 = 0; l2 < dloops.size(); ++l2)
        if (l2 != l)
          for (int v : dloops[l2]) if (is_base[orig_of(v)]) target[v] = 1;
      auto p = shortest_path(dc.mesh, dt, src, target, blocked);
      if (p.empty()) continue;
      double len = 0;
      for (size_t i = 0; i + 1 < p.size(); ++i) len += (dc.mesh.V.row(p[i]) - dc.mesh.V.row(p[i + 1])).norm();
      if (len < best_len) { best_len = len; best = p; }
    }
    if (best.empty()) throw MeshError("cannot cut to a disk: no essential path for " + what);
    std::vector<int> out;
    for (int v : best) out.push_back(orig_of(v));
    // Simple, apart from a loop closing at its base.
    std::set<int> seen(out.begin() + 1, out.end() - 1);
    if (seen.size() != out.size() - 2 || seen.count(out.front()) || seen.count(out.back()))
      throw MeshError("cannot cut to a disk: the shortest essential path for " + what + " is not simple");
    return out;
  }

  void run_loops() {
    if (group.cut.loops == 0) return;
    int base;
    int remaining = group.cut.loops;
    if (!group.cut.path.empty()) {
      base = roles.at(group.cut.path.back());
    } else {
      // A shortest non-separating cycle from a tree-cotree decomposition; its apex is the base.
      auto cycles = homology_cycles(m, topo, 0);
      if (cycles.empty()) throw MeshError("group " + group.conway + ": the mesh has no non-separating cycle");
      auto length = [&](const std::vector<int>& c) {
        double l = 0;
        for (size_t i = 0; i < c.size(); ++i) l += (m.V.row(c[i]) - m.V.row(c[(i + 1) % c.size()])).norm();
        return l;
      };
      std::sort(cycles.begin(), cycles.end(), [&](const auto& a, const auto& b) { return length(a) < length(b); });
      auto cyc = cycles.front();
      cyc.push_back(cyc.front());
      add_path(cyc);
      cyc.pop_back();
      --remaining;
      // The base may be any vertex of the first cycle: take the first one (from the apex) where a
      // second, essential path leaves the cycle into the interior on both sides.
      std::string last_error;
      base = -1;
      for (int cand : cyc) {
        try {
          auto p = essential_arc({cand}, "a loop through vertex " + std::to_string(cand));
          base = cand;
          add_path(p);
          --remaining;
          break;
        } catch (const MeshError& e) {
          last_error = e.what();
        }
      }
      if (base < 0) throw MeshError(last_error);
      for (const Role& r : group.roles)
        if (r.kind == RoleKind::Base) { roles[r.name] = base; role_vertex[base] = 1; }
    }
    for (; remaining > 0; --remaining) {
      role_vertex[base] = 0;
      auto p = essential_arc({base}, "a loop through vertex " + std::to_string(base));
      role_vertex[base] = 1;
      add_path(p);
    }
  }

  void run_path() {
    const auto& path = group.cut.path;
    // Resolve boundary points first.
    std::vector<int> verts(path.size(), -1);
    for (size_t i = 0; i < path.size(); ++i) {
      auto it = roles.find(path[i]);
      if (it != roles.end()) verts[i] = it->second;
    }
    for (size_t i = 0; i < path.size(); ++i) {
      if (verts[i] >= 0) continue;
      const Role& r = group.role(path[i]);
      ORB_ASSERT(r.kind == RoleKind::BoundaryPoint, "unresolved non-boundary role in cut path");
      // Nearest boundary vertex (of the requested loop) to the neighbouring resolved role, or,
      // if both ends are boundary points, the closest pair between their loops.
      const int nb = (i + 1 < path.size() && verts[i + 1] >= 0) ? verts[i + 1] : (i > 0 ? verts[i - 1] : -1);
      std::vector<char> blocked(m.num_vertices(), 0);
      for (int v = 0; v < m.num_vertices(); ++v) blocked[v] = role_vertex[v] || on_boundary[v];
      std::vector<int> p;
      if (nb >= 0) {
        p = shortest_path(m, topo, {nb}, loop_mask(r.boundary_loop), blocked);
        if (p.empty()) throw InputError("no interior path from vertex " + std::to_string(nb) + " to the boundary");
        verts[i] = p.back();
      } else {
        ORB_ASSERT(i + 1 < path.size(), "boundary point without neighbour");
        const Role& r2 = group.role(path[i + 1]);
        ORB_ASSERT(r2.kind == RoleKind::BoundaryPoint, "expected two boundary points");
        if (r.boundary_loop >= 0 && r2.boundary_loop >= 0 && r.boundary_loop != r2.boundary_loop) {
          // Closest pair between two boundary loops (annulus).
          if (static_cast<int>(loops.size()) <= std::max(r.boundary_loop, r2.boundary_loop))
            throw MeshError("group " + group.conway + " needs two boundary loops");
          const auto src = loops.at(r.boundary_loop);
          p = shortest_path(m, topo, src, loop_mask(r2.boundary_loop), blocked);
          if (p.empty()) throw MeshError("no interior path between the two boundary loops");
        } else {
          // An essential arc of a one-sided surface: in the orientation double cover it joins
          // the two lifts of the boundary.
          p = essential_arc({}, "boundary points " + path[i] + ", " + path[i + 1]);
        }
        verts[i] = p.front();
        verts[i + 1] = p.back();
        roles[path[i + 1]] = p.back();
        role_vertex[p.back()] = 1;
      }
      roles[path[i]] = verts[i];
      role_vertex[verts[i]] = 1;
    }
    for (size_t i = 0; i + 1 < path.size(); ++i) {
      // Let the path touch its own two ends.
      role_vertex[verts[i]] = role_vertex[verts[i + 1]] = 0;
      on_cut[verts[i]] = 0;
      auto p = path_between(verts[i], verts[i + 1], path[i] + " to " + path[i + 1]);
      role_vertex[verts[i]] = role_vertex[verts[i + 1]] = 1;
      add_path(p);
    }
  }
};

/// The role name of every mesh vertex ("" if none): a flag per vertex and the few names.
struct VertexRoles {
  std::vector<char> has;
  std::map<int, std::string> names;
  explicit VertexRoles(int nv) : has(static_cast<size_t>(nv), 0) {}
  void set(int v, const std::string& name) {
    has[static_cast<size_t>(v)] = 1;
    names[v] = name;
  }
  const std::string& operator[](int v) const {
    static const std::string none;
    return has[static_cast<size_t>(v)] ? names.at(v) : none;
  }
};

/// Matches the disk boundary against a tile. Returns false (with a reason) if it does not fit.
struct Matcher {
  const TriMesh& m;
  const EdgeTopology& topo;
  const WallpaperGroup& group;
  const OrbifoldCut& oc;
  VertexRoles vertex_role;

  bool try_tile(const Tile& t, std::vector<int>& corner_pos, std::string& why) const {
    const auto& L = oc.cut.boundary_loops[0];
    const int nb = static_cast<int>(L.size());
    std::vector<int> pos;
    for (int i = 0; i < nb; ++i)
      if (!vertex_role[oc.cut.orig[L[i]]].empty()) pos.push_back(i);
    const int n = static_cast<int>(t.vertices.size());
    if (static_cast<int>(pos.size()) != n) {
      why = "tile '" + t.name + "' has " + std::to_string(n) + " corners, the cut boundary has " +
            std::to_string(pos.size()) + " marked positions";
      return false;
    }
    for (int s = 0; s < n; ++s) {
      bool ok = true;
      for (int j = 0; j < n && ok; ++j) {
        const int v = oc.cut.orig[L[pos[(s + j) % n]]];
        // The tile vertex's role must be the very role of the mesh vertex (not merely one of
        // equal kind and order): the k-th mark goes to the k-th role, always.
        if (t.vertices[j].role != vertex_role[v]) { ok = false; break; }
      }
      if (!ok) continue;
      // Sides: kinds and twin correspondence.
      auto segment = [&](int j) {
        std::vector<int> seg;
        const int a = pos[(s + j) % n], b = pos[(s + j + 1) % n];
        for (int i = a;; i = (i + 1) % nb) {
          seg.push_back(L[i]);
          if (i == b) break;
        }
        return seg;
      };
      for (int j = 0; j < n && ok; ++j) {
        const auto seg = segment(j);
        for (size_t i = 0; i + 1 < seg.size() && ok; ++i) {
          const int e = topo.find_edge(oc.cut.orig[seg[i]], oc.cut.orig[seg[i + 1]]);
          const bool orig_boundary = topo.is_boundary(e);
          if ((t.sides[j].kind == SideKind::Mirror) != orig_boundary) ok = false;
        }
        if (ok && t.sides[j].kind == SideKind::Paired) {
          const auto tw = segment(t.sides[j].twin);
          if (tw.size() != seg.size()) { ok = false; break; }
          const bool reversed = t.sides[j].g.det() > 0;
          for (size_t i = 0; i < seg.size() && ok; ++i) {
            const int o = reversed ? static_cast<int>(seg.size() - 1 - i) : static_cast<int>(i);
            if (oc.cut.orig[seg[i]] != oc.cut.orig[tw[o]]) ok = false;
          }
        }
      }
      if (!ok) continue;
      corner_pos.assign(n, 0);
      for (int j = 0; j < n; ++j) corner_pos[j] = pos[(s + j) % n];
      return true;
    }
    why = "the cut boundary does not follow tile '" + t.name + "'s side pattern";
    return false;
  }
};

/// Reverses the orientation of a cut disk: every face, its flag and every boundary loop.
void reverse_orientation(CutMesh& cm) {
  for (int f = 0; f < cm.F.rows(); ++f) {
    std::swap(cm.F(f, 1), cm.F(f, 2));
    cm.flipped[f] = static_cast<char>(!cm.flipped[f]);
  }
  for (auto& loop : cm.boundary_loops) std::reverse(loop.begin(), loop.end());
}

/// "" if the cut boundary meets the marks in the cyclic order of some tile (either direction);
/// otherwise a sentence saying in which order it meets them and which order the tile needs.
std::string mark_order_problem(const WallpaperGroup& group, const OrbifoldCut& oc,
                               const VertexRoles& vertex_role) {
  auto marks_only = [&](const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const auto& n : names)
      if (!n.empty() && is_mark(group.role(n).kind)) out.push_back(n);
    return out;
  };
  std::vector<std::string> along;
  for (int c : oc.cut.boundary_loops.at(0)) along.push_back(vertex_role[oc.cut.orig[c]]);
  const auto seen = marks_only(along);
  if (seen.empty()) return "";
  auto cyclic_equal = [](const std::vector<std::string>& a, const std::vector<std::string>& b) {
    if (a.size() != b.size()) return false;
    for (size_t s = 0; s < a.size(); ++s) {
      bool eq = true;
      for (size_t i = 0; i < a.size() && eq; ++i) eq = a[(s + i) % a.size()] == b[i];
      if (eq) return true;
    }
    return false;
  };
  std::vector<std::string> need;
  for (const Tile& t : group.tiles) {
    std::vector<std::string> names;
    for (const auto& v : t.vertices) names.push_back(v.role);
    need = marks_only(names);
    auto rev = need;
    std::reverse(rev.begin(), rev.end());
    if (cyclic_equal(seen, need) || cyclic_equal(seen, rev)) return "";
  }
  std::ostringstream s;
  s << "the marks are not in boundary order: walking along the cut boundary meets them as ";
  for (size_t i = 0; i < seen.size(); ++i)
    s << (i ? ", " : "") << seen[i] << " (vertex " << oc.role_vertex.at(seen[i]) << ")";
  s << "; tile '" << group.tiles.front().name << "' needs the cyclic order ";
  std::vector<std::string> names;
  for (const auto& v : group.tiles.front().vertices) names.push_back(v.role);
  need = marks_only(names);
  for (size_t i = 0; i < need.size(); ++i) s << (i ? ", " : "") << need[i];
  s << " (either direction): list the marks in the order the boundary visits them";
  return s.str();
}

Eigen::Vector2d line_dir(const Tile& t, int side) {
  const int n = static_cast<int>(t.vertices.size());
  return (t.vertices[(side + 1) % n].pos - t.vertices[side].pos).normalized();
}

}  // namespace

OrbifoldCut make_orbifold_cut(const TriMesh& m, const EdgeTopology& topo, const WallpaperGroup& group,
                              const std::vector<int>& marks, unsigned cut_seed) {
  validate_marks(m, topo, group, marks);
  Cutter cutter(m, topo, group);
  if (cut_seed != 0) {
    cutter.edge_length.resize(topo.num_edges());
    for (int e = 0; e < topo.num_edges(); ++e) {
      std::uint64_t h = (static_cast<std::uint64_t>(e) + 1) * 0x9E3779B97F4A7C15ull ^ (cut_seed * 0xBF58476D1CE4E5B9ull);
      h ^= h >> 31; h *= 0x94D049BB133111EBull; h ^= h >> 29;
      const double u = static_cast<double>(h >> 11) / 9007199254740992.0;
      cutter.edge_length[e] = (m.V.row(topo.edge_v[e][0]) - m.V.row(topo.edge_v[e][1])).norm() * (1.0 + u);
    }
  }
  const auto want = group.marks();
  for (size_t i = 0; i < marks.size(); ++i) {
    cutter.roles[want[i].name] = marks[i];
    cutter.role_vertex[marks[i]] = 1;
  }
  cutter.run_path();
  cutter.run_loops();

  OrbifoldCut oc;
  oc.is_cut_edge = cutter.is_cut;
  oc.role_vertex = cutter.roles;
  for (const Role& r : want) oc.mark_roles.push_back(r.name);
  oc.cut = cut_along_edges(m, topo, cutter.is_cut, /*orient=*/true);
  const int chi = oc.cut.euler_characteristic();
  if (oc.cut.boundary_loops.size() != 1 || chi != 1) {
    std::ostringstream s;
    s << "cutting for group " << group.conway << " did not give a disk (chi=" << chi << ", "
      << oc.cut.boundary_loops.size() << " boundary loops): the mesh topology does not fit the group";
    throw MeshError(s.str());
  }

  // Match a tile: by role names, in the cut's orientation or, failing that, with the cut disk's
  // orientation reversed (the map then reverses the mesh's orientation; the tile and every role's
  // point stay those of the table, where a mirrored tile would move the marks).
  Matcher mt{m, topo, group, oc, VertexRoles(m.num_vertices())};
  for (const auto& [name, v] : oc.role_vertex) mt.vertex_role.set(v, name);
  std::string why, all_why;
  bool matched = false;
  for (size_t ti = 0; ti < group.tiles.size() && !matched; ++ti) {
    for (int reverse = 0; reverse < 2 && !matched; ++reverse) {
      if (reverse) reverse_orientation(oc.cut);
      std::vector<int> cp;
      if (mt.try_tile(group.tiles[ti], cp, why)) {
        matched = true;
        oc.tile_index = static_cast<int>(ti);
        oc.orientation_reversed = reverse != 0;
        oc.tile = group.tiles[ti];
        oc.corner_position = cp;
      } else if (all_why.find(why) == std::string::npos) {
        all_why += (all_why.empty() ? "" : "; ") + why;
      }
      if (reverse && !matched) reverse_orientation(oc.cut);
    }
  }
  if (!matched) {
    if (const std::string order = mark_order_problem(group, oc, mt.vertex_role); !order.empty())
      throw InputError("group " + group.conway + ": " + order);
    throw MeshError("group " + group.conway + ": the cut does not match the tile (" + all_why + ")");
  }

  // Seams, mirror sides, copy maps.
  const Tile& t = oc.tile;
  const auto& L = oc.cut.boundary_loops[0];
  const int nb = static_cast<int>(L.size());
  const int n = static_cast<int>(t.vertices.size());
  const int nvc = oc.cut.num_vertices();
  auto segment = [&](int j) {
    std::vector<int> seg;
    for (int i = oc.corner_position[j];; i = (i + 1) % nb) {
      seg.push_back(L[i]);
      if (i == oc.corner_position[(j + 1) % n]) break;
    }
    return seg;
  };
  oc.tile_vertex.assign(nvc, -1);
  for (int j = 0; j < n; ++j) oc.tile_vertex[L[oc.corner_position[j]]] = j;
  oc.mirror_side_of.assign(nvc, -1);
  // Twin graph over cut vertices (edges only at seam vertices), as flat lists.
  std::vector<std::pair<int, std::pair<int, Isometry>>> twin_edges;
  for (int j = 0; j < n; ++j) {
    const TileSide& sd = t.sides[j];
    const auto seg = segment(j);
    if (sd.kind == SideKind::Mirror) {
      MirrorSide ms;
      ms.side = j;
      ms.point = t.vertices[j].pos;
      ms.dir = line_dir(t, j);
      ms.vertices = seg;
      for (int c : seg) if (oc.mirror_side_of[c] < 0) oc.mirror_side_of[c] = static_cast<int>(oc.mirrors.size());
      oc.mirrors.push_back(std::move(ms));
      continue;
    }
    if (sd.twin < j) continue;  // each pair once
    SeamPair sp;
    sp.side = j;
    sp.twin = sd.twin;
    sp.g = sd.g;
    sp.a = seg;
    auto tw = segment(sd.twin);
    if (sd.g.det() > 0) std::reverse(tw.begin(), tw.end());
    sp.b = tw;
    for (size_t i = 0; i < sp.a.size(); ++i) {
      twin_edges.push_back({sp.a[i], {sp.b[i], sp.g}});
      twin_edges.push_back({sp.b[i], {sp.a[i], sp.g.inverse()}});
    }
    oc.seams.push_back(std::move(sp));
  }
  std::vector<int> adj_start(nvc + 1, 0);
  for (const auto& e : twin_edges) ++adj_start[e.first + 1];
  for (int c = 0; c < nvc; ++c) adj_start[c + 1] += adj_start[c];
  std::vector<std::pair<int, Isometry>> adj(twin_edges.size());
  {
    std::vector<int> fill(adj_start.begin(), adj_start.end() - 1);
    for (const auto& e : twin_edges) adj[fill[e.first]++] = e.second;
  }
  // Copies of each mesh vertex, grouped by vertex (copies in increasing order).
  const int nv = m.num_vertices();
  std::vector<int> copy_start(nv + 1, 0), copies(nvc);
  for (int c = 0; c < nvc; ++c) ++copy_start[oc.cut.orig[c] + 1];
  for (int v = 0; v < nv; ++v) copy_start[v + 1] += copy_start[v];
  {
    std::vector<int> fill(copy_start.begin(), copy_start.end() - 1);
    for (int c = 0; c < nvc; ++c) copies[fill[oc.cut.orig[c]]++] = c;
  }
  oc.kind.assign(nv, VertexKind::Free);
  oc.reference_copy.assign(nv, -1);
  oc.copy_map.assign(nvc, Isometry::identity());
  std::vector<char> done(nvc, 0);
  std::vector<int> queue;
  for (int v = 0; v < nv; ++v) {
    const int* cs = copies.data() + copy_start[v];
    const int ncs = copy_start[v + 1] - copy_start[v];
    if (ncs == 0) continue;  // unreferenced
    int ref = cs[0];
    bool sliding = false;
    for (int q = 0; q < ncs; ++q)
      if (oc.mirror_side_of[cs[q]] >= 0) { ref = cs[q]; sliding = true; break; }
    const std::string& role = mt.vertex_role[v];
    const bool fixed = !role.empty() && is_mark(group.role(role).kind);
    oc.kind[v] = fixed ? VertexKind::Fixed : sliding ? VertexKind::Sliding : VertexKind::Free;
    oc.reference_copy[v] = ref;
    done[ref] = 1;
    if (ncs == 1 && adj_start[ref] == adj_start[ref + 1]) continue;  // interior vertex: one copy, identity
    queue.assign(1, ref);
    for (size_t head = 0; head < queue.size(); ++head) {
      const int c = queue[head];
      for (int a = adj_start[c]; a < adj_start[c + 1]; ++a) {
        const int d = adj[a].first;
        const Isometry gd = adj[a].second * oc.copy_map[c];
        if (!done[d]) {
          done[d] = 1;
          oc.copy_map[d] = gd;
          queue.push_back(d);
        } else if (!fixed && gd.distance(oc.copy_map[d]) > 1e-9) {
          std::ostringstream s;
          s << "inconsistent seam transforms around vertex " << v << " (tile '" << t.name << "')";
          ORB_ASSERT(false, s.str());
        }
      }
    }
    for (int q = 0; q < ncs; ++q) ORB_ASSERT(done[cs[q]] || fixed, "copy not reached by the twin relations");
  }
  return oc;
}

}  // namespace orb
