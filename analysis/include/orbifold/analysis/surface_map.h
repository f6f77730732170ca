#pragma once
// Surface-to-surface maps through a common orbifold (the paper's Section 6, Fig. 13): embed A
// and B onto the same orbifold with corresponding marks on the same cones, then f = Phi_B^-1 o
// Phi_A: every vertex of A is located (modulo the group) in B's embedding, and vice versa.
#include <array>
#include <string>
#include <vector>
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/embeddings/embed.h"

namespace orb {

struct SurfaceMapOptions {
  /// Options of both embeddings. The shape fix is never applied to a map: both embeddings use the
  /// group's tile mapped by embed.tile_shape, the same affine normalization for both (with four
  /// marks on 2222 this is the paper's 4-point quasiconformal map).
  EmbedOptions embed;
  double locate_tolerance = 1e-9;  ///< barycentric slack of point location (>= 0, < 0.1)
  bool valid(std::string* why) const;
};

/// A point on a mesh: a face of the mesh as read and barycentric coordinates (sum 1).
struct SurfacePoint {
  int face = -1;  ///< -1: none
  Eigen::Vector3d bary = Eigen::Vector3d::Zero();
};

/// One mesh embedded for mapping: the mesh as read, the mesh actually embedded (boundary chords
/// split for mirror groups) and how the two relate.
struct MappedSurface {
  TriMesh mesh;                  ///< as read
  TriMesh refined;               ///< the embedded mesh (= mesh when no chord was split)
  std::vector<int> parent_face;  ///< #F(refined): the face of `mesh` each face lies in
  std::vector<std::array<int, 2>> split_edge;  ///< per added vertex: the two vertices it halves
  EmbedResult embedding;         ///< of `refined`
  /// The point of `mesh` for barycentric coordinates l over the cut vertices of face f_cut of
  /// the embedding (its rows of embedding.uv_faces).
  SurfacePoint point_of(int f_cut, const Eigen::Vector3d& l) const;
  Eigen::Vector3d position(const SurfacePoint& p) const;  ///< 3D position on `mesh`
  double diagonal() const;  ///< bounding-box diagonal of `mesh`
};

/// Embeds `m` (splitting boundary chords first when the group has mirrors and the options ask
/// for it). Throws as embed() does.
MappedSurface embed_for_map(const TriMesh& m, const WallpaperGroup& group, const std::vector<int>& marks,
                            const EmbedOptions& options);

/// The vertices of one surface located on the other.
struct MapDirection {
  std::vector<SurfacePoint> image;  ///< #V(source as read): the image of each vertex (face -1: not located)
  RowMat3d positions;               ///< #V by 3: 3D positions of the images (NaN where not located)
  int not_located = 0;       ///< vertices no copy of the target's embedding contains
  int multiply_located = 0;  ///< vertices found at two target points farther apart than 1e-7 diagonal
  int group_elements = 0;    ///< images of the target's embedding searched
  double locate_seconds = 0; ///< locating every vertex (first hit, grid over the target's faces)
  double check_seconds = 0;  ///< the exhaustive search behind multiply_located
  nlohmann::json to_json() const;  ///< counts and timings
};

/// Locates every vertex of src's mesh (as read) in dst's embedding and its images under the
/// group. Both must be embeddings onto the same orbifold (same group and tile).
MapDirection map_vertices(const MappedSurface& src, const MappedSurface& dst, double tolerance);

struct SurfaceMapResult {
  MappedSurface a, b;
  MapDirection a_to_b, b_to_a;
  std::vector<double> mark_error_a, mark_error_b;  ///< per mark: |f(mark) - partner| / diagonal of the target
  /// a -> b -> a at A's vertices (B's image of a vertex mapped back by interpolating b_to_a on
  /// B's face), distance / diagonal of A; and b -> a -> b.
  MeasureStats round_trip_a, round_trip_b;
  FaceMeasures distortion;   ///< of the piecewise-linear map from A's faces to the triangles of their images
  int reversed_faces = 0;    ///< image triangles facing against B's surface
  MapStatus status = MapStatus::Ok;
  std::string message;       ///< why the status is not ok
  StageTimes times_a, times_b;  ///< the two embeddings' own stage times
  /// Wall times: each embedding (with chord splitting and any re-solve), the measures, everything.
  double seconds_embed_a = 0, seconds_embed_b = 0, seconds_measures = 0, seconds_total = 0;
  nlohmann::json to_json() const;  ///< every check, statistics and timings (summary.json)
};

/// The map between A and B: both embedded onto `group` with marks_a[k] and marks_b[k] on the
/// same role. Throws InputError (different mark counts, bad options), MeshError / SolverError as
/// embed() does. A map with a vertex not located exactly once, marks not on marks or an embedding
/// that is not usable comes back with status != Ok and the cause in message.
SurfaceMapResult compute_surface_map(const TriMesh& A, const TriMesh& B, const WallpaperGroup& group,
                                     const std::vector<int>& marks_a, const std::vector<int>& marks_b,
                                     const SurfaceMapOptions& options = {});

}  // namespace orb
