// Edge connectivity of a triangle mesh, built with a bucket sort on the smaller endpoint
// (linear time, no maps): edge ids are ordered by (smaller vertex, larger vertex).
#include "orbifold/core/mesh.h"

#include <algorithm>
#include <cstdint>
#include <string>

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
  detail::assign_huge(face_edge, static_cast<size_t>(nc), -1);
  {
    // Sort each bucket and count the edges first, so that the edge arrays are allocated once.
    size_t count = 0;
    for (int v = 0; v < nv; ++v) {
      auto b = key.begin() + start[static_cast<size_t>(v)], e = key.begin() + start[static_cast<size_t>(v) + 1];
      std::sort(b, e);
      for (auto i = b; i != e; ++i) count += i == b || (*i >> 32) != (*(i - 1) >> 32);
    }
    detail::reserve_huge(edge_v, count);
    detail::reserve_huge(edge_face, count);
  }
  int bad = 0;
  std::string first_bad;
  for (int v = 0; v < nv; ++v) {
    auto b = key.begin() + start[static_cast<size_t>(v)], e = key.begin() + start[static_cast<size_t>(v) + 1];
    for (auto i = b; i != e;) {
      const std::uint32_t w = static_cast<std::uint32_t>(*i >> 32);
      auto j = i;
      while (j != e && static_cast<std::uint32_t>(*j >> 32) == w) ++j;
      const int id = static_cast<int>(edge_v.size());
      const long n = j - i;
      if (n > 2) {
        if (bad++ == 0)
          first_bad = std::to_string(v) + "-" + std::to_string(w) + " is shared by " + std::to_string(n) + " faces";
      }
      std::array<int, 2> faces{static_cast<int>(static_cast<std::uint32_t>(*i) / 3), -1};
      if (n >= 2) faces[1] = static_cast<int>(static_cast<std::uint32_t>(*(i + 1)) / 3);
      edge_v.push_back({v, static_cast<int>(w)});
      edge_face.push_back(faces);
      for (auto q = i; q != j; ++q) face_edge[static_cast<std::uint32_t>(*q)] = id;
      i = j;
    }
  }
  if (bad > 0)
    throw MeshError("non-manifold edge: edge " + first_bad + " (" + std::to_string(bad) +
                    (bad == 1 ? " edge has" : " edges have") + " more than two faces)");
  // Vertex -> edge CSR, edges of each vertex in increasing id.
  const int ne = num_edges();
  detail::assign_huge(vert_edge_start, static_cast<size_t>(nv) + 1, 0);
  for (const auto& ev : edge_v) {
    ++vert_edge_start[static_cast<size_t>(ev[0])];
    ++vert_edge_start[static_cast<size_t>(ev[1])];
  }
  for (int v = 1; v <= nv; ++v) vert_edge_start[static_cast<size_t>(v)] += vert_edge_start[static_cast<size_t>(v) - 1];
  detail::assign_huge(vert_edge, static_cast<size_t>(2) * static_cast<size_t>(ne), -1);
  for (int e = ne - 1; e >= 0; --e) {  // backwards, so that each vertex lists its edges in increasing id
    vert_edge[static_cast<size_t>(--vert_edge_start[static_cast<size_t>(edge_v[static_cast<size_t>(e)][0])])] = e;
    vert_edge[static_cast<size_t>(--vert_edge_start[static_cast<size_t>(edge_v[static_cast<size_t>(e)][1])])] = e;
  }
}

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
