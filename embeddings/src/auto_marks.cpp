#include "orbifold/embeddings/auto_marks.h"
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/edge_distance.h"

namespace orb {

// Cones: farthest-point sampling by exact edge-length distances (edge_distance.h), lowering the
// distance field only where a new cone brings it down; no tree after the last cone.
std::vector<int> suggest_marks(const TriMesh& m, const WallpaperGroup& group) {
  const EdgeLengthGraph lg = edge_length_graph(m);
  const int nv = m.num_vertices();
  const std::vector<char>& onb = lg.on_boundary;  // graph ids
  std::vector<int> bverts;                        // mesh ids, increasing
  for (int v = 0; v < nv; ++v)
    if (onb[lg.graph_vertex[v]]) bverts.push_back(v);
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
    // Distances over graph ids; a tie between far vertices goes to the lowest mesh id.
    const auto to_graph = [&](const std::vector<int>& mesh_ids) {
      std::vector<int> r;
      for (int v : mesh_ids) r.push_back(lg.graph_vertex[v]);
      return r;
    };
    std::vector<double> dist_b;  // graph ids; only with a boundary
    DistanceLowering lower;
    if (!bverts.empty()) dist_b = lower.distances(lg, to_graph(bverts));
    // Closed mesh: start far from vertex 0; otherwise far from the chosen corners.
    std::vector<double> dmin =
        nv > 0 ? lower.distances(lg, to_graph(chosen.empty() ? std::vector<int>{0} : chosen)) : std::vector<double>();
    const int* mesh_id = lg.mesh_vertex.data();
    for (size_t j = 0; j < cones_idx.size(); ++j) {
      int best = -1;
      double bestv = -1;
      for (int v = 0; v < nv; ++v) {
        if (onb[v]) continue;
        const double s = std::min(dmin[v], bverts.empty() ? 1e300 : 2.0 * dist_b[v]);
        if ((s > bestv || (s == bestv && mesh_id[v] < mesh_id[best])) && std::isfinite(s)) {
          bestv = s;
          best = v;
        }
      }
      if (best < 0) throw MeshError("not enough interior vertices for the group's cones");
      out[cones_idx[j]] = mesh_id[best];
      chosen.push_back(mesh_id[best]);
      // dmin <- min(dmin, distance to best), only where it drops; not needed after the last cone.
      if (j + 1 < cones_idx.size()) lower.lower_to_distance(lg, {best}, dmin);
    }
  }
  return out;
}

}  // namespace orb
