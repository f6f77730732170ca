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

namespace {

// The fraction of a unit pixel whose points x have (x - centre) . e <= t, e a unit vector: the
// CDF of the sum of uniform variables on [-p, p] and [-q, q] (p = max(|ex|, |ey|) / 2, q the
// other), whose antiderivative pieces R give it in closed form.
struct PixelProfile {
  double p = 0.5, q = 0;
  explicit PixelProfile(double ex, double ey)
      : p(0.5 * std::max(std::abs(ex), std::abs(ey))), q(0.5 * std::min(std::abs(ex), std::abs(ey))) {}
  double R(double z) const {  // integral of clamp((s + p) / 2p, 0, 1) from -inf to z
    if (z <= -p) return 0;
    if (z >= p) return z;
    return (z + p) * (z + p) / (4 * p);
  }
  double cdf(double t) const {
    if (q < 1e-9) return std::clamp((t + p) / (2 * p), 0.0, 1.0);
    return std::clamp((R(t + q) - R(t - q)) / (2 * q), 0.0, 1.0);
  }
  double reach() const { return p + q; }  // |t| beyond which cdf is 0 or 1
};

}  // namespace

void draw_segments(const double* P, const std::uint64_t* segments, size_t n, double width, std::uint32_t colour,
                   double alpha, std::uint32_t* pixels, int stride, int w, int h) {
  if (n == 0 || w <= 0 || h <= 0) return;
  ORB_ASSERT(width > 0 && width <= 4 && alpha >= 0 && alpha <= 1, "draw_segments: width or alpha out of range");
  const double half = 0.5 * width;
  // The coverage buffer spans the segments' bounding box (a tiling's image is a small part of it).
  double bx0 = 1e300, by0 = 1e300, bx1 = -1e300, by1 = -1e300;
  for (size_t k = 0; k < n; ++k)
    for (const size_t v : {static_cast<size_t>(segments[k] >> 32), static_cast<size_t>(segments[k] & 0xffffffffu)}) {
      bx0 = std::min(bx0, P[2 * v]);
      bx1 = std::max(bx1, P[2 * v]);
      by0 = std::min(by0, P[2 * v + 1]);
      by1 = std::max(by1, P[2 * v + 1]);
    }
  const int x0 = std::max(0, static_cast<int>(std::floor(bx0 - half - 1))), y0 = std::max(0, static_cast<int>(std::floor(by0 - half - 1)));
  const int x1 = std::min(w - 1, static_cast<int>(std::ceil(bx1 + half + 1))), y1 = std::min(h - 1, static_cast<int>(std::ceil(by1 + half + 1)));
  if (x0 > x1 || y0 > y1) return;
  const int cw = x1 - x0 + 1, ch = y1 - y0 + 1;
  std::vector<float> cov(static_cast<size_t>(cw) * ch, 1.0f);  // 1 - coverage of the union
  for (size_t k = 0; k < n; ++k) {
    const size_t a = static_cast<size_t>(segments[k] >> 32), b = static_cast<size_t>(segments[k] & 0xffffffffu);
    const double ax = P[2 * a], ay = P[2 * a + 1], dx = P[2 * b] - ax, dy = P[2 * b + 1] - ay;
    const double len = std::hypot(dx, dy);
    if (!(len > 0)) continue;
    const double tx = dx / len, ty = dy / len;  // along; the normal is (-ty, tx)
    // The pixel's profile across the line and along it (the same, the directions being normal).
    const PixelProfile prof(tx, ty);
    const double r = prof.reach();
    // Walk the major axis; across it the pixels whose profile meets the strip.
    const bool xmajor = std::abs(tx) >= std::abs(ty);
    const double am = xmajor ? ax : ay, an = xmajor ? ay : ax;  // a in (major, minor)
    const double tm = xmajor ? tx : ty, tn = xmajor ? ty : tx;
    const double slope = tn / tm, reach = (half + r) / std::abs(tm);
    const double m_lo = std::min(am, am + len * tm) - r, m_hi = std::max(am, am + len * tm) + r;
    const int mlim = xmajor ? w : h, nlim = xmajor ? h : w;
    const int i0 = std::max(0, static_cast<int>(std::ceil(m_lo - 0.5))), i1 = std::min(mlim - 1, static_cast<int>(std::floor(m_hi - 0.5)));
    for (int i = i0; i <= i1; ++i) {
      const double qm = i + 0.5;
      const double nl = an + (qm - am) * slope;  // the line's minor coordinate at qm
      const int j0 = std::max(0, static_cast<int>(std::ceil(nl - reach - 0.5)));
      const int j1 = std::min(nlim - 1, static_cast<int>(std::floor(nl + reach - 0.5)));
      for (int j = j0; j <= j1; ++j) {
        const double qn = j + 0.5;
        const double qx = xmajor ? qm : qn, qy = xmajor ? qn : qm;
        const double rx = qx - ax, ry = qy - ay;
        const double d = -rx * ty + ry * tx, s = rx * tx + ry * ty;
        // Across: the pixel's share in the strip |d'| <= w/2 (exact for a long line); along:
        // its share in [0, len].
        const double across = prof.cdf(half - d) - prof.cdf(-half - d);
        if (across <= 0) continue;
        const double along = prof.cdf(len - s) - prof.cdf(-s);
        if (along <= 0) continue;
        const int px = static_cast<int>(qx), py = static_cast<int>(qy);
        if (px < x0 || px > x1 || py < y0 || py > y1) continue;
        cov[static_cast<size_t>(py - y0) * cw + (px - x0)] *= static_cast<float>(1 - std::min(1.0, across * along));
      }
    }
  }
  const double cr = colour >> 16 & 255, cg = colour >> 8 & 255, cb = colour & 255;
  for (int y = y0; y <= y1; ++y) {
    const float* crow = cov.data() + static_cast<size_t>(y - y0) * cw;
    std::uint32_t* row = pixels + static_cast<size_t>(y) * stride;
    for (int x = x0; x <= x1; ++x) {
      const float c = 1 - crow[x - x0];
      if (c <= 0) continue;
      const double t = alpha * c;
      const std::uint32_t p = row[x];
      auto mixc = [&](int shift, double col) {
        const double v = (p >> shift & 255) * (1 - t) + col * t;
        return static_cast<std::uint32_t>(v + 0.5) << shift;
      };
      row[x] = (p & 0xff000000u) | mixc(16, cr) | mixc(8, cg) | mixc(0, cb);
    }
  }
}

}  // namespace orb
