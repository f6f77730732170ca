// Edge connectivity of a triangle mesh, built with a bucket sort on the smaller endpoint
// (linear time, no maps): edge ids are ordered by (smaller vertex, larger vertex).
#include "orbifold/core/mesh.h"

#include <algorithm>
#include <cstdint>
#include <string>

#include "edge_sort.h"
#include "huge_pages.h"
#include "orbifold/core/errors.h"

namespace orb {

EdgeTopology::EdgeTopology(const TriMesh& m) {
  const int nv = m.num_vertices();
  const int nf = m.num_faces();
  const int nc = 3 * nf;
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = m.F(f, k);
      if (v < 0 || v >= nv)
        throw MeshError("face " + std::to_string(f) + " has vertex index " + std::to_string(v) + " outside 0.." +
                        std::to_string(nv - 1));
    }
    const int a = m.F(f, 0), b = m.F(f, 1), c = m.F(f, 2);
    if (a == b || b == c || a == c)
      throw MeshError("face " + std::to_string(f) + " has a repeated vertex (" + std::to_string(a) + " " +
                      std::to_string(b) + " " + std::to_string(c) + "); edges need two distinct endpoints");
  }
  // Bucket corners by the smaller endpoint of their edge; inside a bucket sort (larger endpoint, corner).
  // Counting sort: start[v] counts, then holds bucket ends, then (filled backwards) bucket starts.
  std::vector<int> start = detail::make_huge(static_cast<size_t>(nv) + 1, 0);
  for (int c = 0; c < nc; ++c) {
    const int f = c / 3, k = c % 3;
    ++start[static_cast<size_t>(std::min(m.F(f, k), m.F(f, (k + 1) % 3)))];
  }
  for (int v = 1; v <= nv; ++v) start[static_cast<size_t>(v)] += start[static_cast<size_t>(v) - 1];
  std::vector<std::uint64_t> key = detail::make_huge<std::uint64_t>(static_cast<size_t>(nc), 0);
  for (int c = nc - 1; c >= 0; --c) {
    const int f = c / 3, k = c % 3;
    const int u = m.F(f, k), w = m.F(f, (k + 1) % 3);
    key[static_cast<size_t>(--start[static_cast<size_t>(std::min(u, w))])] =
        (static_cast<std::uint64_t>(std::max(u, w)) << 32) | static_cast<std::uint32_t>(c);
  }
  for (int v = 0; v < nv; ++v) std::sort(key.begin() + start[static_cast<size_t>(v)], key.begin() + start[static_cast<size_t>(v) + 1]);
  detail::build_edge_topology(*this, nv, nf, start.data(), key.data());
}

namespace detail {

void build_edge_topology(EdgeTopology& t, int nv, int nf, const int* start, const std::uint64_t* key) {
  const size_t nc = 3 * static_cast<size_t>(nf);
  size_t count = 0;  // edges, so that the edge arrays are allocated once
  for (int v = 0; v < nv; ++v)
    for (int i = start[v]; i < start[v + 1]; ++i) count += i == start[v] || (key[i] >> 32) != (key[i - 1] >> 32);
  assign_huge(t.face_edge, nc, -1);
  reserve_huge(t.edge_v, count);
  reserve_huge(t.edge_face, count);
  int bad = 0;
  std::string first_bad;
  for (int v = 0; v < nv; ++v) {
    const int e = start[v + 1];
    for (int i = start[v]; i < e;) {
      const std::uint32_t w = static_cast<std::uint32_t>(key[i] >> 32);
      int j = i;
      while (j < e && static_cast<std::uint32_t>(key[j] >> 32) == w) ++j;
      const int id = static_cast<int>(t.edge_v.size());
      const int n = j - i;
      if (n > 2) {
        if (bad++ == 0)
          first_bad = std::to_string(v) + "-" + std::to_string(w) + " is shared by " + std::to_string(n) + " faces";
      }
      std::array<int, 2> faces{static_cast<int>(static_cast<std::uint32_t>(key[i]) / 3), -1};
      if (n >= 2) faces[1] = static_cast<int>(static_cast<std::uint32_t>(key[i + 1]) / 3);
      t.edge_v.push_back({v, static_cast<int>(w)});
      t.edge_face.push_back(faces);
      for (int q = i; q < j; ++q) t.face_edge[static_cast<std::uint32_t>(key[q])] = id;
      i = j;
    }
  }
  if (bad > 0)
    throw MeshError("non-manifold edge: edge " + first_bad + " (" + std::to_string(bad) +
                    (bad == 1 ? " edge has" : " edges have") + " more than two faces)");
  // Vertex -> edge CSR, edges of each vertex in increasing id.
  const int ne = t.num_edges();
  assign_huge(t.vert_edge_start, static_cast<size_t>(nv) + 1, 0);
  for (const auto& ev : t.edge_v) {
    ++t.vert_edge_start[static_cast<size_t>(ev[0])];
    ++t.vert_edge_start[static_cast<size_t>(ev[1])];
  }
  for (int v = 1; v <= nv; ++v) t.vert_edge_start[static_cast<size_t>(v)] += t.vert_edge_start[static_cast<size_t>(v) - 1];
  assign_huge(t.vert_edge, static_cast<size_t>(2) * static_cast<size_t>(ne), -1);
  for (int e = ne - 1; e >= 0; --e) {  // backwards, so that each vertex lists its edges in increasing id
    t.vert_edge[static_cast<size_t>(--t.vert_edge_start[static_cast<size_t>(t.edge_v[static_cast<size_t>(e)][0])])] = e;
    t.vert_edge[static_cast<size_t>(--t.vert_edge_start[static_cast<size_t>(t.edge_v[static_cast<size_t>(e)][1])])] = e;
  }
}

}  // namespace detail

int EdgeTopology::find_edge(int u, int v) const {
  const int nv = static_cast<int>(vert_edge_start.size()) - 1;
  if (u < 0 || v < 0 || u >= nv || v >= nv || u == v) return -1;
  // Scan the vertex with fewer edges.
  const int du = vert_edge_start[static_cast<size_t>(u) + 1] - vert_edge_start[static_cast<size_t>(u)];
  const int dv = vert_edge_start[static_cast<size_t>(v) + 1] - vert_edge_start[static_cast<size_t>(v)];
  const int s = du <= dv ? u : v;
  const int lo = std::min(u, v), hi = std::max(u, v);
  for (int i = vert_edge_start[static_cast<size_t>(s)]; i < vert_edge_start[static_cast<size_t>(s) + 1]; ++i) {
    const int e = vert_edge[static_cast<size_t>(i)];
    if (edge_v[static_cast<size_t>(e)][0] == lo && edge_v[static_cast<size_t>(e)][1] == hi) return e;
  }
  return -1;
}

}  // namespace orb
