#pragma once
// Internal to the application outputs (pattern_plane.png, quads_plane.png): an embedding drawn
// in the plane, each pixel inside one of its faces painted by a colour function of the UV point.
#include <functional>
#include <Eigen/Core>
#include "orbifold/analysis/image.h"
#include "orbifold/embeddings/embed.h"

namespace orb::detail {

/// The UV layout of r at `width` pixels across (3% margin, aspect kept): a pixel whose centre q
/// lies in a face gets colour(q, pixels_per_uv_unit), the others stay white. Precondition: width >= 1.
Image paint_uv_plane(const EmbedResult& r, int width,
                     const std::function<Rgb(const Eigen::Vector2d& q, double pixels_per_unit)>& colour);

}  // namespace orb::detail
