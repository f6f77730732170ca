#pragma once
// Deterministic mark choice when the user has none: cones far apart (farthest-point sampling on
// edge-length geodesics, away from the boundary) and corners spread evenly along the boundary.
#include <string>
#include <vector>
#include "orbifold/core/mesh.h"
#include "orbifold/groups/group.h"

namespace orb {

/// Where the farthest-point sampling of the cones starts on a closed mesh (with corners it
/// starts from the corners; on a boundary without corners from vertex 0, as before).
struct SuggestMarksOptions {
  /// false (default): the first cone is the vertex farthest (straight line) from the mean of
  /// the vertices, each next one the vertex farthest along the mesh from those chosen (one
  /// shortest-path tree fewer). true: the earlier rule, the sampling seeded with vertex 0
  /// (which stays a source; the cones depended on the vertex numbering).
  bool seed_vertex0 = false;
  bool valid(std::string* why) const;
};

/// Vertex ids in the group's mark order. Throws MeshError if the mesh has too few interior or
/// boundary vertices for the group's marks, ConfigError if opt is not valid.
std::vector<int> suggest_marks(const TriMesh& m, const WallpaperGroup& group, const SuggestMarksOptions& opt = {});

}  // namespace orb
