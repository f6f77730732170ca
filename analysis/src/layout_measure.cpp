#include "orbifold/analysis/layout_measure.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>
#include <Eigen/Geometry>
#include "orbifold/core/errors.h"
#include "orbifold/core/number_text.h"
#include "orbifold/core/orient2d.h"
#include "orbifold/embeddings/measure.h"

namespace orb {

namespace {

std::string face_list(const std::vector<int>& faces) {
  std::string s;
  for (size_t i = 0; i < faces.size() && i < 5; ++i) s += (i ? ", " : "") + std::to_string(faces[i]);
  if (faces.size() > 5) s += ", ...";
  return s;
}

std::string num(double x) { return shortest_text(x); }  // reads back exactly

}  // namespace

LayoutMeasurement measure_layout(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv) {
  if (F3.rows() != Fuv.rows())
    throw InputError("face count mismatch: the 3D mesh has " + std::to_string(F3.rows()) + " faces, the UV layout " +
                     std::to_string(Fuv.rows()));
  if (F3.rows() == 0) throw InputError("no faces to measure");
  if (F3.minCoeff() < 0 || F3.maxCoeff() >= V.rows())
    throw InputError("a 3D face refers to vertex " + std::to_string(F3.maxCoeff()) + " of " + std::to_string(V.rows()));
  if (Fuv.minCoeff() < 0 || Fuv.maxCoeff() >= uv.rows())
    throw InputError("a UV face refers to UV " + std::to_string(Fuv.maxCoeff()) + " of " + std::to_string(uv.rows()));
  for (Eigen::Index i = 0; i < uv.rows(); ++i)
    if (!uv.row(i).allFinite())
      throw InputError("UV " + std::to_string(i) + " is not finite (" + num(uv(i, 0)) + ", " + num(uv(i, 1)) + ")");
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    if (!V.row(i).allFinite()) throw InputError("3D vertex " + std::to_string(i) + " is not finite");
  const double eps = std::numeric_limits<double>::epsilon();
  const double min_det = collapsed_area_bound((uv.colwise().maxCoeff() - uv.colwise().minCoeff()).norm());
  std::vector<int> flat3, flat_uv;
  LayoutMeasurement m;
  for (int f = 0; f < F3.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F3(f, 0)), b = V.row(F3(f, 1)), c = V.row(F3(f, 2));
    const double e1 = (b - a).norm(), e2 = (c - a).norm();
    if (!((b - a).cross(c - a).norm() > 8 * eps * e1 * e2) || e1 == 0 || e2 == 0) flat3.push_back(f);
    // The exact orientation census of the embedding (embeddings/measure.h), at the layout's scale.
    const Eigen::Vector2d p = uv.row(Fuv(f, 0)), q = uv.row(Fuv(f, 1)), r = uv.row(Fuv(f, 2));
    switch (classify_triangle(p, q, r, min_det)) {
      case TriangleOrientation::Positive: break;
      case TriangleOrientation::Collapsed: ++m.collapsed_faces; break;
      case TriangleOrientation::Degenerate: flat_uv.push_back(f); break;
      case TriangleOrientation::Flipped: ++m.flipped_faces; break;
    }
  }
  if (!flat3.empty())
    throw InputError(std::to_string(flat3.size()) + " degenerate (zero-area) faces in the 3D mesh: " + face_list(flat3));
  if (!flat_uv.empty())
    throw InputError(std::to_string(flat_uv.size()) + " degenerate (zero-area) faces in the UV layout: " +
                     face_list(flat_uv));
  m.faces = face_measures(V, F3, uv, Fuv);
  m.conformal = measure_stats(m.faces.of("conformal"), m.faces.area3d);
  return m;
}

nlohmann::json LayoutMeasurement::distortion_json() const {
  nlohmann::json j = conformal.to_json();
  j.erase("weighted_mean");
  j["area_weighted_mean"] = conformal.weighted_mean;
  j["max"] = conformal.nonfinite > 0 ? -1.0 : conformal.max;  // as embed: -1 stands for an infinite max
  return j;
}

std::string LayoutMeasurement::faces_csv() const {
  std::string s = "face,area_3d";
  for (const MeasureDef& d : measure_table()) s += std::string(",") + d.name;
  s += "\n";
  s.reserve(s.size() + static_cast<size_t>(faces.area3d.size()) * (8 + 24 * (1 + faces.values.size())));
  for (Eigen::Index f = 0; f < faces.area3d.size(); ++f) {
    append_integer(s, f);
    s += ',';
    append_shortest(s, faces.area3d[f]);
    for (const Eigen::VectorXd& v : faces.values) {
      s += ',';
      append_shortest(s, v[f]);
    }
    s += '\n';
  }
  return s;
}

}  // namespace orb
