// Pictures: orbifold.render (a mesh in 3D coloured by a per-face or per-vertex value, as render.png:
// analysis/render3d.h), orbifold.project_to_pixels (where points land in that picture) and
// orbifold.draw_tile (the embedding in its tile, as tile.png / tiling.png: analysis/render.h).
// Each returns the picture as an (h, w, 3) uint8 RGB array and writes it as PNG when given a
// path. View keywords are the "outputs" keys of the experiment JSON (image_width, render_up,
// render_azimuth, render_elevation, render_auto_view): the same table, the same checks.
#include <algorithm>
#include <filesystem>
#include <memory>
#include <random>
#include <pybind11/stl.h>
#include "arrays.h"
#include "bindings.h"
#include "json_convert.h"
#include "orbifold/analysis/cut_decorations.h"
#include "orbifold/analysis/embedding_picture.h"
#include "orbifold/analysis/render.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/core/errors.h"
#include "orbifold/experiments/outputs.h"
#include "orbifold/groups/group_elements.h"
#include "orbifold/groups/mark_label.h"

namespace py = pybind11;
using nlohmann::json;

namespace orbpy {

orb::OutputOptions output_options_from(const py::dict& kw) {
  json obj = json::object();
  for (auto kv : kw) {
    if (kv.second.is_none()) continue;
    const std::string k = kv.first.cast<std::string>();
    orb::json_set_key(obj, k, from_python(kv.second, k));
  }
  const auto& table = orb::output_option_table();
  orb::check_known_keys(table, obj, "", {});
  orb::OutputOptions o;
  orb::read_options(table, obj, "", o);
  std::string why;
  if (!o.valid(&why)) throw orb::ConfigError("outputs: " + why);
  return o;
}

namespace {

Eigen::VectorXd values_or_empty(py::handle obj, const char* name, Eigen::Index n, const char* what) {
  if (obj.is_none()) return Eigen::VectorXd();
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  } catch (const py::error_already_set&) {
  }
  if (!a || a.ndim() != 1 || a.shape(0) != n)
    throw orb::InputError(std::string(name) + ": expected a float array of shape (" + std::to_string(n) + ",) (one per " +
                          what + ")" + (a ? ", found " + std::to_string(a.ndim()) + " dimensions of size " +
                                                std::to_string(a.ndim() ? a.shape(0) : 0)
                                          : std::string(", found a non-numeric value")));
  return Eigen::Map<const Eigen::VectorXd>(a.data(), n);
}

py::array image_array(orb::Image img) {
  const py::ssize_t h = img.height, w = img.width;
  return owning(std::move(img.rgb), {h, w, 3});
}

std::string path_arg(py::handle p) { return py::str(p).cast<std::string>(); }

/// A 3D scene as render.png is drawn: the mesh, the value, the marks as spheres and the cut as
/// tubes of `result` (optional), the view of the output options (outputs.cpp's render.png).
struct Scene {
  orb::RowMat3d V;
  orb::RowMat3i F;
  orb::Scene3d scene;
  orb::Render3dOptions options;
};

void make_scene(Scene& s, py::handle V, py::handle F, py::handle face_value, py::handle vertex_value, double value_lo,
                double value_hi, py::handle result, const py::dict& kw) {
  s.V = float_rows3(V, "V");
  s.F = index_rows3(F, "F");
  const orb::OutputOptions oo = output_options_from(kw);
  s.scene.V = &s.V;
  s.scene.F = &s.F;
  s.scene.face_value = values_or_empty(face_value, "face_value", s.F.rows(), "face");
  s.scene.vertex_value = values_or_empty(vertex_value, "vertex_value", s.V.rows(), "vertex");
  if (s.scene.face_value.size() && s.scene.vertex_value.size())
    throw orb::InputError("give face_value or vertex_value, not both");
  orb::CutDecorations3d deco;
  if (!result.is_none()) {
    const ResultRef rr = result_ref(result, "result");
    if (rr.mesh->num_vertices() != s.V.rows())
      throw orb::InputError("result: its mesh has " + std::to_string(rr.mesh->num_vertices()) + " vertices, V has " +
                            std::to_string(s.V.rows()) + " (pass result.mesh)");
    deco = orb::cut_decorations_3d(s.V, rr.r->cut);
    s.scene.spheres = deco.spheres;
    s.scene.tubes = deco.tubes;
  }
  const orb::ApplicationView view = orb::application_view(oo, s.F.rows(), oo.image_width);
  s.options = view.render;
  if (view.auto_view) s.options.view_dir = orb::view_towards(deco, s.V, s.options.up);
  s.options.value_lo = value_lo;
  s.options.value_hi = value_hi;
  std::string why;
  if (!s.options.valid(&why)) throw orb::InputError("render options: " + why);
}

/// A fresh private folder for a temporary file; removed (with what is in it) by the destructor.
struct TempDir {
  std::filesystem::path dir;
  TempDir() {
    std::random_device rd;
    const auto base = std::filesystem::temp_directory_path();
    for (int i = 0; i < 100 && dir.empty(); ++i) {
      const auto d = base / ("orbifold-py-" + std::to_string(rd()));
      std::error_code ec;
      if (std::filesystem::create_directory(d, ec)) dir = d;
    }
    if (dir.empty()) throw orb::IOError("could not create a temporary folder in " + base.string());
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

const char* kViewDoc = R"(View keywords (the "outputs" keys of the experiment JSON, orbifold.options()
lists the run options; these are the output ones): image_width (1200; height 3/4 of it),
render_auto_view (True: from the side showing result's marks and cut, else the up axis's front),
render_azimuth / render_elevation (degrees, without auto view), render_up ("y", "z", "x", "-y", ...).)";

/// A docstring kept for the interpreter's lifetime (pybind11 keeps the pointer).
const char* doc(std::string text) {
  static std::vector<std::unique_ptr<std::string>> kept;
  kept.push_back(std::make_unique<std::string>(std::move(text)));
  return kept.back()->c_str();
}

}  // namespace

