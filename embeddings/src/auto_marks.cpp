#include "orbifold/embeddings/auto_marks.h"
#include <algorithm>
#include <limits>
#include <queue>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {

/// The vertex graph with its edge lengths, CSR in EdgeTopology's order around each vertex.
struct LengthGraph {
  std::vector<int> start, next;
  std::vector<double> length;
};

LengthGraph length_graph(const TriMesh& m, const EdgeTopology& t) {
  LengthGraph g;
  g.start = t.vert_edge_start;
  g.next.resize(t.vert_edge.size());
  g.length.resize(t.vert_edge.size());
  for (int v = 0; v < m.num_vertices(); ++v)
    for (int i = t.vert_edge_start[v]; i < t.vert_edge_start[v + 1]; ++i) {
      const int e = t.vert_edge[i];
      const int w = t.edge_v[e][0] == v ? t.edge_v[e][1] : t.edge_v[e][0];
      g.next[i] = w;
      g.length[i] = (m.V.row(v) - m.V.row(w)).norm();  // as shortest_path_tree measures it
    }
  return g;
}

/// d <- min(d, edge-length distance to the nearest of src), visiting only the vertices where d
/// drops. Exact (the same numbers as a full Dijkstra followed by the min): d is a minimum of
/// Dijkstra distances, so d[w] <= d[u] + len(u, w) for every edge (in floating point too), and a
/// vertex whose distance drops is reached through vertices whose distance drops as well.
void lower_to_distance(const LengthGraph& g, const std::vector<int>& src, std::vector<double>& d) {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
  for (int s : src)
    if (d[s] > 0) {
      d[s] = 0;
      pq.push({0.0, s});
    }
  while (!pq.empty()) {
    const auto [dv, v] = pq.top();
    pq.pop();
    if (dv > d[v]) continue;
    for (int i = g.start[v]; i < g.start[v + 1]; ++i) {
      const int w = g.next[i];
      const double nd = dv + g.length[i];
      if (nd < d[w]) {
        d[w] = nd;
        pq.push({nd, w});
      }
    }
  }
}

}  // namespace

std::vector<int> suggest_marks(const TriMesh& m, const WallpaperGroup& group) {
  EdgeTopology t(m);
  std::vector<char> onb(m.num_vertices(), 0);
  std::vector<std::vector<int>> badj(m.num_vertices());
  std::vector<int> bverts;
  for (int e = 0; e < t.num_edges(); ++e)
    if (t.is_boundary(e)) {
      for (int v : t.edge_v[e]) onb[v] = 1;
      badj[t.edge_v[e][0]].push_back(t.edge_v[e][1]);
      badj[t.edge_v[e][1]].push_back(t.edge_v[e][0]);
    }
  for (int v = 0; v < m.num_vertices(); ++v) if (onb[v]) bverts.push_back(v);
  const auto marks = group.marks();
  std::vector<int> cones_idx, corners_idx;
  for (size_t i = 0; i < marks.size(); ++i)
    (marks[i].kind == RoleKind::Cone ? cones_idx : corners_idx).push_back(static_cast<int>(i));
  std::vector<int> out(marks.size(), -1);
  // Corners: walk the first boundary loop, split by arc length.
  std::vector<int> chosen;
  if (!corners_idx.empty()) {
    if (bverts.empty()) throw MeshError("group " + group.conway + " needs boundary corners but the mesh has no boundary");
    std::vector<int> loop = {bverts.front()};
    int prev = -1, cur = bverts.front();
    while (true) {
      int nxt = -1;
      for (int w : badj[cur]) if (w != prev) { nxt = w; break; }
      if (nxt < 0 || nxt == loop.front()) break;
      loop.push_back(nxt);
      prev = cur;
      cur = nxt;
      if (loop.size() > bverts.size()) break;
    }
    // Orient the loop along the face orientation so corner order is CCW.
    {
      const int a = loop[0], b = loop[1];
      const int e = t.find_edge(a, b);
      const int f = t.edge_face[e][0];
      for (int k = 0; k < 3; ++k)
        if (m.F(f, k) == b && m.F(f, (k + 1) % 3) == a) { std::reverse(loop.begin() + 1, loop.end()); break; }
    }
    if (loop.size() < 2 * corners_idx.size()) throw MeshError("mesh boundary too short for the group's corners");
    std::vector<double> arc(loop.size() + 1, 0);
    for (size_t i = 0; i < loop.size(); ++i)
      arc[i + 1] = arc[i] + (m.V.row(loop[i]) - m.V.row(loop[(i + 1) % loop.size()])).norm();
    for (size_t j = 0; j < corners_idx.size(); ++j) {
      const double target = arc.back() * j / corners_idx.size();
      size_t best = 0;
      for (size_t i = 0; i < loop.size(); ++i)
        if (std::abs(arc[i] - target) < std::abs(arc[best] - target)) best = i;
      out[corners_idx[j]] = loop[best];
      chosen.push_back(loop[best]);
    }
  }
  if (!cones_idx.empty()) {
    const LengthGraph lg = length_graph(m, t);
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<double> dist_b(m.num_vertices(), bverts.empty() ? 1e300 : inf);
    if (!bverts.empty()) lower_to_distance(lg, bverts, dist_b);
    // Closed mesh: start far from vertex 0; otherwise far from the chosen corners.
    std::vector<double> dmin(m.num_vertices(), inf);
    lower_to_distance(lg, chosen.empty() ? std::vector<int>{0} : chosen, dmin);
    for (size_t j = 0; j < cones_idx.size(); ++j) {
      int best = -1;
      double bestv = -1;
      for (int v = 0; v < m.num_vertices(); ++v) {
        if (onb[v]) continue;
        double s = std::min(dmin[v], bverts.empty() ? 1e300 : 2.0 * dist_b[v]);
        if (s > bestv && std::isfinite(s)) { bestv = s; best = v; }
      }
      if (best < 0) throw MeshError("not enough interior vertices for the group's cones");
      out[cones_idx[j]] = best;
      chosen.push_back(best);
      // dmin <- min(dmin, distance to best), only where it drops; not needed after the last cone.
      if (j + 1 < cones_idx.size()) lower_to_distance(lg, {best}, dmin);
    }
  }
  return out;
}

}  // namespace orb
