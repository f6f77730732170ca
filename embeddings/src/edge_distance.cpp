#include "orbifold/embeddings/edge_distance.h"
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include "orbifold/core/errors.h"

namespace orb {

namespace {

/// Graph ids by first appearance in the faces (then the vertices of no face, in order): the
/// faces of a mesh are usually stored in a spatially coherent order, so the vertices a Dijkstra
/// front settles together sit together in memory.
void number_by_faces(const TriMesh& m, EdgeLengthGraph& g) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  const int* F = m.F.data();
  g.graph_vertex.assign(nv, -1);
  g.mesh_vertex.resize(nv);
  int next = 0;
  for (long long i = 0; i < 3LL * nf; ++i) {
    const int a = F[i];
    if (a < 0 || a >= nv)
      throw MeshError("face " + std::to_string(i / 3) + " has vertex index " + std::to_string(a) + " outside [0, " +
                      std::to_string(nv) + ")");
    if (g.graph_vertex[a] < 0) {
      g.graph_vertex[a] = next;
      g.mesh_vertex[next++] = a;
    }
  }
  for (int v = 0; v < nv; ++v)
    if (g.graph_vertex[v] < 0) {
      g.graph_vertex[v] = next;
      g.mesh_vertex[next++] = v;
    }
}

double length(const TriMesh& m, int a, int b) { return (m.V.row(a) - m.V.row(b)).norm(); }

/// The shortest and longest arc (self-loops aside); NaN makes the range unusable (lo = -1).
struct LengthRange {
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  void add(double l) {
    if (!(l >= 0)) lo = -1;  // NaN (lengths are never negative)
    lo = std::min(lo, l);
    hi = std::max(hi, l);
  }
};

/// Closed-surface fast path: one arc per face corner (to the corner's next vertex). It is the
/// whole neighbour list exactly when, at every vertex, the next vertices are distinct, none is
/// the vertex itself, and they are the previous vertices as well (then every edge at the vertex
/// lies on exactly two faces: no boundary). Returns false otherwise (g.arc is then garbage).
bool corner_arcs(const TriMesh& m, EdgeLengthGraph& g, LengthRange& range) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  const int* F = m.F.data();
  const int* gid = g.graph_vertex.data();
  g.start.assign(nv + 1, 0);
  for (long long i = 0; i < 3LL * nf; ++i) ++g.start[gid[F[i]] + 1];
  for (int v = 0; v < nv; ++v) g.start[v + 1] += g.start[v];
  g.arc.resize(3 * static_cast<size_t>(nf));
  {
    std::vector<int> fill(g.start.begin(), g.start.end() - 1);
    for (int f = 0; f < nf; ++f) {
      const int c[3] = {gid[F[3 * f]], gid[F[3 * f + 1]], gid[F[3 * f + 2]]};
      for (int k = 0; k < 3; ++k) {
        LengthArc& r = g.arc[fill[c[k]]++];
        r.to = c[(k + 1) % 3];
        const int prev = c[(k + 2) % 3];
        std::memcpy(&r.length, &prev, sizeof prev);  // the previous vertex, until the length replaces it
      }
    }
  }
  std::vector<int> stamp(nv, -1);
  LengthArc* arc = g.arc.data();
  for (int v = 0; v < nv; ++v) {
    LengthArc *b = arc + g.start[v], *e = arc + g.start[v + 1];
    for (LengthArc* r = b; r != e; ++r) {
      if (r->to == v || stamp[r->to] == v) return false;
      stamp[r->to] = v;
    }
    const int mv = g.mesh_vertex[v];
    for (LengthArc* r = b; r != e; ++r) {
      int prev;
      std::memcpy(&prev, &r->length, sizeof prev);
      if (stamp[prev] != v) return false;
      stamp[prev] = -2 - v;  // matched once: a repeated previous vertex fails
      r->length = length(m, mv, g.mesh_vertex[r->to]);
      range.add(r->length);
    }
  }
  g.on_boundary.assign(nv, 0);
  return true;
}

