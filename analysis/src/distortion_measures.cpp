#include "orbifold/analysis/distortion_measures.h"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include "orbifold/core/distortion.h"
#include "orbifold/core/errors.h"

namespace orb {

const Eigen::VectorXd& FaceMeasures::of(const std::string& name) const {
  const int k = measure_index(name);
  ORB_ASSERT(k < static_cast<int>(values.size()), "FaceMeasures has fewer measures than the table");
  return values[k];
}

FaceMeasures face_measures(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv) {
  if (F3.rows() != Fuv.rows())
    throw InputError("face_measures: " + std::to_string(F3.rows()) + " 3D faces but " + std::to_string(Fuv.rows()) +
                     " plane faces");
  if (F3.size() > 0 && (F3.minCoeff() < 0 || F3.maxCoeff() >= V.rows()))
    throw InputError("face_measures: a 3D face index is out of range");
  if (Fuv.size() > 0 && (Fuv.minCoeff() < 0 || Fuv.maxCoeff() >= uv.rows()))
    throw InputError("face_measures: a plane face index is out of range");
  const int nf = static_cast<int>(F3.rows());
  FaceMeasures m;
  m.area3d = face_areas(V, F3);
  std::vector<FaceMap> faces(nf);
  double total3 = 0, total_uv = 0;
  for (int f = 0; f < nf; ++f) {
    FaceMap& fm = faces[f];
    fm.J = face_jacobian(V, F3, uv, Fuv, f);
    fm.det = fm.J.allFinite() ? fm.J.determinant() : std::numeric_limits<double>::quiet_NaN();
    fm.area3d = m.area3d[f];
    if (std::isfinite(fm.det)) {
      total3 += fm.area3d;
      total_uv += fm.det * fm.area3d;
    }
  }
  const double scale = total_uv > 0 ? total3 / total_uv : std::numeric_limits<double>::quiet_NaN();
  const auto& table = measure_table();
  m.values.assign(table.size(), Eigen::VectorXd(nf));
  for (int f = 0; f < nf; ++f) {
    faces[f].area_scale = scale;
    for (size_t k = 0; k < table.size(); ++k) m.values[k][f] = table[k].per_face(faces[f]);
  }
  return m;
}

MeasureStats measure_stats(const Eigen::VectorXd& values, const Eigen::VectorXd& weights) {
  if (weights.size() != 0 && weights.size() != values.size())
    throw InputError("measure_stats: " + std::to_string(weights.size()) + " weights for " +
                     std::to_string(values.size()) + " values");
  MeasureStats s;
  std::vector<double> v;
  v.reserve(values.size());
  double sum = 0, wsum = 0, wv = 0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) { ++s.nonfinite; continue; }
    v.push_back(values[i]);
    sum += values[i];
    const double w = weights.size() ? weights[i] : 1.0;
    wsum += w;
    wv += w * values[i];
  }
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) {  // nearest rank: the smallest value with at least p of the values at or below it
    const size_t r = static_cast<size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, r == 0 ? 0 : r - 1)];
  };
  s.mean = sum / static_cast<double>(v.size());
  s.weighted_mean = wsum > 0 ? wv / wsum : s.mean;
  s.median = rank(0.5);
  s.p95 = rank(0.95);
  s.p99 = rank(0.99);
  s.min = v.front();
  s.max = v.back();
  return s;
}

nlohmann::json MeasureStats::to_json() const {
  return {{"count", count}, {"nonfinite", nonfinite}, {"mean", mean}, {"weighted_mean", weighted_mean},
          {"median", median}, {"p95", p95}, {"p99", p99}, {"min", min}, {"max", max}};
}

nlohmann::json measures_to_json(const FaceMeasures& m) {
  nlohmann::json j = nlohmann::json::object();
  const auto& table = measure_table();
  for (size_t k = 0; k < table.size() && k < m.values.size(); ++k)
    j[table[k].name] = measure_stats(m.values[k], m.area3d).to_json();
  return j;
}

}  // namespace orb
