#pragma once
// Orientation of three points in the plane, exact for double inputs (adaptive: a floating-point
// filter first, exact expansion arithmetic only when the filter cannot decide).
#include <Eigen/Core>
#include <vector>
#include "orbifold/core/name_table.h"

namespace orb {

/// Sign of the doubled signed area of (a, b, c): +1 counter-clockwise, -1 clockwise, 0 collinear,
/// exact for finite doubles whose coordinate products do not underflow (|products| > 1e-290,
/// i.e. any coordinates of a normalized tile). Non-finite input: 0.
int orient2d_sign(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// How a triangle's image is oriented, in the sense of the embedding checks.
enum class TriangleOrientation {
  Positive,   ///< positive area that double arithmetic resolves
  Collapsed,  ///< exactly positive or zero, but below the resolution of its coordinates
  Flipped,    ///< exactly negative
};
const char* to_string(TriangleOrientation o);  ///< "positive", "collapsed", "flipped"
const std::vector<TriangleOrientation>& all_triangle_orientations();
template <> const NameTable<TriangleOrientation>& name_table<TriangleOrientation>();  ///< core/name_table.h

/// Classifies (a, b, c): Flipped iff the exact orientation is negative; Collapsed iff it is
/// non-negative and the rounded area is within the rounding error bound of its computation
/// (the floating-point value alone cannot tell its sign), or the triangle is shorter than
/// `min_size` (e.g. a few ulps of the tile's diameter); Positive otherwise.
TriangleOrientation classify_triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              double min_size = 0);

}  // namespace orb
