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
  Positive,    ///< exactly positive, resolved by double arithmetic and not below the size bound
  Collapsed,   ///< exactly positive, but below the size bound or within the rounding of its own area
  Degenerate,  ///< exactly zero: collinear or coincident corners
  Flipped,     ///< exactly negative
};
const char* to_string(TriangleOrientation o);  ///< "positive", "collapsed", "degenerate", "flipped"
const std::vector<TriangleOrientation>& all_triangle_orientations();
template <> const NameTable<TriangleOrientation>& name_table<TriangleOrientation>();  ///< core/name_table.h

/// Classifies (a, b, c) by the exact sign of det = 2 * signed area: Flipped iff det < 0,
/// Degenerate iff det == 0 (or a coordinate is not finite); for det > 0, Collapsed iff
/// det <= min_det or the rounded det is within its rounding error bound (a sliver flat at double
/// precision), else Positive. Fast: the exact expansion runs only when the rounded det is within
/// its error bound.
TriangleOrientation classify_triangle(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                      double min_det = 0);

}  // namespace orb
