#pragma once
// `orbifold pattern` / kind "pattern": a group-invariant planar pattern (analysis/symmetric_pattern.h)
// pulled back through an orbifold embedding, written as a textured OBJ, its texture and a picture.
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/symmetric_pattern.h"
#include "orbifold/embeddings/embed.h"

namespace orb {

/// Largest colour difference (0..1 per channel) between the pattern at x and at g(x) over
/// `samples` points spread over the tile, for every side map g of the tile (pairings and mirrors):
/// once for the pattern itself, once for bilinear lookups of `texture` at the texture coordinates.
struct PatternInvariance {
  double pattern_max = 0, texture_max = 0, texture_mean = 0;
  int samples = 0, side_maps = 0;
  nlohmann::json to_json() const;
};
PatternInvariance check_pattern_invariance(const SymmetricPattern& p, const RgbRaster& texture, const Tile& tile,
                                           int samples = 2000);

/// Bilinear lookup of a texture repeated with period 1 in u and v (v up).
Rgb sample_texture(const RgbRaster& t, const Eigen::Vector2d& uv);

/// Writes into `dir` (created if missing): pattern.obj (the cut mesh; `vt` = texture coordinates of
/// each cut vertex, `mtllib pattern.mtl`), pattern.mtl (map_Kd texture.png), texture.png (one
/// lattice cell of the pattern, texture_size pixels square), render.png (the embedding coloured by
/// the pattern; png = false skips it) and summary.json (pattern, lattice, invariance check, the
/// embedding's record, `extra`). mesh: the mesh the embedding refers to. Throws IOError.
void write_pattern_outputs(const std::string& dir, const TriMesh& mesh, const EmbedResult& r,
                           const SymmetricPattern& p, const PatternOptions& po, int texture_size, bool png,
                           int image_width, const nlohmann::json& extra = nlohmann::json::object());

}  // namespace orb
