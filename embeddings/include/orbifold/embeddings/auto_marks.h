#pragma once
// Deterministic mark choice when the user has none: cones far apart (farthest-point sampling on
// edge-length geodesics, away from the boundary) and corners spread evenly along the boundary.
#include <vector>
#include "orbifold/core/mesh.h"
#include "orbifold/groups/group.h"

namespace orb {

/// Vertex ids in the group's mark order. Throws MeshError if the mesh has too few interior or
/// boundary vertices for the group's marks.
std::vector<int> suggest_marks(const TriMesh& m, const WallpaperGroup& group);

}  // namespace orb
