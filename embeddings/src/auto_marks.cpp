#include "orbifold/embeddings/auto_marks.h"
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {

/// The vertex graph with its edge lengths (CSR, neighbours in the faces' order), built from the
/// faces alone (no EdgeTopology: only corners need one); on_boundary[v] = 1 for the vertices of
/// edges with a single face. Each arc holds its neighbour and its length side by side (12 bytes,
/// packed): a vertex settled by Dijkstra reads one run of memory, not one in each of two arrays.
#pragma pack(push, 4)
struct Arc {
  int to;
  double length;
};
#pragma pack(pop)
static_assert(sizeof(Arc) == 12, "Arc is packed to 12 bytes");

struct LengthGraph {
  std::vector<int> start;  // #V + 1: the arcs of v are arc[start[v], start[v + 1])
  std::vector<Arc> arc;
};

LengthGraph length_graph(const TriMesh& m, std::vector<char>& on_boundary) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  LengthGraph g;
  g.start.assign(nv + 1, 0);  // first counts two entries per face corner, duplicates included
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k);
      if (a < 0 || a >= nv)
        throw MeshError("face " + std::to_string(f) + " has vertex index " + std::to_string(a) + " outside [0, " +
                        std::to_string(nv) + ")");
      g.start[a + 1] += 2;
    }
  for (int v = 0; v < nv; ++v) g.start[v + 1] += g.start[v];
  std::vector<int> nbr(g.start[nv]);
  {
    std::vector<int> fill(g.start.begin(), g.start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k);
        nbr[fill[a]++] = m.F(f, (k + 1) % 3);
        nbr[fill[a]++] = m.F(f, (k + 2) % 3);
      }
  }
  // Each edge appears once per face on it: keep one of each (the first met: the distances do
  // not depend on the neighbours' order), and mark the edges seen once (boundary).
  on_boundary.assign(nv, 0);
  std::vector<int> stamp(nv, -1), count(nv, 0);
  int out = 0;  // nbr is compacted in place: the kept neighbours of v end up at [start[v], out)
  for (int v = 0; v < nv; ++v) {
    const int b = g.start[v], e = g.start[v + 1];
    const int first = out;
    g.start[v] = first;
    for (int i = b; i < e; ++i) {
      const int w = nbr[i];
      if (stamp[w] != v) {
        stamp[w] = v;
        count[w] = 1;
        nbr[out++] = w;
      } else {
        ++count[w];
      }
    }
    for (int i = first; i < out; ++i)
      if (count[nbr[i]] == 1) on_boundary[v] = on_boundary[nbr[i]] = 1;
  }
  g.start[nv] = out;
  g.arc.resize(out);
  for (int v = 0; v < nv; ++v)
    for (int i = g.start[v]; i < g.start[v + 1]; ++i)
      g.arc[i] = {nbr[i], (m.V.row(v) - m.V.row(nbr[i])).norm()};  // as shortest_path_tree measures it
  return g;
}

/// Monotone priority queue of vertices for Dijkstra: a radix heap over the bit patterns of the
/// (non-negative) distances, which order like the distances. Keys pushed are never below the last
/// key popped while the heap was not empty (Dijkstra's keys only grow); stale entries are skipped
/// by the caller.
class RadixHeap {
public:
  bool empty() const { return size_ == 0; }
  void push(double key, int v) {
    if (size_ == 0) last_ = 0;  // empty: any key is allowed again (a new run may start at 0)
    const std::uint64_t k = bits(key);
    bucket_[slot(k)].push_back({k, v});
    ++size_;
  }
  /// The vertex of a smallest key, and that key.
  std::pair<double, int> pop() {
    if (bucket_[0].empty()) {
      int i = 1;
      while (bucket_[i].empty()) ++i;
      std::uint64_t lo = bucket_[i][0].first;
      for (const auto& e : bucket_[i]) lo = std::min(lo, e.first);
      last_ = lo;
      for (const auto& e : bucket_[i]) bucket_[slot(e.first)].push_back(e);
      bucket_[i].clear();
    }
    const auto e = bucket_[0].back();
    bucket_[0].pop_back();
    --size_;
    double key;
    std::memcpy(&key, &e.first, sizeof key);
    return {key, e.second};
  }

private:
  static std::uint64_t bits(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    return b;
  }
  int slot(std::uint64_t k) const { return k == last_ ? 0 : 64 - __builtin_clzll(k ^ last_); }
  std::vector<std::pair<std::uint64_t, int>> bucket_[65];
  std::uint64_t last_ = 0;
  size_t size_ = 0;
};

/// d <- min(d, edge-length distance to the nearest of src), visiting only the vertices where d
/// drops. Exact (the same numbers as a full Dijkstra followed by the min): d is a minimum of
/// Dijkstra distances, so d[w] <= d[u] + len(u, w) for every edge (in floating point too), and a
/// vertex whose distance drops is reached through vertices whose distance drops as well; any
/// label-setting order gives the same fixed point d[w] = min over settled u of d[u] + len(u, w).
void lower_to_distance(const LengthGraph& g, const std::vector<int>& src, std::vector<double>& d, RadixHeap& heap) {
  for (int s : src)
    if (d[s] > 0) {
      d[s] = 0;
      heap.push(0.0, s);
    }
  const int* start = g.start.data();
  const Arc* arc = g.arc.data();
  double* dist = d.data();
  const double inf = std::numeric_limits<double>::infinity();
  while (!heap.empty()) {
    const auto [dv, v] = heap.pop();
    if (dv > dist[v]) continue;  // stale: v was reached shorter since
    for (const Arc* a = arc + start[v], *e = arc + start[v + 1]; a != e; ++a) {
      const double nd = dv + a->length;
      const int w = a->to;
      if (nd < dist[w]) {
        if (dist[w] == inf) {  // first reached: fetch its arcs now, they are read when w is settled
          __builtin_prefetch(arc + start[w]);
          __builtin_prefetch(arc + start[w + 1] - 1);
        }
        dist[w] = nd;
        heap.push(nd, w);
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
    RadixHeap heap;  // empty between runs; its buckets keep their memory
    if (!bverts.empty()) lower_to_distance(lg, bverts, dist_b, heap);
    // Closed mesh: start far from vertex 0; otherwise far from the chosen corners.
    std::vector<double> dmin(m.num_vertices(), inf);
    lower_to_distance(lg, chosen.empty() ? std::vector<int>{0} : chosen, dmin, heap);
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
      if (j + 1 < cones_idx.size()) lower_to_distance(lg, {best}, dmin, heap);
    }
  }
  return out;
}

}  // namespace orb
