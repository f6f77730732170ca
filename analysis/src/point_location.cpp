#include "orbifold/analysis/point_location.h"
#include <algorithm>
#include <cmath>
#include <string>
#include "orbifold/core/errors.h"
#include "orbifold/groups/group_elements.h"

namespace orb {

namespace {
/// Barycentric coordinates of q in triangle (a, b, c); NaN if the triangle is degenerate.
Eigen::Vector3d barycentric(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                            const Eigen::Vector2d& c) {
  const double det = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  const double l1 = ((q - a).x() * (c - a).y() - (q - a).y() * (c - a).x()) / det;
  const double l2 = ((b - a).x() * (q - a).y() - (b - a).y() * (q - a).x()) / det;
  return {1 - l1 - l2, l1, l2};
}
}  // namespace

GroupPointLocator::GroupPointLocator(const RowMat2d& uv, const RowMat3i& F, std::vector<Isometry> elements)
    : uv_(uv), F_(F), elements_(std::move(elements)) {
  if (elements_.empty()) throw InputError("point location: no group elements given");
  if (F_.size() > 0 && (F_.minCoeff() < 0 || F_.maxCoeff() >= uv_.rows()))
    throw InputError("point location: a face index is out of range (" + std::to_string(uv_.rows()) + " points)");
  const int nf = static_cast<int>(F_.rows());
  if (nf == 0 || uv_.rows() == 0) {
    lo_.setZero();
    cell_.setOnes();
    cell_start_.assign(2, 0);
    return;
  }
  lo_ = uv_.colwise().minCoeff().transpose();
  const Eigen::Vector2d hi = uv_.colwise().maxCoeff().transpose();
  const Eigen::Vector2d ext = (hi - lo_).cwiseMax(1e-300);
  const double side = std::sqrt(ext.x() * ext.y() / std::max(1, nf));
  nx_ = std::clamp(static_cast<int>(std::ceil(ext.x() / std::max(side, 1e-300))), 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil(ext.y() / std::max(side, 1e-300))), 1, 4096);
  cell_ = Eigen::Vector2d(ext.x() / nx_, ext.y() / ny_);
  auto cell_range = [&](int f, int& x0, int& x1, int& y0, int& y1) {
    Eigen::Vector2d a = uv_.row(F_(f, 0)), b = a;
    for (int j = 1; j < 3; ++j) {
      a = a.cwiseMin(Eigen::Vector2d(uv_.row(F_(f, j))));
      b = b.cwiseMax(Eigen::Vector2d(uv_.row(F_(f, j))));
    }
    x0 = std::clamp(static_cast<int>(std::floor((a.x() - lo_.x()) / cell_.x())), 0, nx_ - 1);
    x1 = std::clamp(static_cast<int>(std::floor((b.x() - lo_.x()) / cell_.x())), 0, nx_ - 1);
    y0 = std::clamp(static_cast<int>(std::floor((a.y() - lo_.y()) / cell_.y())), 0, ny_ - 1);
    y1 = std::clamp(static_cast<int>(std::floor((b.y() - lo_.y()) / cell_.y())), 0, ny_ - 1);
  };
  cell_start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (size_t c = 0; c + 1 < cell_start_.size(); ++c) cell_start_[c + 1] += cell_start_[c];
      cell_faces_.resize(cell_start_.back());
      fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    }
    for (int f = 0; f < nf; ++f) {
      int x0, x1, y0, y1;
      cell_range(f, x0, x1, y0, y1);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const int c = y * nx_ + x;
          if (pass == 0) ++cell_start_[c + 1];
          else cell_faces_[fill[c]++] = f;
        }
    }
  }
}

