#include "orbifold/analysis/geodesic_mask.h"
#include <cmath>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"

namespace orb {

Eigen::VectorXd edge_graph_distance(const TriMesh& m, const std::vector<int>& sources) {
  if (sources.empty()) throw InputError("distance from marks: no mark given");
  for (int s : sources)
    if (s < 0 || s >= m.num_vertices())
      throw InputError("distance from marks: vertex " + std::to_string(s) + " is out of range (the mesh has " +
                       std::to_string(m.num_vertices()) + " vertices)");
  const EdgeTopology topo(m);
  const ShortestPathTree t = shortest_path_tree(m, topo, sources);
  Eigen::VectorXd d(m.num_vertices());
  for (int v = 0; v < m.num_vertices(); ++v) d[v] = t.dist[v];  // inf where unreachable
  return d;
}

std::vector<char> faces_away_from(const TriMesh& m, const std::vector<int>& sources, double radius) {
  if (!(radius >= 0) || !std::isfinite(radius))
    throw InputError("distance from marks: radius " + std::to_string(radius) + " must be a finite number >= 0");
  if (sources.empty()) return std::vector<char>(m.num_faces(), 1);  // a group without cones: no face is near a mark
  const Eigen::VectorXd d = edge_graph_distance(m, sources);
  std::vector<char> mask(m.num_faces(), 0);
  for (int f = 0; f < m.num_faces(); ++f)
    mask[f] = d[m.F(f, 0)] > radius && d[m.F(f, 1)] > radius && d[m.F(f, 2)] > radius;
  return mask;
}

MeasureStats measure_stats_where(const Eigen::VectorXd& values, const Eigen::VectorXd& weights,
                                 const std::vector<char>& mask) {
  if (static_cast<Eigen::Index>(mask.size()) != values.size() || (weights.size() && weights.size() != values.size()))
    throw InputError("masked statistics: " + std::to_string(values.size()) + " values, " +
                     std::to_string(weights.size()) + " weights and " + std::to_string(mask.size()) + " mask entries");
  int n = 0;
  for (char c : mask) n += c != 0;
  Eigen::VectorXd v(n), w(weights.size() ? n : 0);
  for (Eigen::Index f = 0, k = 0; f < values.size(); ++f)
    if (mask[static_cast<size_t>(f)]) {
      v[k] = values[f];
      if (weights.size()) w[k] = weights[f];
      ++k;
    }
  return measure_stats(v, w);
}

double bounding_box_diagonal(const TriMesh& m) {
  if (m.V.rows() == 0) return 0;
  return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm();
}

}  // namespace orb
