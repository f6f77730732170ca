#pragma once
// Triangles in the plane rasterized at the resolution of the image: one class id per pixel
// (point sampling at the pixel centre, as Cairo's aliased fills), and the raster of one
// embedding stamped under isometries of the device plane (the tiling picture's images), so a
// picture costs its pixels plus one pass over the faces, whatever the number of images; the mesh
// edges drawn over it as box-filtered thin lines.
#include <cstdint>
#include <vector>
#include <Eigen/Core>
#include "orbifold/core/mesh.h"

namespace orb {

/// One 16-bit class per pixel of the device rectangle [x0, x0+w) x [y0, y0+h) (pixel (x, y)
/// covers [x, x+1) x [y, y+1) and is sampled at its centre); kEmpty where nothing was drawn.
struct ClassRaster {
  static constexpr std::uint16_t kEmpty = 0xffff;
  int x0 = 0, y0 = 0, w = 0, h = 0;
  std::vector<std::uint16_t> cls;  ///< w * h, row-major
  /// An empty raster of the given rectangle. Precondition: w, h >= 0.
  ClassRaster(int x0_, int y0_, int w_, int h_);
  ClassRaster() = default;
  std::uint16_t at(int x, int y) const { return cls[static_cast<size_t>(y - y0) * w + (x - x0)]; }
};

/// Device positions (2 doubles per vertex, nv vertices) in the rasterizer's fixed point
/// (1/256 pixel, rounded). Precondition: finite, |x| < 2^40 pixels.
std::vector<std::int64_t> fixed_positions(const double* P, Eigen::Index nv);

/// Gives class `c` to every pixel of `r` whose centre lies in one of the triangles faces[0..n)
/// (rows of F into Q = fixed_positions(device positions)), overwriting earlier classes. Exact
/// in fixed point with a tie rule, so a pixel centre on an edge shared by two faces of the same
/// orientation belongs to exactly one of them: a mesh leaves no gaps and no double cover.
/// Zero-area triangles cover nothing. Precondition: indices valid, |Q| < 2^31 (pixels < 2^23).
void rasterize_faces(ClassRaster& r, const std::vector<std::int64_t>& Q, const RowMat3i& F, const int* faces,
                     int n, std::uint16_t c);

/// Affine map of the device plane: q -> A q + t.
struct DeviceMap {
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
};

/// Paints `src` moved by `to_dest` into a 32-bit image (`pixels`, `stride` pixels per row,
/// width x height): every destination pixel whose centre q maps back (to_dest^-1) into a drawn
/// pixel of src gets palette[class]. With the identity map this is exactly src; otherwise each
/// pixel takes the class of the source pixel nearest to q's preimage (at most 0.71 source pixel
/// from it); with close_seams, where that one is empty, of a drawn one among the other three
/// whose centres surround the preimage (images meeting along a seam then leave no crack).
/// Cost: the destination pixels of the image of src's rectangle.
/// Precondition: palette has an entry for every class in src; to_dest invertible.
void stamp_raster(const ClassRaster& src, const DeviceMap& to_dest, const std::uint32_t* palette,
                  std::uint32_t* pixels, int stride, int width, int height, bool close_seams = false);

/// Thin antialiased line segments (the mesh edges of a picture) composited over a 32-bit image
/// (`pixels`, `stride` pixels per row, width x height): segment k joins the device positions
/// P[2a..2a+1] and P[2b..2b+1], (a, b) = (segments[k] >> 32, segments[k] & 0xffffffff). In the
/// pixel with centre q a segment of length L covers ov(d - w/2, d + w/2) x ov'(s) (d: q's
/// distance from its line, s: q's position along it, ov the overlap with [-1/2, 1/2], ov' that of
/// [s - 1/2, s + 1/2] with [0, L]): box-filtered, so a pixel row or column crossed by the
/// segment gets w in all. The segments' coverages add up per pixel and are clamped to 1, as one
/// stroke of their union (Cairo's butt-capped stroke of one path), then each pixel is mixed
/// towards `colour` (0xRRGGBB) by alpha x coverage. Cost: about 3 (w + 1) pixels per unit length.
/// Precondition: indices valid, P finite, 0 < width <= 4, alpha in [0, 1].
void draw_segments(const double* P, const std::uint64_t* segments, size_t n, double width, std::uint32_t colour,
                   double alpha, std::uint32_t* pixels, int stride, int w, int h);

}  // namespace orb
