// edge_length_graph is the mesh's edge graph (EdgeTopology's edges, lengths and boundary, in a
// renumbering by the faces), and DistanceLowering (bucket queue or radix heap) gives exactly the
// doubles of a plain Dijkstra, on random graphs full of ties too.
#include <gtest/gtest.h>
#include <algorithm>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <set>
#include <string>
#include <vector>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/edge_distance.h"

namespace {
using namespace orb;
using Edges = std::vector<std::pair<std::pair<int, int>, double>>;
constexpr double kInf = std::numeric_limits<double>::infinity();

/// Textbook Dijkstra (binary heap, lazy deletion) from the sources over the undirected edges.
std::vector<double> plain_dijkstra(int nv, const Edges& edges, const std::vector<int>& sources) {
  std::vector<std::vector<std::pair<int, double>>> adj(nv);
  for (const auto& [e, l] : edges) {
    adj[e.first].push_back({e.second, l});
    adj[e.second].push_back({e.first, l});
  }
  std::vector<double> d(nv, kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (int s : sources) {
    d[s] = 0;
    q.push({0.0, s});
  }
  while (!q.empty()) {
    const auto [dv, v] = q.top();
    q.pop();
    if (dv > d[v]) continue;
    for (const auto& [w, l] : adj[v])
      if (dv + l < d[w]) {
        d[w] = dv + l;
        q.push({d[w], w});
      }
  }
  return d;
}

/// A random graph: a spanning path in shuffled order (connected) plus extra random edges.
Edges random_graph(int nv, int extra, std::mt19937_64& rng, const std::function<double()>& length) {
  std::vector<int> order(nv);
  for (int v = 0; v < nv; ++v) order[v] = v;
  std::shuffle(order.begin(), order.end(), rng);
  Edges e;
  for (int i = 0; i + 1 < nv; ++i) e.push_back({{order[i], order[i + 1]}, length()});
  std::uniform_int_distribution<int> pick(0, nv - 1);
  for (int i = 0; i < extra; ++i) e.push_back({{pick(rng), pick(rng)}, length()});  // loops, repeats too
  return e;
}

/// A fresh field and four lowerings from random source sets; after each, d equals the min of
/// plain Dijkstra trees.
void expect_same_as_dijkstra(int nv, const Edges& edges, bool bucketed, std::mt19937_64& rng, const std::string& what) {
  const EdgeLengthGraph g = edge_length_graph(nv, edges);
  ASSERT_EQ(g.bucket_count > 0, bucketed) << what << ": which queue";
  DistanceLowering lower;
  std::vector<double> d, want(nv, kInf);
  std::uniform_int_distribution<int> pick(0, nv - 1);
  for (int step = 0; step < 5; ++step) {
    std::vector<int> src = {pick(rng)};
    if (step % 2 == 0) src.push_back(pick(rng));
    if (step == 0) d = lower.distances(g, src);  // a fresh field first, then lowerings
    else lower.lower_to_distance(g, src, d);
    const std::vector<double> t = plain_dijkstra(nv, edges, src);
    for (int v = 0; v < nv; ++v) want[v] = std::min(want[v], t[v]);
    ASSERT_EQ(d, want) << what << ", step " << step;  // exact doubles
  }
}

TEST(EdgeDistance, LoweringEqualsPlainDijkstraOnRandomGraphs) {
  std::mt19937_64 rng(14);
  for (int trial = 0; trial < 6; ++trial) {
    const int nv = 50 + 150 * trial;
    std::uniform_int_distribution<int> small(1, 3), wide(1, 2);
    std::uniform_real_distribution<double> near(1.0, 2.0), spread(1e-3, 1.0);
    // Integer lengths: ties everywhere; bucket queue.
    expect_same_as_dijkstra(nv, random_graph(nv, 2 * nv, rng, [&] { return double(small(rng)); }), true, rng,
                            "lengths 1..3, trial " + std::to_string(trial));
    // Real lengths within a factor 2 (sums round): bucket queue.
    expect_same_as_dijkstra(nv, random_graph(nv, 2 * nv, rng, [&] { return near(rng); }), true, rng,
                            "lengths in [1, 2), trial " + std::to_string(trial));
    // Lengths 1 or 100 (ties, too uneven for buckets) and a wide real spread: radix heap.
    expect_same_as_dijkstra(nv, random_graph(nv, 2 * nv, rng, [&] { return wide(rng) == 1 ? 1.0 : 100.0; }), false,
                            rng, "lengths 1 or 100, trial " + std::to_string(trial));
    expect_same_as_dijkstra(nv, random_graph(nv, 2 * nv, rng, [&] { return spread(rng); }), false, rng,
                            "lengths in [0.001, 1), trial " + std::to_string(trial));
    // Some zero lengths: radix heap.
    expect_same_as_dijkstra(nv, random_graph(nv, 2 * nv, rng, [&] { return double(small(rng) - 1); }), false, rng,
                            "lengths 0..2, trial " + std::to_string(trial));
  }
  // A unit grid: many equal distances, many equal keys in one bucket.
  Edges grid;
  const int n = 40;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      if (i + 1 < n) grid.push_back({{i * n + j, (i + 1) * n + j}, 1.0});
      if (j + 1 < n) grid.push_back({{i * n + j, i * n + j + 1}, 1.0});
    }
  expect_same_as_dijkstra(n * n, grid, true, rng, "unit grid");
  // Unreached vertices stay +inf (two components).
  expect_same_as_dijkstra(6, {{{0, 1}, 1.0}, {{1, 2}, 1.5}, {{3, 4}, 1.0}, {{4, 5}, 1.0}}, true, rng, "two components");
}

/// The graph against EdgeTopology: permutation, arcs = edges both ways with the same lengths,
/// boundary flags, and the distances of shortest_path_tree from a few vertices.
void expect_mesh_graph(const TriMesh& m, const std::string& what) {
  const int nv = m.num_vertices();
  const EdgeLengthGraph g = edge_length_graph(m);
  ASSERT_EQ(g.num_vertices(), nv) << what;
  for (int v = 0; v < nv; ++v) ASSERT_EQ(g.mesh_vertex[g.graph_vertex[v]], v) << what;
  EXPECT_EQ(g.graph_vertex[m.F(0, 0)], 0) << what << ": numbered by first appearance in the faces";
  const EdgeTopology t(m);
  std::set<std::pair<int, int>> want, got;
  std::vector<char> boundary(nv, 0);
  for (int e = 0; e < t.num_edges(); ++e) {
    const int a = t.edge_v[e][0], b = t.edge_v[e][1];
    want.insert({a, b});
    want.insert({b, a});
    if (t.is_boundary(e)) boundary[a] = boundary[b] = 1;
  }
  ASSERT_EQ(static_cast<int>(g.arc.size()), 2 * t.num_edges()) << what << ": one arc per edge and direction";
  for (int v = 0; v < nv; ++v)
    for (int i = g.start[v]; i < g.start[v + 1]; ++i) {
      const int a = g.mesh_vertex[v], b = g.mesh_vertex[g.arc[i].to];
      got.insert({a, b});
      EXPECT_EQ(g.arc[i].length, (m.V.row(a) - m.V.row(b)).norm()) << what;
    }
  EXPECT_EQ(got, want) << what;
  for (int v = 0; v < nv; ++v) EXPECT_EQ(g.on_boundary[g.graph_vertex[v]], boundary[v]) << what << " vertex " << v;
  DistanceLowering lower;
  for (int s : {0, nv / 2, nv - 1}) {
    std::vector<double> d(nv, kInf);
    lower.lower_to_distance(g, {g.graph_vertex[s]}, d);
    ASSERT_EQ(d, lower.distances(g, {g.graph_vertex[s]})) << what;
    const std::vector<double> ref = shortest_path_tree(m, t, {s}).dist;
    for (int v = 0; v < nv; ++v) ASSERT_EQ(d[g.graph_vertex[v]], ref[v]) << what << " from " << s << " at " << v;
  }
}

TEST(EdgeDistance, MeshGraphIsTheEdgeGraph) {
  expect_mesh_graph(make_icosphere(3, 0.3, 5), "icosphere");  // closed: one arc per corner
  expect_mesh_graph(make_disk(8, 0.2, 0.1, 3), "disk");       // boundary: the general build
  expect_mesh_graph(make_torus(12, 8, 1.0, 0.4, 0.1, 2), "torus");
  expect_mesh_graph(make_annulus(16, 4, 0.5, 1.0, 0.1, 4), "annulus");
  expect_mesh_graph(make_moebius(16, 4, 0.1, 6), "moebius");
  TriMesh flipped = make_icosphere(2, 0.2, 9);  // closed, one face reversed
  std::swap(flipped.F(5, 1), flipped.F(5, 2));
  expect_mesh_graph(flipped, "icosphere with a reversed face");
  // Vertex ids unrelated to the faces' order: the renumbering is not the identity.
  TriMesh shuffled = make_icosphere(3, 0.2, 11);
  std::vector<int> perm(shuffled.num_vertices());
  for (int v = 0; v < shuffled.num_vertices(); ++v) perm[v] = v;
  std::mt19937_64 rng(3);
  std::shuffle(perm.begin(), perm.end(), rng);
  TriMesh p = shuffled;
  for (int v = 0; v < shuffled.num_vertices(); ++v) p.V.row(perm[v]) = shuffled.V.row(v);
  for (int f = 0; f < p.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) p.F(f, k) = perm[shuffled.F(f, k)];
  const EdgeLengthGraph pg = edge_length_graph(p);
  int moved = 0;
  for (int v = 0; v < p.num_vertices(); ++v) moved += pg.graph_vertex[v] != v;
  EXPECT_GT(moved, p.num_vertices() / 2);
  expect_mesh_graph(p, "icosphere with shuffled vertex ids");
}

TEST(EdgeDistance, BadFaceIndexIsAMeshError) {
  TriMesh m = make_icosphere(1);
  m.F(7, 2) = m.num_vertices();
  try {
    edge_length_graph(m);
    FAIL() << "no error for a face index past the vertices";
  } catch (const MeshError& e) {
    EXPECT_NE(std::string(e.what()).find("face 7 has vertex index " + std::to_string(m.num_vertices())),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
