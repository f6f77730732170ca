#pragma once
// `orbifold quads` / kind "quads": the quad mesh of a 2222 / 442 embedding (analysis/quad_mesh.h).
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/quad_mesh.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

/// "ok" when the quad mesh is a closed manifold with the input's Euler characteristic, valence 4
/// away from the marks and no inverted quad; else "not-a-quad-mesh" with the failed checks in *why.
std::string quad_status(const QuadMeshResult& q, int input_euler, std::string* why);

/// The width of quads_plane.png: oo.image_width, at most 1000 pixels.
int quad_plane_width(const OutputOptions& oo);

/// Writes into `dir` (created if missing): quads.obj (one `v` per quad vertex, one 4-corner `f`
/// per quad, counter-clockwise), quads.png (the quad mesh in 3D with its edges: render_quads; needs
/// oo.png and oo.render, within render_face_budget), quads_plane.png (quad_plane_picture at
/// quad_plane_width; oo.png) and summary.json (the checks, status, the embedding's record,
/// `extra`). Throws IOError.
void write_quad_outputs(const std::string& dir, const MappedSurface& s, const QuadMeshResult& q,
                        const QuadMeshOptions& o, const OutputOptions& oo = {},
                        const nlohmann::json& extra = nlohmann::json::object());

}  // namespace orb
