#include "orbifold/embeddings/auto_marks.h"
#include <algorithm>
#include <limits>
#include <string>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {

/// The vertex graph with its edge lengths (CSR, neighbours in increasing order), built from the
/// faces alone (no EdgeTopology: only corners need one); on_boundary[v] = 1 for the vertices of
/// edges with a single face.
struct LengthGraph {
  std::vector<int> start, next;
  std::vector<double> length;
};

LengthGraph length_graph(const TriMesh& m, std::vector<char>& on_boundary) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  LengthGraph g;
  g.start.assign(nv + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k);
      if (a < 0 || a >= nv)
        throw MeshError("face " + std::to_string(f) + " has vertex index " + std::to_string(a) + " outside [0, " +
                        std::to_string(nv) + ")");
      g.start[a + 1] += 2;
    }
  for (int v = 0; v < nv; ++v) g.start[v + 1] += g.start[v];
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  g.next.resize(g.start[nv]);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k);
      g.next[fill[a]++] = m.F(f, (k + 1) % 3);
      g.next[fill[a]++] = m.F(f, (k + 2) % 3);
    }
  // Each edge appears once per face on it: sort each vertex's list, keep one of each, and mark
  // the edges seen once (boundary).
  on_boundary.assign(nv, 0);
  int out = 0;
  for (int v = 0; v < nv; ++v) {
    const int b = g.start[v], e = g.start[v + 1];
    std::sort(g.next.begin() + b, g.next.begin() + e);
    g.start[v] = out;
    for (int i = b; i < e;) {
      int j = i + 1;
      while (j < e && g.next[j] == g.next[i]) ++j;
      if (j - i == 1) on_boundary[v] = on_boundary[g.next[i]] = 1;
      g.next[out++] = g.next[i];
      i = j;
    }
  }
  g.start[nv] = out;
  g.next.resize(out);
  g.length.resize(out);
  for (int v = 0; v < nv; ++v)
    for (int i = g.start[v]; i < g.start[v + 1]; ++i)
      g.length[i] = (m.V.row(v) - m.V.row(g.next[i])).norm();  // as shortest_path_tree measures it
  return g;
}

/// Vertices keyed by their entry of d (which only decreases while queued): a 4-ary min-heap with
/// decrease-key, so each vertex is queued at most once (fewer and cheaper moves than a binary
/// heap of (distance, vertex) pairs with stale entries).
class VertexHeap {
public:
  VertexHeap(const std::vector<double>& d) : d_(d), slot_(d.size(), -1) {}
  bool empty() const { return heap_.empty(); }
  /// Queues v or moves it up after d[v] dropped.
  void push_or_decrease(int v) {
    if (slot_[v] < 0) {
      slot_[v] = static_cast<int>(heap_.size());
      heap_.push_back(v);
    }
    up(slot_[v]);
  }
  int pop() {
    const int top = heap_[0];
    slot_[top] = -1;
    const int last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      slot_[last] = 0;
      down(0);
    }
    return top;
  }

private:
  void place(int i, int v) {
    heap_[i] = v;
    slot_[v] = i;
  }
  void up(int i) {
    const int v = heap_[i];
    const double key = d_[v];
    while (i > 0) {
      const int p = (i - 1) / 4;
      if (!(key < d_[heap_[p]])) break;
      place(i, heap_[p]);
      i = p;
    }
    place(i, v);
  }
  void down(int i) {
    const int n = static_cast<int>(heap_.size());
    const int v = heap_[i];
    const double key = d_[v];
    while (true) {
      const int c0 = 4 * i + 1;
      if (c0 >= n) break;
      int best = c0;
      const int c_end = std::min(c0 + 4, n);
      for (int c = c0 + 1; c < c_end; ++c)
        if (d_[heap_[c]] < d_[heap_[best]]) best = c;
      if (!(d_[heap_[best]] < key)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, v);
  }
  const std::vector<double>& d_;
  std::vector<int> slot_, heap_;
};

/// d <- min(d, edge-length distance to the nearest of src), visiting only the vertices where d
/// drops. Exact (the same numbers as a full Dijkstra followed by the min): d is a minimum of
/// Dijkstra distances, so d[w] <= d[u] + len(u, w) for every edge (in floating point too), and a
/// vertex whose distance drops is reached through vertices whose distance drops as well; any
/// label-setting order gives the same fixed point d[w] = min over settled u of d[u] + len(u, w).
void lower_to_distance(const LengthGraph& g, const std::vector<int>& src, std::vector<double>& d) {
  VertexHeap heap(d);
  for (int s : src)
    if (d[s] > 0) {
      d[s] = 0;
      heap.push_or_decrease(s);
    }
  while (!heap.empty()) {
    const int v = heap.pop();
    const double dv = d[v];
    for (int i = g.start[v]; i < g.start[v + 1]; ++i) {
      const int w = g.next[i];
      const double nd = dv + g.length[i];
      if (nd < d[w]) {
        d[w] = nd;
        heap.push_or_decrease(w);
      }
    }
  }
}

}  // namespace

std::vector<int> suggest_marks(const TriMesh& m, const WallpaperGroup& group) {
  std::vector<char> onb;
  const LengthGraph lg = length_graph(m, onb);
  std::vector<int> bverts;
  for (int v = 0; v < m.num_vertices(); ++v) if (onb[v]) bverts.push_back(v);
  const auto marks = group.marks();
  std::vector<int> cones_idx, corners_idx;
  for (size_t i = 0; i < marks.size(); ++i)
    (marks[i].kind == RoleKind::Cone ? cones_idx : corners_idx).push_back(static_cast<int>(i));
  std::vector<int> out(marks.size(), -1);
  // Corners: walk the first boundary loop, split by arc length.
  std::vector<int> chosen;
  if (!corners_idx.empty()) {
    const EdgeTopology t(m);
    std::vector<std::vector<int>> badj(m.num_vertices());
    for (int e = 0; e < t.num_edges(); ++e)
      if (t.is_boundary(e)) {
        badj[t.edge_v[e][0]].push_back(t.edge_v[e][1]);
        badj[t.edge_v[e][1]].push_back(t.edge_v[e][0]);
      }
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
