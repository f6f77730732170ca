#include "orbifold/analysis/face_ply.h"
#include <cstdio>
#include "orbifold/analysis/measure_table.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/number_text.h"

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
  s.reserve(s.size() + static_cast<size_t>(V.rows()) * (uv ? 120 : 72) +
            static_cast<size_t>(nf) * (32 + 24 * (1 + table.size())));
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (k) s += ' ';
      append_shortest(s, V(i, k));  // shortest form that reads back exactly
    }
    if (uv)
      for (int k = 0; k < 2; ++k) {
        s += ' ';
        append_shortest(s, (*uv)(i, k));
      }
    s += '\n';
  }
  for (Eigen::Index f = 0; f < nf; ++f) {
    s += '3';
    for (int k = 0; k < 3; ++k) {
      s += ' ';
      append_integer(s, F(f, k));
    }
    s += ' ';
    append_shortest(s, m.area3d[f]);
    for (size_t q = 0; q < table.size(); ++q) {
      s += ' ';
      append_shortest(s, m.values[q][f]);
    }
    s += '\n';
  }
  return s;
}

}  // namespace orb