/// Any mesh: two entries per face corner, one kept per neighbour, the edges seen once mark the
/// boundary.
void general_arcs(const TriMesh& m, EdgeLengthGraph& g, LengthRange& range) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  const int* F = m.F.data();
  const int* gid = g.graph_vertex.data();
  g.start.assign(nv + 1, 0);
  for (long long i = 0; i < 3LL * nf; ++i) g.start[gid[F[i]] + 1] += 2;
  for (int v = 0; v < nv; ++v) g.start[v + 1] += g.start[v];
  std::vector<int> nbr(g.start[nv]);
  {
    std::vector<int> fill(g.start.begin(), g.start.end() - 1);
    for (int f = 0; f < nf; ++f) {
      const int c[3] = {gid[F[3 * f]], gid[F[3 * f + 1]], gid[F[3 * f + 2]]};
      for (int k = 0; k < 3; ++k) {
        nbr[fill[c[k]]++] = c[(k + 1) % 3];
        nbr[fill[c[k]]++] = c[(k + 2) % 3];
      }
    }
  }
  g.on_boundary.assign(nv, 0);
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
      if (count[nbr[i]] == 1) g.on_boundary[v] = g.on_boundary[nbr[i]] = 1;
  }
  g.start[nv] = out;
  g.arc.resize(out);
  for (int v = 0; v < nv; ++v)
    for (int i = g.start[v]; i < g.start[v + 1]; ++i) {
      g.arc[i] = {nbr[i], length(m, g.mesh_vertex[v], g.mesh_vertex[nbr[i]])};
      if (nbr[i] != v) range.add(g.arc[i].length);
    }
}

/// Bucket width half the shortest arc (self-loops aside): an arc out of bucket i then always
/// lands in a later bucket, in floating point too, and at most bucket_count - 1 buckets on.
/// Too uneven lengths (many buckets), a zero, infinite or NaN length: radix heap (bucket_count 0).
void choose_queue(EdgeLengthGraph& g, const LengthRange& range) {
  constexpr int kMaxBuckets = 64;
  g.bucket_count = 0;
  g.inverse_bucket_width = 0;
  if (!(range.lo > 0) || !(range.hi < std::numeric_limits<double>::infinity())) return;
  const double inv = 2.0 / range.lo;
  const double span = range.hi * inv;  // buckets an arc can jump
  if (!(span < kMaxBuckets - 3)) return;
  g.inverse_bucket_width = inv;
  g.bucket_count = static_cast<int>(std::ceil(span)) + 3;
}

}  // namespace

EdgeLengthGraph edge_length_graph(const TriMesh& m) {
  EdgeLengthGraph g;
  number_by_faces(m, g);
  LengthRange range;
  if (!corner_arcs(m, g, range)) {
    range = LengthRange();
    general_arcs(m, g, range);
  }
  choose_queue(g, range);
  return g;
}

EdgeLengthGraph edge_length_graph(int nv, const std::vector<std::pair<std::pair<int, int>, double>>& edges) {
  EdgeLengthGraph g;
  g.mesh_vertex.resize(nv);
  g.graph_vertex.resize(nv);
  for (int v = 0; v < nv; ++v) g.mesh_vertex[v] = g.graph_vertex[v] = v;
  g.start.assign(nv + 1, 0);
  for (const auto& [e, l] : edges) {
    ORB_ASSERT(e.first >= 0 && e.first < nv && e.second >= 0 && e.second < nv && l >= 0, "edge out of range");
    ++g.start[e.first + 1];
    ++g.start[e.second + 1];
  }
  for (int v = 0; v < nv; ++v) g.start[v + 1] += g.start[v];
  g.arc.resize(g.start[nv]);
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  LengthRange range;
  for (const auto& [e, l] : edges) {
    g.arc[fill[e.first]++] = {e.second, l};
    g.arc[fill[e.second]++] = {e.first, l};
    if (e.first != e.second) range.add(l);
  }
  g.on_boundary.assign(nv, 0);
  choose_queue(g, range);
  return g;
}

std::vector<double> DistanceLowering::distances(const EdgeLengthGraph& g, const std::vector<int>& sources) {
  std::vector<double> d(g.num_vertices(), std::numeric_limits<double>::infinity());
  lower(g, sources, d, true);
  return d;
}

void DistanceLowering::lower_to_distance(const EdgeLengthGraph& g, const std::vector<int>& sources,
                                         std::vector<double>& d) {
  ORB_ASSERT(static_cast<int>(d.size()) == g.num_vertices(), "distance field size differs from the graph's");
  lower(g, sources, d, false);
}

void DistanceLowering::lower(const EdgeLengthGraph& g, const std::vector<int>& sources, std::vector<double>& d,
                             bool fresh) {
  for (int s : sources) ORB_ASSERT(s >= 0 && s < g.num_vertices(), "distance source outside the graph");
  if (g.bucket_count > 0) {
    if (!fresh) {
      if (reached_.size() != d.size() || run_ == std::numeric_limits<int>::max()) {
        reached_.assign(d.size(), 0);
        run_ = 0;
      }
      ++run_;
    }
    if (bucket_.size() < static_cast<size_t>(g.bucket_count)) bucket_.resize(g.bucket_count);
    for (int s : sources)
      if (d[s] > 0) {
        d[s] = 0;
        if (!fresh) reached_[s] = run_;
        bucket_[0].push_back(s);
      }
    if (fresh) lower_buckets<true>(g, d);
    else lower_buckets<false>(g, d);
  } else {
    for (int s : sources)
      if (d[s] > 0) {
        d[s] = 0;
        radix_[0].push_back({0, s});
      }
    lower_radix(g, d);
  }
}