void bind_render(py::module_& m) {
  m.def(
      "render",
      [](py::handle V, py::handle F, py::handle face_value, py::handle vertex_value, py::handle path, double value_lo,
         double value_hi, py::handle result, py::kwargs kw) {
        Scene s;
        make_scene(s, V, F, face_value, vertex_value, value_lo, value_hi, result, kw);
        const std::string file = path.is_none() ? std::string() : path_arg(path);
        orb::Image img;
        {
          py::gil_scoped_release nogil;
          img = orb::render_scene(s.scene, s.options);
          if (!file.empty()) orb::write_png(img, file);
        }
        return image_array(std::move(img));
      },
      py::arg("V"), py::arg("F"), py::arg("face_value") = py::none(), py::arg("vertex_value") = py::none(),
      py::arg("path") = py::none(), py::arg("value_lo") = 1.0, py::arg("value_hi") = 3.0, py::arg("result") = py::none(),
      doc(std::string(R"(render(V, F, face_value=None, vertex_value=None, path=None, value_lo=1.0, value_hi=3.0, result=None, **view) -> array

The mesh V (#V, 3) / F (#F, 3) in 3D as render.png draws it (analysis/render3d.h: z-buffer,
3 x 3 supersampling, flat shading with a head light), coloured by face_value (#F,) or
vertex_value (#V,) through the distortion colour map (value_lo: its low end, value_hi: red; NaN
grey), else flat grey. result (an orbifold.Result whose mesh is V, F): its marks as spheres and
its cut as tubes, in the tile picture's colours. Returns the picture, (height, width, 3) uint8
RGB from the top left; path: also written there as PNG.
)") + kViewDoc + R"(
Raises InputError (arrays, sizes, value_lo >= value_hi), ConfigError (view keywords), IOError.)"));

  m.def(
      "project_to_pixels",
      [](py::handle V, py::handle F, py::handle points, py::handle result, py::kwargs kw) {
        Scene s;
        make_scene(s, V, F, py::none(), py::none(), 1.0, 3.0, result, kw);
        const orb::RowMat3d P = float_rows3(points, "points");
        const orb::Camera cam = orb::scene_camera(s.scene, s.options);
        orb::RowMat3d out(P.rows(), 3);
        for (Eigen::Index i = 0; i < P.rows(); ++i)
          out.row(i) = orb::project_to_pixel(cam, P.row(i).transpose(), s.options.width, s.options.height).transpose();
        const py::ssize_t n = out.rows();
        return owning(std::move(out), {n, 3});
      },
      py::arg("V"), py::arg("F"), py::arg("points"), py::arg("result") = py::none(),
      doc(std::string(R"(project_to_pixels(V, F, points, result=None, **view) -> (n, 3) array

Where the 3D points (n, 3) land in render(V, F, result=result, **view)'s picture (the same
camera): pixel x (right), y (down) — pixel (i, j) covers [i, i+1) x [j, j+1) — and the depth
along the view (> 0 in front).
)") + kViewDoc));

  m.def(
      "draw_tile",
      [](py::handle result, py::handle path, py::handle face_value, bool tiling, py::handle title, py::handle value_label,
         double distortion_cap, py::kwargs kw) {
        const ResultRef rr = result_ref(result, "result");
        const orb::EmbedResult& r = *rr.r;
        const orb::OutputOptions oo = output_options_from(kw);
        const orb::WallpaperGroup& g = *rr.group;
        // The picture of outputs.cpp's tile.png / tiling.png.
        orb::EmbeddingPicture ep = orb::embedding_picture(r, g, *rr.options, tiling, oo.image_width, distortion_cap);
        orb::Picture& pic = ep.picture;
        orb::PictureOptions& po = ep.options;
        if (!face_value.is_none())
          pic.face_value = values_or_empty(face_value, "face_value", r.cut.cut.F.rows(), "face");
        if (!title.is_none()) po.title = py::str(title).cast<std::string>();
        if (!value_label.is_none()) po.value_label = py::str(value_label).cast<std::string>();
        std::string why;
        if (!po.valid(&why)) throw orb::InputError("picture options: " + why);
        std::string file;
        std::unique_ptr<TempDir> tmp;
        if (path.is_none()) {
          tmp = std::make_unique<TempDir>();
          file = (tmp->dir / "tile.png").string();
        } else {
          file = path_arg(path);
        }
        orb::Image img;
        {
          py::gil_scoped_release nogil;
          orb::write_picture(pic, po, file, "");
          img = orb::read_png(file);
        }
        return image_array(std::move(img));
      },
      py::arg("result"), py::arg("path") = py::none(), py::arg("face_value") = py::none(), py::arg("tiling") = false,
      py::arg("title") = py::none(), py::arg("value_label") = py::none(), py::arg("distortion_cap") = 3.0,
      R"(draw_tile(result, path=None, face_value=None, tiling=False, title=None, value_label=None, distortion_cap=3.0, image_width=1200) -> array

The embedding of an orbifold.Result in its tile, as tile.png (analysis/render.h: faces coloured
by face_value (#F,), default the conformal distortion, from 1 (white) to distortion_cap (red),
flipped faces black, the tile's outline, the marks in their colours, the seams); tiling=True:
tiling.png (the embedding and its images under the group near the tile). title: default the
CLI's. Returns the picture as (height, width, 3) uint8 RGB (width = image_width); path: written
there as PNG (else through a temporary file, removed).
Raises InputError (not a Result, face_value's size), ConfigError (image_width), IOError.)");
}

}  // namespace orbpy
