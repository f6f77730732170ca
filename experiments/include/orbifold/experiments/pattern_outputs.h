#pragma once
// `orbifold pattern` / kind "pattern": a group-invariant planar pattern (analysis/symmetric_pattern.h)
// pulled back through an orbifold embedding, written as a textured OBJ, its texture and a picture.
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/symmetric_pattern.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

/// Largest colour difference (0..1 per channel) between the pattern at x and at g(x) over
/// `samples` points spread over the tile, for every side map g of the tile (pairings and mirrors):
/// once for the pattern itself, once for bilinear lookups of `texture` at the texture coordinates.
struct PatternInvariance {
  double pattern_max = 0, texture_max = 0, texture_mean = 0;
  int samples = 0, side_maps = 0;
  nlohmann::json to_json() const;
};
PatternInvariance check_pattern_invariance(const SymmetricPattern& p, const Image& texture, const Tile& tile,
                                           int samples = 2000);


/// Writes into `dir` (created if missing): pattern.obj (the cut mesh; `vt` = texture coordinates of
/// each cut vertex, `mtllib pattern.mtl`), pattern.mtl (map_Kd texture.png), texture.png (one
/// lattice cell of the pattern, texture_size pixels square), render.png (the mesh in 3D textured
/// with the pattern: render_pattern; needs oo.png and oo.render, within render_face_budget),
/// pattern_plane.png (pattern_plane_picture; oo.png) and summary.json (pattern,
/// lattice, invariance check, the embedding's record, `extra`). mesh: the mesh the embedding
/// refers to. Throws IOError.
void write_pattern_outputs(const std::string& dir, const TriMesh& mesh, const EmbedResult& r,
                           const SymmetricPattern& p, const PatternOptions& po, int texture_size,
                           const OutputOptions& oo, const nlohmann::json& extra = nlohmann::json::object());

}  // namespace orb
