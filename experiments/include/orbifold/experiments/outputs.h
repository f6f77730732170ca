#pragma once
// Writing an embedding's outputs: cut mesh OBJ with per-corner vt, JSON summary, pictures.
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/embeddings/embed.h"

namespace orb {

struct OutputOptions {
  bool obj = true;      ///< cut mesh with per-corner UVs
  bool summary = true;  ///< summary.json
  bool png = true, svg = true;
  bool tiling = false;  ///< also tiling.png / tiling.svg (images under nearby group elements)
  int image_width = 1200;
  bool valid(std::string* why) const;
};

/// The result struct as JSON (everything but the per-vertex arrays).
nlohmann::json result_to_json(const EmbedResult& r, const WallpaperGroup& g, const EmbedOptions& o);

/// Writes the outputs into `dir` (created if missing). Throws IOError.
void write_embedding_outputs(const std::string& dir, const TriMesh& mesh, const WallpaperGroup& g,
                             const EmbedResult& r, const EmbedOptions& eo, const OutputOptions& oo,
                             const nlohmann::json& extra = nlohmann::json::object());

/// A folder filled under a temporary name and moved to its final name on commit(); if the
/// object dies without commit() the temporary folder is removed, so a failed run leaves nothing
/// under the output name. An existing final folder is replaced only on commit.
class StagedDir {
public:
  explicit StagedDir(const std::string& final_dir);
  ~StagedDir();
  const std::string& path() const { return tmp_; }
  void commit();
private:
  std::string final_, tmp_;
  bool committed_ = false;
};

}  // namespace orb
