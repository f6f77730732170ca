// The tile picture of an embedding (analysis/embedding_picture.h).
#include "orbifold/analysis/embedding_picture.h"

#include <algorithm>

#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/cut_decorations.h"
#include "orbifold/core/errors.h"
#include "orbifold/groups/group_elements.h"
#include "orbifold/groups/mark_label.h"

namespace orb {

EmbeddingPicture embedding_picture(const EmbedResult& r, const WallpaperGroup& g, const EmbedOptions& eo, bool tiling,
                                   int width, double distortion_cap) {
  if (r.uv.rows() < r.cut.cut.num_vertices() || r.distortion.size() != r.cut.cut.F.rows())
    throw InputError("embedding picture: the result has " + std::to_string(r.uv.rows()) + " UVs and " +
                     std::to_string(r.distortion.size()) + " distortion values for a cut of " +
                     std::to_string(r.cut.cut.num_vertices()) + " vertices and " + std::to_string(r.cut.cut.F.rows()) +
                     " faces");
  EmbeddingPicture out;
  Picture& pic = out.picture;
  pic.uv = &r.uv;
  pic.F = &r.cut.cut.F;
  pic.face_value = r.distortion;
  for (const auto& v : r.tile.vertices) pic.tile.push_back(v.pos);
  const int nc = r.cut.cut.num_vertices();
  if (!tiling) {
    for (const auto& [name, v] : r.cut.role_vertex) {
      const Role& role = g.role(name);
      if (role.kind != RoleKind::Cone && role.kind != RoleKind::Corner) continue;
      // The k-th mark's colour is its sphere's in render.png (cut_decorations.h).
      int k = mark_colour_count() - 1;
      for (size_t i = 0; i < r.cut.mark_roles.size(); ++i)
        if (r.cut.mark_roles[i] == name) k = static_cast<int>(i);
      for (int c = 0; c < nc; ++c)
        if (r.cut.cut.orig[c] == v) {
          pic.marks.push_back({Eigen::Vector2d(r.uv.row(c)), mark_label(role)});
          pic.mark_colours.push_back(mark_colour(k));
        }
    }
  }
  pic.seams = seam_polylines(r.cut, r.uv);
  PictureOptions& po = out.options;
  po.width = width;
  po.distortion_cap = distortion_cap;
  if (tiling) {
    pic.elements = group_elements_near(r.tile, 1.25 * tile_diameter(r.tile));
    po.title = g.conway + " tiling (" + std::to_string(pic.elements.size()) + " images of the embedding)";
  } else {
    po.title = g.conway + " (" + g.iuc + "), " + to_string(eo.weights) + " weights, mean distortion " +
               std::to_string(r.distortion_mean).substr(0, 6);
  }
  return out;
}

}  // namespace orb
