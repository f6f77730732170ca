#pragma once
// Quad meshes from a seamless orbifold embedding (the paper's Fig. 1): with the tile scaled so the
// cones sit on the integer grid Z^2 (N cells per tile unit), the integer iso-lines of the map,
// which agree across the cut because every side map is a grid symmetry, cut the surface into
// quads; their corners are the integer points, located on the surface modulo the group.
#include <string>
#include <vector>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/surface_map.h"

namespace orb {

struct QuadMeshOptions {
  int resolution = 8;       ///< N: grid cells per tile unit (>= 1)
  double tolerance = 1e-9;  ///< barycentric slack of point location
  bool valid(std::string* why) const;
};

struct QuadMeshResult {
  RowMat3d V;                      ///< #Q vertices on the surface (3D)
  std::vector<std::array<int, 4>> quads;  ///< counter-clockwise in the parameter plane
  std::vector<SurfacePoint> vertex_point;  ///< where each vertex lies on the mesh as read
  std::vector<Eigen::Vector2d> vertex_uv;  ///< one integer grid point of each vertex (scaled plane)
  std::vector<int> mark_vertex;    ///< per mark: the quad vertex at its cone (-1 if none)
  int euler_characteristic = 0;    ///< V - E + F of the quad mesh
  int boundary_edges = 0, nonmanifold_edges = 0;  ///< edges with one / more than two quads
  int irregular_vertices = 0;      ///< valence != 4 away from the marks
  /// Quads with a corner or their centre in a flipped or degenerate face of the embedding (the
  /// parameterization is not bijective there, so the quad is inverted on the surface).
  int inverted_quads = 0;
  /// Quads whose 3D corners turn against the surface normal at their centre (coarse quads over a
  /// crease); informational.
  int folded_quads = 0;
  int unlocated = 0;               ///< grid points (neighbours, cell centres) not found on the surface
  std::vector<int> valence;        ///< #V
  bool closed_manifold() const { return boundary_edges == 0 && nonmanifold_edges == 0 && unlocated == 0; }
  nlohmann::json to_json() const;  ///< counts and checks
};

/// The quad mesh of `s` (an embedding onto 2222 or 442 without shape fix: the cones on integer
/// points of the tile). Throws InputError for another group, a tile with moduli changed (the
/// cones off the grid) or bad options.
QuadMeshResult extract_quads(const MappedSurface& s, const WallpaperGroup& group, const QuadMeshOptions& options);

}  // namespace orb
