#include "orbifold/analysis/distortion_measures.h"
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include "orbifold/core/distortion.h"
#include "orbifold/core/errors.h"

namespace orb {

namespace {
struct MeasureName { FaceMeasure m; const char* name; };
const MeasureName kMeasureNames[] = {{FaceMeasure::Conformal, "conformal"},
                                     {FaceMeasure::AreaLog, "area_log"},
                                     {FaceMeasure::Dirichlet, "dirichlet"},
                                     {FaceMeasure::Lscm, "lscm"},
                                     {FaceMeasure::SymmetricDirichlet, "symmetric_dirichlet"}};
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

const char* to_string(FaceMeasure m) {
  for (const auto& e : kMeasureNames) if (e.m == m) return e.name;
  ORB_ASSERT(false, "measure missing from table");
}
FaceMeasure face_measure_from_string(const std::string& s) {
  std::string names;
  for (const auto& e : kMeasureNames) {
    if (s == e.name) return e.m;
    names += names.empty() ? e.name : std::string(", ") + e.name;
  }
  throw InputError("unknown face measure '" + s + "' (valid: " + names + ")");
}
const std::vector<FaceMeasure>& all_face_measures() {
  static const std::vector<FaceMeasure> v = [] {
    std::vector<FaceMeasure> r;
    for (const auto& e : kMeasureNames) r.push_back(e.m);
    return r;
  }();
  return v;
}

const Eigen::VectorXd& FaceMeasures::of(FaceMeasure m) const {
  switch (m) {
    case FaceMeasure::Conformal: return conformal;
    case FaceMeasure::AreaLog: return area_log;
    case FaceMeasure::Dirichlet: return dirichlet;
    case FaceMeasure::Lscm: return lscm;
    case FaceMeasure::SymmetricDirichlet: return symmetric_dirichlet;
  }
  ORB_ASSERT(false, "measure missing from switch");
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
  m.conformal.resize(nf);
  m.area_log.resize(nf);
  m.dirichlet.resize(nf);
  m.lscm.resize(nf);
  m.symmetric_dirichlet.resize(nf);
  std::vector<double> det(nf);
  double total3 = 0, total_uv = 0;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Matrix2d J = face_jacobian(V, F3, uv, Fuv, f);
    m.conformal[f] = conformal_distortion(J);
    m.dirichlet[f] = J.squaredNorm();
    m.lscm[f] = std::pow(J(0, 0) - J(1, 1), 2) + std::pow(J(0, 1) + J(1, 0), 2);
    det[f] = J.determinant();
    if (!J.allFinite()) {
      m.symmetric_dirichlet[f] = kInf;
      det[f] = kNaN;
    } else if (det[f] > 0) {
      // |J^-1|_F^2 = |J|_F^2 / det^2 for a 2x2 matrix.
      m.symmetric_dirichlet[f] = m.dirichlet[f] * (1.0 + 1.0 / (det[f] * det[f]));
    } else {
      m.symmetric_dirichlet[f] = kInf;
    }
    if (std::isfinite(det[f])) {
      total3 += m.area3d[f];
      total_uv += det[f] * m.area3d[f];
    }
  }
  for (int f = 0; f < nf; ++f)
    m.area_log[f] = det[f] > 0 && total_uv > 0 ? std::log(det[f] * total3 / total_uv) : kNaN;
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
  for (FaceMeasure k : all_face_measures()) j[to_string(k)] = measure_stats(m.of(k), m.area3d).to_json();
  return j;
}

}  // namespace orb
