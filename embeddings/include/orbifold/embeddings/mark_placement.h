#pragma once
// Where each user mark actually went: read off the result's UVs, not off the request.
#include <Eigen/Core>
#include <string>
#include <vector>
#include "orbifold/embeddings/embed.h"

namespace orb {

struct MarkPlacement {
  int index = -1;         ///< position in the user's mark list
  int vertex = -1;        ///< mesh vertex id (of r.mesh(input))
  std::string role;       ///< the role it was asked for (cut.mark_roles[index])
  std::string at_role;    ///< role of the tile vertex its reference copy sits at ("" if none)
  Eigen::Vector2d uv = Eigen::Vector2d::Zero();          ///< UV of the reference copy
  Eigen::Vector2d tile_point = Eigen::Vector2d::Zero();  ///< r.tile's point of `role` at that copy
  double error = 0;       ///< max over the mark's copies of |uv - its tile vertex's point|
};

/// One entry per mark, in the group's mark order. r must come from embed()/OrbifoldSolver;
/// ORB_ASSERT if a mark copy is not at a tile vertex (a broken cut).
std::vector<MarkPlacement> mark_placements(const EmbedResult& r);

}  // namespace orb