int GroupPointLocator::locate_face(const Eigen::Vector2d& q, Eigen::Vector3d* bary, double tol) const {
  if (F_.rows() == 0) return -1;
  const Eigen::Vector2d hi = lo_ + Eigen::Vector2d(cell_.x() * nx_, cell_.y() * ny_);
  const double slack = 1e-9 * std::max(cell_.x() * nx_, cell_.y() * ny_);
  if (!(q.x() >= lo_.x() - slack && q.y() >= lo_.y() - slack && q.x() <= hi.x() + slack && q.y() <= hi.y() + slack))
    return -1;
  const int cx = std::clamp(static_cast<int>(std::floor((q.x() - lo_.x()) / cell_.x())), 0, nx_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor((q.y() - lo_.y()) / cell_.y())), 0, ny_ - 1);
  const int c = cy * nx_ + cx;
  for (int i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
    const int f = cell_faces_[i];
    const Eigen::Vector3d l =
        barycentric(q, uv_.row(F_(f, 0)), uv_.row(F_(f, 1)), uv_.row(F_(f, 2)));
    if (l.allFinite() && l.minCoeff() >= -tol) {
      if (bary) *bary = l;
      return f;
    }
  }
  return -1;
}

PlaneLocation GroupPointLocator::locate(const Eigen::Vector2d& p, double tol) const {
  PlaneLocation loc;
  for (size_t k = 0; k < elements_.size(); ++k) {
    const Eigen::Vector2d q = elements_[k].inverse()(p);
    Eigen::Vector3d l;
    const int f = locate_face(q, &l, tol);
    if (f < 0) continue;
    loc.found = true;
    loc.element = static_cast<int>(k);
    loc.g = elements_[k];
    loc.face = f;
    loc.barycentric = l;
    return loc;
  }
  return loc;
}

std::vector<PlaneLocation> GroupPointLocator::locate_all(const Eigen::Vector2d& p, double tol) const {
  std::vector<PlaneLocation> out;
  if (F_.rows() == 0) return out;
  const Eigen::Vector2d hi = lo_ + Eigen::Vector2d(cell_.x() * nx_, cell_.y() * ny_);
  const double slack = 1e-9 * std::max(cell_.x() * nx_, cell_.y() * ny_);
  for (size_t k = 0; k < elements_.size(); ++k) {
    const Eigen::Vector2d q = elements_[k].inverse()(p);
    if (!(q.x() >= lo_.x() - slack && q.y() >= lo_.y() - slack && q.x() <= hi.x() + slack && q.y() <= hi.y() + slack))
      continue;
    // Every cell the slack box around q touches: a point on a cell border may sit in a face
    // listed only in the neighbouring cell.
    const auto cell_of = [&](double v, double lo, double c, int n) {
      return std::clamp(static_cast<int>(std::floor((v - lo) / c)), 0, n - 1);
    };
    const int x0 = cell_of(q.x() - slack, lo_.x(), cell_.x(), nx_), x1 = cell_of(q.x() + slack, lo_.x(), cell_.x(), nx_);
    const int y0 = cell_of(q.y() - slack, lo_.y(), cell_.y(), ny_), y1 = cell_of(q.y() + slack, lo_.y(), cell_.y(), ny_);
    const size_t first = out.size();
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx) {
        const int c = cy * nx_ + cx;
        for (int i = cell_start_[c]; i < cell_start_[c + 1]; ++i) {
          const int f = cell_faces_[i];
          bool seen = false;
          for (size_t j = first; j < out.size(); ++j) seen = seen || out[j].face == f;
          if (seen) continue;
          const Eigen::Vector3d l = barycentric(q, uv_.row(F_(f, 0)), uv_.row(F_(f, 1)), uv_.row(F_(f, 2)));
          if (!(l.allFinite() && l.minCoeff() >= -tol)) continue;
          PlaneLocation loc;
          loc.found = true;
          loc.element = static_cast<int>(k);
          loc.g = elements_[k];
          loc.face = f;
          loc.barycentric = l;
          out.push_back(loc);
        }
      }
  }
  return out;
}

GroupPointLocator group_point_locator(const RowMat2d& uv, const RowMat3i& F, const Tile& tile, double radius) {
  return GroupPointLocator(uv, F, group_elements_near(tile, radius));
}

}  // namespace orb
