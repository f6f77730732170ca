#include "orbifold/embeddings/auto_marks.h"
#include <algorithm>
#include <limits>
#include <queue>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {
std::vector<double> geodesic(const TriMesh& m, const EdgeTopology& t, const std::vector<int>& src) {
  return shortest_path_tree(m, t, src).dist;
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
    std::vector<double> dist_b = bverts.empty() ? std::vector<double>(m.num_vertices(), 1e300) : geodesic(m, t, bverts);
    std::vector<double> dmin(m.num_vertices(), std::numeric_limits<double>::infinity());
    // Closed mesh: start far from vertex 0; otherwise far from the chosen corners.
    dmin = geodesic(m, t, chosen.empty() ? std::vector<int>{0} : chosen);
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
      const auto d = geodesic(m, t, {best});
      for (int v = 0; v < m.num_vertices(); ++v) dmin[v] = std::min(dmin[v], d[v]);
    }
  }
  return out;
}

}  // namespace orb
