#include "orbifold/core/refine.h"
#include <vector>

namespace orb {

int split_boundary_chords(TriMesh& m, std::vector<int>* parent_face, std::vector<std::array<int, 2>>* split_edge) {
  int added = 0;
  if (parent_face) {
    parent_face->resize(static_cast<size_t>(m.num_faces()));
    for (int f = 0; f < m.num_faces(); ++f) (*parent_face)[static_cast<size_t>(f)] = f;
  }
  if (split_edge) split_edge->clear();
  for (int pass = 0; pass < 64; ++pass) {
    const EdgeTopology t(m);
    std::vector<char> onb(m.num_vertices(), 0);
    for (int e = 0; e < t.num_edges(); ++e)
      if (t.is_boundary(e)) onb[t.edge_v[e][0]] = onb[t.edge_v[e][1]] = 1;
    std::vector<char> face_used(m.num_faces(), 0);
    std::vector<int> split;
    bool pending = false;
    for (int e = 0; e < t.num_edges(); ++e) {
      if (t.is_boundary(e) || !onb[t.edge_v[e][0]] || !onb[t.edge_v[e][1]]) continue;
      const int f0 = t.edge_face[e][0], f1 = t.edge_face[e][1];
      if (face_used[f0] || face_used[f1]) { pending = true; continue; }
      face_used[f0] = face_used[f1] = 1;
      split.push_back(e);
    }
    if (split.empty()) break;
    const int nv = m.num_vertices(), nf = m.num_faces();
    const int ns = static_cast<int>(split.size());
    m.V.conservativeResize(nv + ns, 3);
    m.F.conservativeResize(nf + 2 * ns, 3);
    int next_face = nf;
    for (int i = 0; i < ns; ++i) {
      const int e = split[i], a = t.edge_v[e][0], b = t.edge_v[e][1], mid = nv + i;
      m.V.row(mid) = 0.5 * (m.V.row(a) + m.V.row(b));
      if (split_edge) split_edge->push_back({a, b});
      for (int f : t.edge_face[e]) {
        // Face (x, y, z) with side x->y being the edge: becomes (x, mid, z) and (mid, y, z).
        int k = 0;
        for (; k < 3; ++k) {
          const int x = m.F(f, k), y = m.F(f, (k + 1) % 3);
          if ((x == a && y == b) || (x == b && y == a)) break;
        }
        const int x = m.F(f, k), y = m.F(f, (k + 1) % 3), z = m.F(f, (k + 2) % 3);
        m.F.row(f) << x, mid, z;
        if (parent_face) parent_face->push_back((*parent_face)[static_cast<size_t>(f)]);
        m.F.row(next_face++) << mid, y, z;
      }
    }
    added += ns;
    if (!pending) break;  // new midpoints are interior, so no new chords appear
  }
  return added;
}

}  // namespace orb
