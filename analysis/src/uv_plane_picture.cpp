#include "orbifold/analysis/uv_plane_picture.h"
#include <algorithm>
#include <cmath>
#include <string>
#include "orbifold/analysis/point_location.h"
#include "orbifold/core/errors.h"

namespace orb {

Image paint_uv_plane(const EmbedResult& r, int width,
                     const std::function<Rgb(const Eigen::Vector2d& q, double pixels_per_unit)>& colour) {
  if (width < 1) throw InputError("plane picture: width must be at least 1 pixel, found " + std::to_string(width));
  if (r.uv.rows() == 0 || r.uv_faces.rows() == 0) throw InputError("plane picture: the embedding has no UV layout");
  const Eigen::Vector2d lo = r.uv.colwise().minCoeff().transpose(), hi = r.uv.colwise().maxCoeff().transpose();
  const Eigen::Vector2d ext = (hi - lo).cwiseMax(1e-12);
  const double margin = 0.03 * ext.maxCoeff();
  const double scale = (width - 1) / (ext.x() + 2 * margin);
  Image img(width, std::max(1, static_cast<int>(std::ceil((ext.y() + 2 * margin) * scale))));
  const GroupPointLocator loc(r.uv, r.uv_faces, {Isometry::identity()});
  for (int j = 0; j < img.height; ++j)
    for (int i = 0; i < img.width; ++i) {
      const Eigen::Vector2d q(lo.x() - margin + (i + 0.5) / scale, hi.y() + margin - (j + 0.5) / scale);
      if (loc.locate_face(q) < 0) continue;
      img.set(i, j, colour(q, scale));
    }
  return img;
}

Image quad_plane_picture(const EmbedResult& r, int N, int width) {
  if (N < 1) throw InputError("quad plane picture: resolution must be at least 1, found " + std::to_string(N));
  return paint_uv_plane(r, width, [N](const Eigen::Vector2d& q, double scale) {
    const double a = q.x() * N, b = q.y() * N;
    const double fa = a - std::floor(a), fb = b - std::floor(b);
    const bool line = std::min({fa, 1 - fa, fb, 1 - fb}) * scale / N < 1.0;  // cell borders about 2 pixels wide
    const bool odd = (static_cast<long>(std::floor(a)) + static_cast<long>(std::floor(b))) & 1;
    const auto c = [](int r, int g, int b) { return Rgb{r / 255.0, g / 255.0, b / 255.0}; };
    return line ? c(30, 30, 40) : odd ? c(70, 110, 170) : c(235, 228, 210);
  });
}

Image pattern_plane_picture(const EmbedResult& r, const SymmetricPattern& p, int width) {
  return paint_uv_plane(r, width, [&](const Eigen::Vector2d& q, double) { return p.colour(q); });
}

}  // namespace orb
