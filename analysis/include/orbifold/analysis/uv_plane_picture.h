#pragma once
// An embedding drawn in the plane, each pixel inside one of its faces painted by a colour function
// of the UV point: the plane pictures of `orbifold quads` (quads_plane.png) and `orbifold pattern`
// (pattern_plane.png), which the CLI and Python's quads / pattern both draw with these functions.
#include <functional>
#include <Eigen/Core>
#include "orbifold/analysis/image.h"
#include "orbifold/analysis/symmetric_pattern.h"
#include "orbifold/embeddings/embed.h"

namespace orb {

/// The UV layout of r at `width` pixels across (3% margin, aspect kept): a pixel whose centre q
/// lies in a face gets colour(q, pixels_per_uv_unit), the others stay white. Throws InputError
/// for width < 1 or an empty layout.
Image paint_uv_plane(const EmbedResult& r, int width,
                     const std::function<Rgb(const Eigen::Vector2d& q, double pixels_per_unit)>& colour);

/// quads_plane.png: the layout with the quad cells of resolution N (the integer grid of the UV
/// plane scaled by N) as a checkerboard, cell borders about 2 pixels wide. Throws InputError for
/// N < 1 and as paint_uv_plane.
Image quad_plane_picture(const EmbedResult& r, int N, int width);

/// pattern_plane.png: the layout, every pixel inside a face coloured by p at its UV point (the
/// surface's texture, unfolded). Throws as paint_uv_plane.
Image pattern_plane_picture(const EmbedResult& r, const SymmetricPattern& p, int width);

}  // namespace orb
