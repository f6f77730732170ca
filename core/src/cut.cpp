#include "orbifold/core/cut.h"
#include <algorithm>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>
#include "orbifold/core/errors.h"

namespace orb {

std::vector<int> shortest_path(const TriMesh& m, const EdgeTopology& topo, const std::vector<int>& sources,
                               const std::vector<char>& is_target, const std::vector<char>& blocked,
                               const std::vector<char>* blocked_edges, const std::vector<double>* edge_length) {
  const int n = m.num_vertices();
  // With Euclidean edge lengths and a few targets, A*: the straight-line distance to the nearest
  // target is a consistent lower bound, so the first target popped is still the nearest one, and
  // far fewer vertices are visited than by Dijkstra's full disk.
  std::vector<int> targets;
  if (!edge_length) {
    for (int v = 0; v < n && targets.size() <= 8; ++v)
      if (is_target[v]) targets.push_back(v);
    if (targets.size() > 8) targets.clear();
  }
  auto h = [&](int v) {
    double best = 0;
    for (size_t i = 0; i < targets.size(); ++i) {
      const double d = (m.V.row(v) - m.V.row(targets[i])).norm();
      best = i == 0 ? d : std::min(best, d);
    }
    return best;
  };
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> parent(n, -1);
  using Item = std::pair<double, int>;  // (dist + heuristic, vertex)
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (int s : sources) {
    ORB_ASSERT(s >= 0 && s < n, "source out of range");
    dist[s] = 0;
    pq.push({h(s), s});
  }
  int found = -1;
  while (!pq.empty()) {
    const auto [key, v] = pq.top();
    pq.pop();
    const double d = dist[v];
    if (key > d + h(v) * (1 + 1e-12) + 1e-300) continue;  // stale entry
    if (is_target[v] && !(std::find(sources.begin(), sources.end(), v) != sources.end() && d == 0)) {
      found = v;
      break;
    }
    const bool is_source = d == 0 && std::find(sources.begin(), sources.end(), v) != sources.end();
    if (blocked[v] && !is_source) continue;  // may end here (target) but not pass through
    for (int i = topo.vert_edge_start[v]; i < topo.vert_edge_start[v + 1]; ++i) {
      const int e = topo.vert_edge[i];
      if (blocked_edges && (*blocked_edges)[e]) continue;
      const int w = topo.edge_v[e][0] == v ? topo.edge_v[e][1] : topo.edge_v[e][0];
      if (blocked[w] && !is_target[w]) continue;
      const double nd = d + (edge_length ? (*edge_length)[e] : (m.V.row(v) - m.V.row(w)).norm());
      if (nd < dist[w]) {
        dist[w] = nd;
        parent[w] = v;
        pq.push({nd + h(w), w});
      }
    }
  }
  std::vector<int> path;
  if (found < 0) return path;
  for (int v = found; v >= 0; v = parent[v]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  return path;
}

int CutMesh::euler_characteristic() const {
  // V - E + F with E from the face sides (interior sides counted once, boundary sides once).
  const int nf = static_cast<int>(F.rows());
  int boundary = 0;
  for (const auto& l : boundary_loops) boundary += static_cast<int>(l.size());
  const int e = (3 * nf + boundary) / 2;
  return num_vertices() - e + nf;
}

namespace {
struct DSU {
  std::vector<int> p;
  explicit DSU(int n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(int a, int b) { p[find(a)] = find(b); }
};
inline int corner_of(const TriMesh& m, int f, int v) {
  for (int k = 0; k < 3; ++k)
    if (m.F(f, k) == v) return 3 * f + k;
  ORB_ASSERT(false, "vertex not in face");
}
/// Depth-first walk over the faces, component by component from the lowest face id, across the
/// interior edges not flagged in `blocked` (#E). visit(f, k, e, g, g_seen) is called for every
/// crossing of side k (edge e) of a reached face f into face g; a new g is reached after it.
template <class Visit>
void for_each_face_crossing(const TriMesh& m, const EdgeTopology& topo, const std::vector<char>& blocked, Visit visit) {
  const int nf = m.num_faces();
  std::vector<char> seen(nf, 0);
  std::vector<int> stack;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (seen[f0]) continue;
    seen[f0] = 1;
    stack.push_back(f0);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 3; ++k) {
        const int e = topo.face_edge[3 * f + k];
        if (blocked[e] || topo.is_boundary(e)) continue;
        const int g = topo.edge_face[e][0] == f ? topo.edge_face[e][1] : topo.edge_face[e][0];
        visit(f, k, e, g, static_cast<bool>(seen[g]));
        if (!seen[g]) {
          seen[g] = 1;
          stack.push_back(g);
        }
      }
    }
  }
}
}  // namespace

