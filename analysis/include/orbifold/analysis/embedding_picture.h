#pragma once
// The plane picture of an orbifold embedding as `orbifold embed` draws it (tile.png, tile.svg,
// tiling.png) and orbifold.draw_tile returns it: the embedding coloured by its conformal
// distortion, the tile's outline, the cones and corners in their render.png colours, the seams.
#include "orbifold/analysis/render.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/measure.h"  // tile_diameter
#include "orbifold/groups/group.h"

namespace orb {

/// A picture and its options, ready for write_picture.
struct EmbeddingPicture {
  Picture picture;         ///< refers to r.uv and r.cut.cut.F: keep the result alive and unchanged
  PictureOptions options;  ///< width, distortion cap, title; the rest at their defaults
};

/// The picture of r (embedded into group g with weights eo.weights): faces coloured by
/// r.distortion on the scale 1 .. distortion_cap, the tile, one mark per cut vertex of each cone
/// and corner role (labelled, coloured as the k-th mark's sphere: cut_decorations.h), the seams,
/// the title "<conway> (<iuc>), <weights> weights, mean distortion <d>". tiling: also the images
/// of the embedding under the group elements within 1.25 tile diameters (group_elements_near),
/// without the marks, titled "<conway> tiling (<n> images of the embedding)". Throws
/// InputError if r's cut does not match its uv, ConfigError as group_elements_near.
EmbeddingPicture embedding_picture(const EmbedResult& r, const WallpaperGroup& g, const EmbedOptions& eo, bool tiling,
                                   int width = 1200, double distortion_cap = 3.0);

}  // namespace orb
