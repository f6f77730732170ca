#include "orbifold/analysis/face_ply.h"
#include <cstdio>
#include "orbifold/analysis/measure_table.h"
#include "orbifold/core/errors.h"

namespace orb {

std::string face_measures_ply(const RowMat3d& V, const RowMat3i& F, const FaceMeasures& m, const RowMat2d* uv) {
  const Eigen::Index nf = F.rows();
  const auto& table = measure_table();
  if (m.values.size() != table.size())
    throw InputError("face PLY: " + std::to_string(m.values.size()) + " measures for a table of " +
                     std::to_string(table.size()));
  for (size_t q = 0; q < table.size(); ++q)
    if (m.values[q].size() != nf)
      throw InputError(std::string("face PLY: measure ") + table[q].name + " has " +
                       std::to_string(m.values[q].size()) + " values for " + std::to_string(nf) + " faces");
  if (m.area3d.size() != nf) throw InputError("face PLY: area_3d has the wrong size");
  if (uv && uv->rows() != V.rows())
    throw InputError("face PLY: " + std::to_string(uv->rows()) + " UVs for " + std::to_string(V.rows()) + " vertices");
  for (Eigen::Index f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (F(f, k) < 0 || F(f, k) >= V.rows())
        throw InputError("face PLY: face " + std::to_string(f) + " has vertex index " + std::to_string(F(f, k)) +
                         " outside [0, " + std::to_string(V.rows()) + ")");
  std::string s = "ply\nformat ascii 1.0\ncomment orbifold per-face distortion measures\n";
  s += "element vertex " + std::to_string(V.rows()) + "\nproperty double x\nproperty double y\nproperty double z\n";
  if (uv) s += "property double u\nproperty double v\n";
  s += "element face " + std::to_string(nf) + "\nproperty list uchar int vertex_indices\nproperty double area_3d\n";
  for (const MeasureDef& d : table) s += std::string("property double ") + d.name + "\n";
  s += "end_header\n";
  char buf[96];
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", V(i, 0), V(i, 1), V(i, 2));
    s += buf;
    if (uv) {
      std::snprintf(buf, sizeof buf, " %.17g %.17g", (*uv)(i, 0), (*uv)(i, 1));
      s += buf;
    }
    s += "\n";
  }
  for (Eigen::Index f = 0; f < nf; ++f) {
    std::snprintf(buf, sizeof buf, "3 %d %d %d %.17g", F(f, 0), F(f, 1), F(f, 2), m.area3d[f]);
    s += buf;
    for (size_t q = 0; q < table.size(); ++q) {
      std::snprintf(buf, sizeof buf, " %.17g", m.values[q][f]);
      s += buf;
    }
    s += "\n";
  }
  return s;
}

}  // namespace orb