CutMesh cut_along_edges(const TriMesh& m, const EdgeTopology& topo, const std::vector<char>& is_cut, bool orient) {
  const int nf = m.num_faces();
  ORB_ASSERT(static_cast<int>(is_cut.size()) == topo.num_edges(), "cut flags size");
  // The copies of a vertex are the classes of its corners joined across uncut interior edges.
  // Each corner has two sides at its vertex, each joining at most one other corner, so a class
  // is a path or a cycle of corners: walked in both directions from its first corner (in corner
  // order, which numbers the copies), writing the copy id straight into the cut faces.
  CutMesh cm;
  cm.F.resize(nf, 3);
  int* const copy = cm.F.data();  // row-major: corner c = 3f + k
  const int* const fv = m.F.data();
  std::fill(copy, copy + 3 * static_cast<size_t>(nf), -1);
  cm.orig.reserve(static_cast<size_t>(m.num_vertices()));  // one copy per vertex, more on the cut
  const int* const face_edge = topo.face_edge.data();
  for (int c = 0; c < 3 * nf; ++c) {
    if (copy[c] >= 0) continue;
    const int id = cm.num_vertices();
    const int v = fv[c];
    cm.orig.push_back(v);
    copy[c] = id;
    for (int dir = 0; dir < 2; ++dir) {
      // Leave the face through the side starting at v (dir 0) or ending at v (dir 1).
      int f = c / 3, k = c % 3;
      int side = dir == 0 ? k : (k + 2) % 3;
      for (;;) {
        const int e = face_edge[3 * f + side];
        if (is_cut[static_cast<size_t>(e)] || topo.is_boundary(e)) break;
        const int g = topo.edge_face[static_cast<size_t>(e)][0] == f ? topo.edge_face[static_cast<size_t>(e)][1]
                                                                     : topo.edge_face[static_cast<size_t>(e)][0];
        const int kg = fv[3 * g] == v ? 0 : fv[3 * g + 1] == v ? 1 : 2;
        ORB_ASSERT(fv[3 * g + kg] == v, "vertex not in face");
        if (copy[3 * g + kg] >= 0) break;  // the fan closed
        copy[3 * g + kg] = id;
        side = face_edge[3 * g + kg] == e ? (kg + 2) % 3 : kg;  // the other side of g at v
        f = g;
      }
    }
  }
  cm.flipped.assign(nf, 0);
  // If every uncut interior edge is used in opposite directions by its two faces (an oriented
  // input), the walk below would reverse no face and find no conflict: it is skipped.
  bool consistent = true;
  for (int f = 0; f < nf && orient && consistent; ++f)
    for (int k = 0; k < 3; ++k) {
      const int e = face_edge[3 * f + k];
      if (is_cut[static_cast<size_t>(e)] || topo.is_boundary(e) || topo.edge_face[static_cast<size_t>(e)][0] != f) continue;
      const int g = topo.edge_face[static_cast<size_t>(e)][1];
      const int a = fv[3 * f + k], b = fv[3 * f + (k + 1) % 3];
      const int kg = corner_of(m, g, a) % 3;
      if (fv[3 * g + (kg + 1) % 3] == b) {  // g also runs a -> b
        consistent = false;
        break;
      }
    }
  if (orient && !consistent) {
    for_each_face_crossing(m, topo, is_cut, [&](int f, int k, int, int g, bool g_seen) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      const int kg = corner_of(m, g, a) % 3;
      const bool same_dir = m.F(g, (kg + 1) % 3) == b;  // g also runs a -> b
      const char want = cm.flipped[f] ^ static_cast<char>(same_dir);
      if (!g_seen) {
        cm.flipped[g] = want;
      } else if (cm.flipped[g] != want) {
        std::ostringstream s;
        s << "the cut surface is not orientable (faces " << f << " and " << g << " across edge " << a << "-" << b
          << ")";
        throw MeshError(s.str());
      }
    });
    for (int f = 0; f < nf; ++f)
      if (cm.flipped[f]) std::swap(cm.F(f, 1), cm.F(f, 2));
  }
  // Boundary loops (only meaningful once faces are oriented): a face side is on the cut boundary
  // iff its original edge is boundary or cut.
  if (!orient) return cm;
  const int nv = cm.num_vertices();
  std::vector<int> next(nv, -1);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = cm.F(f, k), b = cm.F(f, (k + 1) % 3);
      // A reversed face (a, c, b) has the sides of (a, b, c) in the order 2, 1, 0.
      const int e = topo.face_edge[3 * static_cast<size_t>(f) + (cm.flipped[f] ? 2 - k : k)];
      if (is_cut[e] || topo.is_boundary(e)) {
        if (next[a] >= 0) {
          std::ostringstream s;
          s << "cut mesh is not manifold at vertex " << cm.orig[a];
          throw MeshError(s.str());
        }
        next[a] = b;
      }
    }
  std::vector<char> used(nv, 0);
  for (int v = 0; v < nv; ++v) {
    if (next[v] < 0 || used[v]) continue;
    std::vector<int> loop;
    for (int w = v; !used[w]; w = next[w]) {
      used[w] = 1;
      loop.push_back(w);
      ORB_ASSERT(next[w] >= 0, "open boundary chain");
    }
    cm.boundary_loops.push_back(std::move(loop));
  }
  return cm;
}

}  // namespace orb

