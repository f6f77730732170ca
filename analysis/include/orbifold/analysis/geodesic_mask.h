#pragma once
// Faces far from the marks: distortion concentrates in the cones' 1-rings, so statistics are
// also reported over the faces farther than a geodesic radius from every mark. The distance is
// Dijkstra's on the edge graph (edge lengths): an upper bound of the surface's geodesic distance
// (exact along edges; off by the usual few percent of a mesh-graph metric elsewhere).
#include <vector>
#include <Eigen/Core>
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/core/mesh.h"

namespace orb {

/// Edge-graph distance (#V) from the nearest source vertex; inf where unreachable.
/// Throws InputError for a source id out of range or an empty source list.
Eigen::VectorXd edge_graph_distance(const TriMesh& m, const std::vector<int>& sources);

/// Per face (#F): 1 if all three corners are farther than `radius` from the sources, else 0; no
/// sources (a group without cones): every face 1. radius >= 0 (mesh units); throws InputError
/// otherwise and for a source out of range.
std::vector<char> faces_away_from(const TriMesh& m, const std::vector<int>& sources, double radius);

/// measure_stats over the faces with mask[f] != 0 (values, weights and mask of equal size #F;
/// weights may be empty). Throws InputError on a size mismatch.
MeasureStats measure_stats_where(const Eigen::VectorXd& values, const Eigen::VectorXd& weights,
                                 const std::vector<char>& mask);

/// The bounding-box diagonal of the mesh's vertices (0 for an empty mesh): the unit of the
/// `away_radius` options (a radius given as a fraction of it).
double bounding_box_diagonal(const TriMesh& m);

}  // namespace orb
