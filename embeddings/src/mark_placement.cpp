#include "orbifold/embeddings/mark_placement.h"
#include <algorithm>
#include "orbifold/core/errors.h"

namespace orb {

std::vector<MarkPlacement> mark_placements(const EmbedResult& r) {
  std::vector<MarkPlacement> out;
  const OrbifoldCut& oc = r.cut;
  for (size_t k = 0; k < oc.mark_roles.size(); ++k) {
    MarkPlacement p;
    p.index = static_cast<int>(k);
    p.role = oc.mark_roles[k];
    const auto it = oc.role_vertex.find(p.role);
    ORB_ASSERT(it != oc.role_vertex.end(), "mark role without a vertex");
    p.vertex = it->second;
    const int ref = oc.reference_copy.at(p.vertex);
    ORB_ASSERT(ref >= 0 && oc.tile_vertex.at(ref) >= 0, "mark reference copy not at a tile vertex");
    p.uv = r.uv.row(ref);
    p.at_role = r.tile.vertices.at(oc.tile_vertex[ref]).role;
    p.tile_point = r.tile.vertices[oc.tile_vertex[ref]].pos;
    for (int c = 0; c < oc.cut.num_vertices(); ++c) {
      if (oc.cut.orig[c] != p.vertex) continue;
      const int j = oc.tile_vertex[c];
      ORB_ASSERT(j >= 0, "mark copy not at a tile vertex");
      p.error = std::max(p.error, (Eigen::Vector2d(r.uv.row(c)) - r.tile.vertices[j].pos).norm());
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace orb
