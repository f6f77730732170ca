// Fixed-point triangle rasterization into a class raster, and stamping a raster under an affine
// map of the device plane (analysis/plane_raster.h).
#include "orbifold/analysis/plane_raster.h"

#include <algorithm>
#include <cmath>
#include <Eigen/LU>

#include "orbifold/core/errors.h"

namespace orb {

ClassRaster::ClassRaster(int x0_, int y0_, int w_, int h_)
    : x0(x0_), y0(y0_), w(std::max(0, w_)), h(std::max(0, h_)),
      cls(static_cast<size_t>(w) * static_cast<size_t>(h), kEmpty) {}

namespace {

constexpr int kSubBits = 8;  // 1/256 pixel
constexpr std::int64_t kOne = std::int64_t{1} << kSubBits;
constexpr std::int64_t kHalf = kOne / 2;

std::int64_t to_fixed(double x) { return static_cast<std::int64_t>(std::llrint(x * static_cast<double>(kOne))); }

// floor(a / b) for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

struct Edge {
  std::int64_t a, b, c;  // E(x, y) = a x + b y + c, > 0 inside
  std::int64_t bias;     // 0 when the edge owns centres on it, -1 otherwise
};

// Edge u -> v of a triangle with positive orientation (v - u) x (w - u) > 0.
Edge make_edge(std::int64_t ux, std::int64_t uy, std::int64_t vx, std::int64_t vy) {
  Edge e;
  const std::int64_t dx = vx - ux, dy = vy - uy;
  // E(p) = (v - u) x (p - u) = dx (py - uy) - dy (px - ux)
  e.a = -dy;
  e.b = dx;
  e.c = dy * ux - dx * uy;
  // The same edge traversed the other way by the neighbouring face has (-dx, -dy): exactly one
  // of the two owns the centres lying on it.
  const bool owner = dy > 0 || (dy == 0 && dx > 0);
  e.bias = owner ? 0 : -1;
  return e;
}

}  // namespace

std::vector<std::int64_t> fixed_positions(const double* P, Eigen::Index nv) {
  std::vector<std::int64_t> Q(2 * static_cast<size_t>(nv));
  for (size_t i = 0; i < Q.size(); ++i) Q[i] = to_fixed(P[i]);
  return Q;
}

void rasterize_faces(ClassRaster& r, const std::vector<std::int64_t>& Q, const RowMat3i& F, const int* faces,
                     int n, std::uint16_t c) {
  if (r.w == 0 || r.h == 0) return;
  const std::int64_t rx0 = r.x0, ry0 = r.y0, rx1 = r.x0 + r.w - 1, ry1 = r.y0 + r.h - 1;
  for (int k = 0; k < n; ++k) {
    const int f = faces[k];
    const int ia = F(f, 0), ib = F(f, 1), ic = F(f, 2);
    const std::int64_t ax = Q[2 * ia], ay = Q[2 * ia + 1];
    std::int64_t bx = Q[2 * ib], by = Q[2 * ib + 1];
    std::int64_t cx = Q[2 * ic], cy = Q[2 * ic + 1];
    const std::int64_t area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (area == 0) continue;
    if (area < 0) {
      std::swap(bx, cx);
      std::swap(by, cy);
    }
    // Pixel centres x * 256 + 128 inside the bounding box.
    const std::int64_t minx = std::min({ax, bx, cx}), maxx = std::max({ax, bx, cx});
    const std::int64_t miny = std::min({ay, by, cy}), maxy = std::max({ay, by, cy});
    std::int64_t px0 = -floor_div(-(minx - kHalf), kOne);  // ceil((minx - 128) / 256)
    std::int64_t px1 = floor_div(maxx - kHalf, kOne);
    std::int64_t py0 = -floor_div(-(miny - kHalf), kOne);
    std::int64_t py1 = floor_div(maxy - kHalf, kOne);
    px0 = std::max(px0, rx0);
    py0 = std::max(py0, ry0);
    px1 = std::min(px1, rx1);
    py1 = std::min(py1, ry1);
    if (px0 > px1 || py0 > py1) continue;
    const Edge e0 = make_edge(ax, ay, bx, by), e1 = make_edge(bx, by, cx, cy), e2 = make_edge(cx, cy, ax, ay);
    const std::int64_t sx = px0 * kOne + kHalf, sy = py0 * kOne + kHalf;
    std::int64_t w0r = e0.a * sx + e0.b * sy + e0.c + e0.bias;
    std::int64_t w1r = e1.a * sx + e1.b * sy + e1.c + e1.bias;
    std::int64_t w2r = e2.a * sx + e2.b * sy + e2.c + e2.bias;
    const std::int64_t s0x = e0.a * kOne, s1x = e1.a * kOne, s2x = e2.a * kOne;
    const std::int64_t s0y = e0.b * kOne, s1y = e1.b * kOne, s2y = e2.b * kOne;
    for (std::int64_t y = py0; y <= py1; ++y) {
      std::int64_t w0 = w0r, w1 = w1r, w2 = w2r;
      std::uint16_t* row = r.cls.data() + static_cast<size_t>(y - ry0) * r.w - rx0;
      for (std::int64_t x = px0; x <= px1; ++x) {
        if ((w0 | w1 | w2) >= 0) row[x] = c;
        w0 += s0x;
        w1 += s1x;
        w2 += s2x;
      }
      w0r += s0y;
      w1r += s1y;
      w2r += s2y;
    }
  }
}

void stamp_raster(const ClassRaster& src, const DeviceMap& to_dest, const std::uint32_t* palette,
                  std::uint32_t* pixels, int stride, int width, int height, bool close_seams) {
  if (src.w == 0 || src.h == 0 || width <= 0 || height <= 0) return;
  const Eigen::Matrix2d& A = to_dest.A;
  const double det = A.determinant();
  ORB_ASSERT(std::isfinite(det) && std::abs(det) > 1e-300, "stamp_raster: the device map is not invertible");
  const Eigen::Matrix2d Ai = A.inverse();
  const Eigen::Vector2d ti = -Ai * to_dest.t;
  // Destination rectangle: the image of src's rectangle, clipped to the picture.
  double qx0 = 1e300, qy0 = 1e300, qx1 = -1e300, qy1 = -1e300;
  for (int cx = 0; cx < 2; ++cx)
    for (int cy = 0; cy < 2; ++cy) {
      const Eigen::Vector2d q = A * Eigen::Vector2d(src.x0 + cx * src.w, src.y0 + cy * src.h) + to_dest.t;
      qx0 = std::min(qx0, q.x());
      qx1 = std::max(qx1, q.x());
      qy0 = std::min(qy0, q.y());
      qy1 = std::max(qy1, q.y());
    }
  const int x0 = std::max(0, static_cast<int>(std::floor(qx0)) - 1);
  const int y0 = std::max(0, static_cast<int>(std::floor(qy0)) - 1);
  const int x1 = std::min(width - 1, static_cast<int>(std::ceil(qx1)) + 1);
  const int y1 = std::min(height - 1, static_cast<int>(std::ceil(qy1)) + 1);
  if (x0 > x1 || y0 > y1) return;
  const double sx0 = src.x0, sy0 = src.y0, sx1 = src.x0 + src.w, sy1 = src.y0 + src.h;
  for (int y = y0; y <= y1; ++y) {
    const Eigen::Vector2d p0 = Ai * Eigen::Vector2d(x0 + 0.5, y + 0.5) + ti;
    double px = p0.x(), py = p0.y();
    std::uint32_t* row = pixels + static_cast<size_t>(y) * stride;
    for (int x = x0; x <= x1; ++x, px += Ai(0, 0), py += Ai(1, 0)) {
      if (!(px > sx0 - 1 && px < sx1 + 1 && py > sy0 - 1 && py < sy1 + 1)) continue;
      const int ix = static_cast<int>(std::floor(px)), iy = static_cast<int>(std::floor(py));
      auto in_src = [&](int i, int j) { return i >= src.x0 && i < src.x0 + src.w && j >= src.y0 && j < src.y0 + src.h; };
      std::uint16_t c = in_src(ix, iy) ? src.at(ix, iy) : ClassRaster::kEmpty;
      if (c == ClassRaster::kEmpty && close_seams) {
        // Along the mesh's border: the other source pixels whose centres surround the preimage
        // (within a pixel of it), so that two images meeting along a seam leave no crack.
        const int jx = px - ix >= 0.5 ? ix + 1 : ix - 1, jy = py - iy >= 0.5 ? iy + 1 : iy - 1;
        if (in_src(jx, iy)) c = src.at(jx, iy);
        if (c == ClassRaster::kEmpty && in_src(ix, jy)) c = src.at(ix, jy);
        if (c == ClassRaster::kEmpty && in_src(jx, jy)) c = src.at(jx, jy);
      }
      if (c != ClassRaster::kEmpty) row[x] = palette[c];
    }
  }
}

}  // namespace orb
