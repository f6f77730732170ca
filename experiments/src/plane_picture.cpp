#include "plane_picture.h"
#include <algorithm>
#include <cmath>
#include "orbifold/analysis/point_location.h"

namespace orb::detail {

Image paint_uv_plane(const EmbedResult& r, int width,
                     const std::function<Rgb(const Eigen::Vector2d& q, double pixels_per_unit)>& colour) {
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

}  // namespace orb::detail