namespace orb {

DoubleCover orientation_double_cover(const TriMesh& m, const EdgeTopology& topo) {
  const int nf = m.num_faces();
  DSU dsu(6 * nf);  // corner (sheet s, face f, k) -> 3*(s*nf + f) + k
  auto corner = [&](int s, int f, int v) { return 3 * (s * nf + f) + corner_of(m, f, v) % 3; };
  for (int e = 0; e < topo.num_edges(); ++e) {
    if (topo.is_boundary(e)) continue;
    const int f = topo.edge_face[e][0], g = topo.edge_face[e][1];
    const int a = topo.edge_v[e][0], b = topo.edge_v[e][1];
    const int ka = corner_of(m, f, a) % 3;
    const bool f_ab = m.F(f, (ka + 1) % 3) == b;
    const int kg = corner_of(m, g, a) % 3;
    const bool g_ab = m.F(g, (kg + 1) % 3) == b;
    const bool consistent = f_ab != g_ab;
    for (int s = 0; s < 2; ++s) {
      const int t = consistent ? s : 1 - s;
      for (int v : {a, b}) dsu.unite(corner(s, f, v), corner(t, g, v));
    }
  }
  DoubleCover dc;
  std::vector<int> id(6 * nf, -1);
  dc.mesh.F.resize(2 * nf, 3);
  std::vector<int> base;
  for (int c = 0; c < 6 * nf; ++c) {
    const int r = dsu.find(c);
    if (id[r] < 0) {
      id[r] = static_cast<int>(base.size());
      base.push_back(m.F((c / 3) % nf, c % 3));
    }
  }
  for (int s = 0; s < 2; ++s)
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int kk = s == 0 ? k : (k == 0 ? 0 : 3 - k);
        dc.mesh.F(s * nf + f, kk) = id[dsu.find(3 * (s * nf + f) + k)];
      }
  dc.mesh.V.resize(static_cast<int>(base.size()), 3);
  for (size_t i = 0; i < base.size(); ++i) dc.mesh.V.row(i) = m.V.row(base[i]);
  dc.base_vertex = std::move(base);
  return dc;
}

