// The output-option table: one line per OutputOptions field (see option_table.h).
#include <algorithm>
#include <cmath>
#include "orbifold/embeddings/option_builders.h"
#include "orbifold/experiments/outputs.h"

namespace orb {

bool OutputOptions::valid(std::string* why) const {
  if (image_width < 16 || image_width > 20000) {
    if (why) *why = "image_width must be in [16, 20000]";
    return false;
  }
  if (render_face_budget < 0) {
    if (why) *why = "render_face_budget must be >= 0";
    return false;
  }
  if (!std::isfinite(render_azimuth) || !std::isfinite(render_elevation) || std::abs(render_elevation) > 90) {
    if (why) *why = "render_azimuth must be finite and render_elevation in [-90, 90]";
    return false;
  }
  if (svg_face_budget < 0) {
    if (why) *why = "svg_face_budget must be >= 0";
    return false;
  }
  return true;
}

ApplicationView application_view(const OutputOptions& oo, long long faces, int width) {
  ApplicationView v;
  v.render.width = width;
  v.render.height = std::max(16, width * 3 / 4);
  // 2 x 2 samples per pixel: 3 x 3 cost 2.25 times the rasterizing and shading for no difference
  // to see at the pictures' 1200 pixels (bench/README.md "Pictures that cost what they show").
  v.render.supersample = 2;
  v.render.azimuth_deg = oo.render_azimuth;
  v.render.elevation_deg = oo.render_elevation;
  v.render.up = oo.render_up;
  v.auto_view = oo.render_auto_view;
  return v;
}

const std::vector<OptionSpec<OutputOptions>>& output_option_table() {
  using O = OutputOptions;
  using namespace detail;
  static const std::vector<OptionSpec<O>> table = {
      bool_option<O>("obj", "--no-obj", "embedding.obj and cut_vertices.csv", [](O& o) -> auto& { return o.obj; }),
      bool_option<O>("summary", "--no-summary", "summary.json", [](O& o) -> auto& { return o.summary; }),
      bool_option<O>("png", "--no-png", "PNG pictures", [](O& o) -> auto& { return o.png; }),
      bool_option<O>("svg", "--no-svg", "SVG pictures (within svg_face_budget)", [](O& o) -> auto& { return o.svg; }),
      bool_option<O>("tiling", "--tiling", "also the tiling picture (the embedding and its images under the group)",
                     [](O& o) -> auto& { return o.tiling; }),
      integer_option<O>("image_width", "--width", "picture width in pixels", [](O& o) -> auto& { return o.image_width; }),
      integer_option<O>("svg_face_budget", "--svg-face-budget",
                        "an SVG is written only if it draws at most this many triangles (copies x faces); else a note in summary.json",
                        [](O& o) -> auto& { return o.svg_face_budget; }),
      bool_option<O>("render", "--no-render",
                     "render.png (3D, coloured by distortion, marks as spheres, cuts as tubes) and render_uv.png (UV checkerboard)",
                     [](O& o) -> auto& { return o.render; }),
      integer_option<O>("render_face_budget", "--render-face-budget",
                        "the 3D renders are written only for meshes with at most this many faces; else a note in summary.json",
                        [](O& o) -> auto& { return o.render_face_budget; }),
      bool_option<O>("render_auto_view", "--no-render-auto-view",
                     "3D render: view from the side showing the marks and the cut (off: render_azimuth/render_elevation)",
                     [](O& o) -> auto& { return o.render_auto_view; }),
      number_option<O>("render_azimuth", "--render-azimuth", "3D render without auto view: azimuth around render_up, degrees (0 = from the front: +z for y up, -y for z up)",
                       [](O& o) -> auto& { return o.render_azimuth; }),
      number_option<O>("render_elevation", "--render-elevation", "3D render without auto view: elevation above the plane normal to render_up, degrees",
                       [](O& o) -> auto& { return o.render_elevation; }),
      enum_option<O>("render_up", "--render-up",
                     "3D render: the mesh's up axis, drawn upwards (z for z-up meshes); azimuth turns around it",
                     [](O& o) -> auto& { return o.render_up; }, &all_up_axes, &to_string, &up_axis_from_string),
  };
  return table;
}

}  // namespace orb
