#pragma once
// Target angle sums of a CETM run for a wallpaper group, read off the group's roles.
#include <Eigen/Core>
#include "orbifold/core/mesh.h"
#include "orbifold/embeddings/orbifold_cut.h"
#include "orbifold/groups/group.h"

namespace orb {

/// #V targets: 2 pi / k at a cone of order k, pi / k at a corner (reflector) of order k, pi at
/// every other boundary vertex (a straight mirror), 2 pi at every other interior vertex (flat).
/// Roles are located through oc.role_vertex (the cut of m for group). Throws InputError if the
/// targets break Gauss-Bonnet (their sum must be pi #F), naming both sums.
Eigen::VectorXd cetm_target_angles(const TriMesh& m, const EdgeTopology& topo, const WallpaperGroup& group,
                                   const OrbifoldCut& oc);

}  // namespace orb