ShortestPathTree shortest_path_tree(const TriMesh& m, const EdgeTopology& topo, const std::vector<int>& sources) {
  const int nv = m.num_vertices();
  ShortestPathTree t;
  t.dist.assign(nv, std::numeric_limits<double>::infinity());
  t.parent.assign(nv, -1);
  t.parent_edge.assign(nv, -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (int s : sources) {
    ORB_ASSERT(s >= 0 && s < nv, "source out of range");
    t.dist[s] = 0;
    pq.push({0, s});
  }
  while (!pq.empty()) {
    auto [d, v] = pq.top();
    pq.pop();
    if (d > t.dist[v]) continue;
    for (int i = topo.vert_edge_start[v]; i < topo.vert_edge_start[v + 1]; ++i) {
      const int e = topo.vert_edge[i];
      const int w = topo.edge_v[e][0] == v ? topo.edge_v[e][1] : topo.edge_v[e][0];
      const double nd = d + (m.V.row(v) - m.V.row(w)).norm();
      if (nd < t.dist[w]) {
        t.dist[w] = nd;
        t.parent[w] = v;
        t.parent_edge[w] = e;
        pq.push({nd, w});
      }
    }
  }
  return t;
}

std::vector<std::vector<int>> homology_cycles(const TriMesh& m, const EdgeTopology& topo, int root) {
  const int nv = m.num_vertices(), nf = m.num_faces(), ne = topo.num_edges();
  // Shortest-path tree.
  const ShortestPathTree tree = shortest_path_tree(m, topo, {root});
  const std::vector<int>& parent = tree.parent;
  const std::vector<int>& parent_edge = tree.parent_edge;
  std::vector<char> in_tree(ne, 0), in_cotree(ne, 0);
  for (int v = 0; v < nv; ++v) if (parent_edge[v] >= 0) in_tree[parent_edge[v]] = 1;
  // Dual spanning tree over faces through edges not in the tree.
  for_each_face_crossing(m, topo, in_tree, [&](int, int, int e, int, bool g_seen) {
    if (!g_seen) in_cotree[e] = 1;
  });
  std::vector<std::vector<int>> cycles;
  for (int e = 0; e < ne; ++e) {
    if (in_tree[e] || in_cotree[e] || topo.is_boundary(e)) continue;
    std::vector<int> pu, pv;
    for (int x = topo.edge_v[e][0]; x >= 0; x = parent[x]) pu.push_back(x);
    for (int x = topo.edge_v[e][1]; x >= 0; x = parent[x]) pv.push_back(x);
    if (pu.empty() || pv.empty() || pu.back() != root || pv.back() != root) continue;  // other component
    // Trim the common part towards the root, keeping the lowest common ancestor once.
    while (pu.size() > 1 && pv.size() > 1 && pu[pu.size() - 2] == pv[pv.size() - 2]) { pu.pop_back(); pv.pop_back(); }
    std::vector<int> cyc(pu.rbegin(), pu.rend());  // lca ... u
    for (size_t i = 0; i + 1 < pv.size(); ++i) cyc.push_back(pv[i]);  // v ... (child of lca)
    cycles.push_back(std::move(cyc));
  }
  return cycles;
}

std::vector<std::vector<int>> boundary_vertex_sets(const TriMesh& m, const EdgeTopology& topo) {
  const int n = m.num_vertices();
  DSU dsu(n);
  std::vector<char> onb(n, 0);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (topo.is_boundary(e)) {
      dsu.unite(topo.edge_v[e][0], topo.edge_v[e][1]);
      onb[topo.edge_v[e][0]] = onb[topo.edge_v[e][1]] = 1;
    }
  std::vector<int> slot(n, -1);
  std::vector<std::vector<int>> sets;
  for (int v = 0; v < n; ++v) {
    if (!onb[v]) continue;
    const int r = dsu.find(v);
    if (slot[r] < 0) { slot[r] = static_cast<int>(sets.size()); sets.emplace_back(); }
    sets[slot[r]].push_back(v);
  }
  return sets;
}

TriMesh to_trimesh(const CutMesh& c, const TriMesh& original) {
  TriMesh t;
  t.V.resize(c.num_vertices(), 3);
  for (int i = 0; i < c.num_vertices(); ++i) t.V.row(i) = original.V.row(c.orig[i]);
  t.F = c.F;
  return t;
}

}  // namespace orb
