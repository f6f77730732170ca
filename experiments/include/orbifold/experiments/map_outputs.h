#pragma once
// `orbifold map` / kind "map": writing a surface-to-surface map (analysis/surface_map.h).
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/surface_map.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

/// A smooth scalar field on a mesh to show a map by (sin kx sin ky sin kz, four periods across the
/// bounding-box diagonal, values in [-1, 1]); #V.
Eigen::VectorXd transfer_field(const TriMesh& m);
/// The field of the source carried to the target's vertices: the value at each vertex's image
/// (barycentric interpolation on the source face it lands in; NaN where not located).
Eigen::VectorXd pull_field(const MapDirection& target_to_source, const TriMesh& source, const Eigen::VectorXd& field);

/// Writes into `dir` (created if missing): a_to_b.txt and b_to_a.txt (one line per source vertex:
/// `target_face b0 b1 b2`, 0-based face of the target mesh as read, barycentric coordinates;
/// `-1 0 0 0` for a vertex not located, counted in summary.json), a_to_b.obj (A's faces with its
/// vertices at their images on B; a vertex not located keeps its own position), summary.json
/// (SurfaceMapResult::to_json() plus `extra`), transfer.png (transfer_field on A and carried to
/// B, in 3D side by side: render_transfer; needs oo.png and oo.render, within render_face_budget)
/// and transfer_plane.png (the same in the two embeddings; oo.png). Throws IOError.
void write_map_outputs(const std::string& dir, const SurfaceMapResult& r, const OutputOptions& oo,
                       const nlohmann::json& extra = nlohmann::json::object());

}  // namespace orb