/// Dial's buckets of width 1 / inverse_bucket_width <= half the shortest arc: relaxing the arcs
/// of a vertex of bucket i only fills later buckets, so when bucket i is reached its vertices
/// are final and are settled in any order; the fixed point d[w] = min over u of d[u] + len(u, w)
/// is the one any label-setting order reaches. Entries are vertex ids; the key is read from d.
/// A vertex is queued again only when its bucket changes (stale entries: d[v] left the bucket).
/// kFresh: d was all +inf, so "queued in this run" is d[w] < inf (no reached_ stamps).
template <bool kFresh>
void DistanceLowering::lower_buckets(const EdgeLengthGraph& g, std::vector<double>& d) {
  const int nb = g.bucket_count;
  const double inv = g.inverse_bucket_width;
  const int* start = g.start.data();
  const LengthArc* arc = g.arc.data();
  double* dist = d.data();
  int* reached = reached_.data();
  const int run = run_;
  const double inf = std::numeric_limits<double>::infinity();
  size_t pending = bucket_[0].size();
  long long cur = 0;
  int slot = 0;  // cur % nb
  while (pending > 0) {
    std::vector<int>& b = bucket_[slot];
    for (size_t i = 0; i < b.size(); ++i) {
      const int v = b[i];
      const double dv = dist[v];
      if (static_cast<long long>(dv * inv) != cur) continue;  // stale: settled in an earlier bucket
      for (const LengthArc *a = arc + start[v], *e = arc + start[v + 1]; a != e; ++a) {
        const double nd = dv + a->length;
        const int w = a->to;
        const double old = dist[w];
        if (nd < old) {
          const long long k = static_cast<long long>(nd * inv);
          const bool queued = kFresh ? old != inf : reached[w] == run;
          if (!queued || static_cast<long long>(old * inv) != k) {
            ORB_ASSERT(k > cur && k < cur + nb, "bucket queue: an arc jumped outside the bucket window");
            if (!queued) {  // first reached: fetch its arcs now, they are read when w is settled
              __builtin_prefetch(arc + start[w]);
              __builtin_prefetch(arc + start[w + 1] - 1);
              if (!kFresh) reached[w] = run;
            }
            int ks = slot + static_cast<int>(k - cur);  // (k mod nb), as 0 < k - cur < nb
            if (ks >= nb) ks -= nb;
            bucket_[ks].push_back(w);
            ++pending;
          }
          dist[w] = nd;
        }
      }
    }
    pending -= b.size();
    b.clear();
    ++cur;
    if (++slot == nb) slot = 0;
  }
}

namespace {
std::uint64_t key_bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
}  // namespace

/// Monotone radix heap over the bit patterns of the (non-negative) distances, which order like
/// the distances; stale entries (d[v] lowered since the push) are skipped.
void DistanceLowering::lower_radix(const EdgeLengthGraph& g, std::vector<double>& d) {
  const int* start = g.start.data();
  const LengthArc* arc = g.arc.data();
  double* dist = d.data();
  const double inf = std::numeric_limits<double>::infinity();
  std::uint64_t last = 0;
  size_t size = radix_[0].size();
  auto slot = [&](std::uint64_t k) { return k == last ? 0 : 64 - __builtin_clzll(k ^ last); };
  while (size > 0) {
    if (radix_[0].empty()) {
      int i = 1;
      while (radix_[i].empty()) ++i;
      std::uint64_t lo = radix_[i][0].first;
      for (const auto& e : radix_[i]) lo = std::min(lo, e.first);
      last = lo;
      for (const auto& e : radix_[i]) radix_[slot(e.first)].push_back(e);
      radix_[i].clear();
    }
    const auto top = radix_[0].back();
    radix_[0].pop_back();
    --size;
    const int v = top.second;
    double dv;
    std::memcpy(&dv, &top.first, sizeof dv);
    if (dv > dist[v]) continue;  // stale: v was reached shorter since
    for (const LengthArc *a = arc + start[v], *e = arc + start[v + 1]; a != e; ++a) {
      const double nd = dv + a->length;
      const int w = a->to;
      if (nd < dist[w]) {
        if (dist[w] == inf) {  // first reached: fetch its arcs now, they are read when w is settled
          __builtin_prefetch(arc + start[w]);
          __builtin_prefetch(arc + start[w + 1] - 1);
        }
        dist[w] = nd;
        const std::uint64_t k = key_bits(nd);
        radix_[slot(k)].push_back({k, w});
        ++size;
      }
    }
  }
}

}  // namespace orb
