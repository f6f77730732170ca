#pragma once
// Writing an embedding's outputs: cut mesh OBJ with per-corner vt, JSON summary, pictures.
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/application_renders.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/option_table.h"

namespace orb {

struct OutputOptions {
  bool obj = true;      ///< cut mesh with per-corner UVs
  bool summary = true;  ///< summary.json
  bool png = true, svg = true;
  bool tiling = false;  ///< also tiling.png / tiling.svg (images under nearby group elements)
  int image_width = 1200;
  /// An SVG is written only if it draws at most this many triangles (faces x copies): SVG
  /// size grows with the faces (about 100 bytes each), PNG does not. Else summary.json says why.
  int svg_face_budget = 100000;
  /// render.png (the mesh in 3D coloured by conformal distortion, marks as spheres, the cut as
  /// tubes in the tile picture's seam colours) and render_uv.png (a checkerboard through the UVs).
  bool render = true;
  int render_face_budget = 2000000;  ///< meshes with more faces are not rendered (summary.json says so)
  /// The view: from the side that shows the marks and the cut (cut_decorations.h view_towards),
  /// or, with render_auto_view off, from azimuth/elevation in degrees (render3d.h view_direction).
  bool render_auto_view = true;
  double render_azimuth = 0, render_elevation = 15;
  UpAxis render_up = UpAxis::Y;  ///< the mesh's up axis: drawn upwards; azimuth turns around it
  bool valid(std::string* why) const;  ///< defined with the table (output_options.cpp)
};

/// The 3D view the output options ask for, for a mesh of `faces` faces: `width` x 3/4 width
/// pixels, supersample 2 (for every size), azimuth/elevation and up axis; auto_view =
/// render_auto_view (aimed at the marks and the cut).
ApplicationView application_view(const OutputOptions& oo, long long faces, int width);

/// Every OutputOptions field (option_table.h; the table is in src/output_options.cpp).
const std::vector<OptionSpec<OutputOptions>>& output_option_table();

/// The result struct as JSON (everything but the per-vertex arrays).
nlohmann::json result_to_json(const EmbedResult& r, const WallpaperGroup& g, const EmbedOptions& o);

/// The summary.json record of a result without the keys of the files written (outputs) and of
/// the caller (mesh, marks): result_to_json, the git revision and the tile shape (requested, used,
/// from the shape fix). `eo`: the options of the solve (eo.tile_shape: the shape requested).
nlohmann::json embedding_summary_json(const EmbedResult& r, const EmbedOptions& eo);

class EarlyPictures;  // early_pictures.h

/// Writes the outputs into `dir` (created if missing): embedding.obj (cut mesh; one `v` per cut
/// vertex with the exact input position, `vt` i = UV of cut vertex i), cut_vertices.csv (each
/// cut vertex's mesh vertex and whether refinement added it), summary.json, pictures. Throws IOError.
/// The files are written on three threads (the OBJ and CSV; the 3D renders; the tile picture).
/// early (optional): the renders' raster drawn during the solve (EarlyPictures given to embed()).
void write_embedding_outputs(const std::string& dir, const TriMesh& mesh, const WallpaperGroup& g,
                             const EmbedResult& r, const EmbedOptions& eo, const OutputOptions& oo,
                             const nlohmann::json& extra = nlohmann::json::object(), EarlyPictures* early = nullptr);


/// summary.json of a run that failed: status "error", the message and the exit code it stands for.
void write_error_summary(const std::string& dir, const std::string& run, const std::string& message, int exit_code,
                         const nlohmann::json& extra = nlohmann::json::object());

/// Whether an SVG drawing `faces_drawn` triangles fits the budget; else `*note` says why not.
bool svg_within_budget(long long faces_drawn, const OutputOptions& oo, std::string* note);

}  // namespace orb
