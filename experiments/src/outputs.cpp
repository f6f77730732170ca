#include "orbifold/experiments/outputs.h"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <system_error>
#include "orbifold/analysis/embedding_picture.h"
#include "orbifold/analysis/render.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/core/number_text.h"
#include "orbifold/core/progress.h"
#include "orbifold/groups/mark_label.h"
#include "orbifold/groups/verify.h"
#include "orbifold/experiments/early_pictures.h"
#include "orbifold/experiments/embedding_render.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

namespace {
nlohmann::json mat2(const Eigen::Matrix2d& m) { return {{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}}; }

// Per role, the sum of the tile's interior angles at the vertices of that role, in degrees: a
// cone of order k gets 360/k (the paper's cone angles, Fig. 3), a corner of order k 180/k.
nlohmann::json tile_angles_deg(const Tile& t) {
  nlohmann::json out = nlohmann::json::object();
  const size_t n = t.vertices.size();
  for (size_t i = 0; i < n && n >= 3; ++i) {
    const Eigen::Vector2d v = t.vertices[i].pos, e1 = t.vertices[(i + 1) % n].pos - v,
                          e2 = t.vertices[(i + n - 1) % n].pos - v;
    double a = std::atan2(e1.x() * e2.y() - e1.y() * e2.x(), e1.dot(e2));
    if (a < 0) a += 2 * 3.14159265358979323846;
    const std::string& role = t.vertices[i].role;
    out[role] = (out.contains(role) ? out[role].get<double>() : 0.0) + a * 180 / 3.14159265358979323846;
  }
  return out;
}
}  // namespace

nlohmann::json result_to_json(const EmbedResult& r, const WallpaperGroup&, const EmbedOptions&) {
  return r.to_json();  // the group and the options are recorded in the result
}

nlohmann::json embedding_summary_json(const EmbedResult& r, const EmbedOptions& eo) {
  nlohmann::json j = r.to_json();  // the group and the options are recorded in the result
  j["git_revision"] = git_revision();
  // The tile used: reference tile -> result tile is `used` = (shape fix) x `requested`.
  j["tile_shape"] = {{"requested", mat2(eo.tile_shape)},
                     {"used", mat2(r.shape_map)},
                     {"from_shape_fix", mat2(r.shape_map * eo.tile_shape.inverse())}};
  j["tile_angles_deg"] = tile_angles_deg(r.tile);
  return j;
}

bool svg_within_budget(long long faces_drawn, const OutputOptions& oo, std::string* note) {
  if (faces_drawn <= oo.svg_face_budget) return true;
  if (note)
    *note = "not written: it would draw " + std::to_string(faces_drawn) + " triangles, above svg_face_budget " +
            std::to_string(oo.svg_face_budget) + " (see the PNG, or raise outputs.svg_face_budget)";
  return false;
}

void write_embedding_outputs(const std::string& dir, const TriMesh& input, const WallpaperGroup& g,
                             const EmbedResult& r, const EmbedOptions& eo, const OutputOptions& oo,
                             const nlohmann::json& extra, EarlyPictures* early) {
  const TriMesh& mesh = r.mesh(input);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  nlohmann::json written = nlohmann::json::array(), skipped = nlohmann::json::object();
  const int n_input = input.num_vertices();
  const int nc = r.cut.cut.num_vertices();
  // embedding.obj and cut_vertices.csv are written on another thread while the pictures are
  // drawn (joined before summary.json; a failure there is rethrown by get()).
  TriMesh cut;  // before the future: a throwing picture waits for the writer (~future) before cut goes
  std::future<void> obj_writer;
  if (oo.obj) {
    // Cut mesh: vertex c is a copy of mesh vertex orig[c]. Input vertices take the input's own
    // coordinates (exact: the refined mesh's are de-normalized and differ by rounding).
    cut.V.resize(nc, 3);
    for (int c = 0; c < nc; ++c) {
      const int v = r.cut.cut.orig[c];
      cut.V.row(c) = v < n_input ? input.V.row(v) : mesh.V.row(v);
    }
    cut.F = r.cut.cut.F;
    obj_writer = std::async(std::launch::async, [&dir, &cut, &r, n_input, nc] {
      write_obj(dir + "/embedding.obj", cut, &r.uv, &r.cut.cut.F);
      std::string csv = "cut_vertex,mesh_vertex,added\n";
      csv.reserve(csv.size() + static_cast<size_t>(nc) * 18);
      for (int c = 0; c < nc; ++c) {
        const int v = r.cut.cut.orig[c];
        append_integer(csv, c);
        csv += ',';
        append_integer(csv, v);
        csv += v < n_input ? ",0\n" : ",1\n";
      }
      write_text_file_atomic(dir + "/cut_vertices.csv", csv);
    });
    written.push_back("embedding.obj");
    written.push_back("cut_vertices.csv");
  }
  EmbeddingPicture ep = embedding_picture(r, g, eo, false, oo.image_width);
  const Picture& pic = ep.picture;
  const PictureOptions& po = ep.options;
  // render.png and render_uv.png are shaded and written on another thread while the tile picture
  // is drawn, from the raster drawn during the solve (EarlyPictures) when there is one.
  const long long nf = mesh.num_faces();
  const bool render = oo.render && oo.png;
  EmbeddingRenderSetup fresh_setup;
  const EmbeddingRenderSetup* setup = nullptr;
  const SceneRaster* early_raster = nullptr;
  std::future<void> renders;  // after what it refers to: a throwing picture waits for it (~future)
  if (render && !draws_render(oo, nf)) {
    const std::string note = "not written: the mesh has " + std::to_string(nf) + " faces, above render_face_budget " +
                             std::to_string(oo.render_face_budget);
    skipped["render.png"] = note;
    skipped["render_uv.png"] = note;
  } else if (render) {
    if (!early || !early->take(mesh, r.cut, &setup, &early_raster)) {
      fresh_setup = embedding_render_setup(mesh, r.cut, g, oo);
      setup = &fresh_setup;
    }
    renders = std::async(std::launch::async, [&dir, setup, early_raster, &r, cap = po.distortion_cap] {
      if (early_raster) {
        write_embedding_renders(dir, *setup, *early_raster, r, cap);
      } else {
        write_embedding_renders(dir, *setup, rasterize_scene(setup->scene, setup->options), r, cap);
      }
    });
  }
  auto picture = [&](const std::string& stem, long long faces_drawn) {
    std::string note;
    const bool svg = oo.svg && svg_within_budget(faces_drawn, oo, &note);
    if (oo.svg && !svg) skipped[stem + ".svg"] = note;
    if (!oo.png && !svg) return;
    progress_stage(("draw " + stem).c_str());
    write_picture(pic, po, oo.png ? dir + "/" + stem + ".png" : "", svg ? dir + "/" + stem + ".svg" : "");
    if (oo.png) written.push_back(stem + ".png");
    if (svg) written.push_back(stem + ".svg");
  };
  picture("tile", r.cut.cut.F.rows());
  if (oo.tiling) {
    ep = embedding_picture(r, g, eo, true, oo.image_width);
    picture("tiling", static_cast<long long>(pic.elements.size()) * r.cut.cut.F.rows());
  }
  if (renders.valid()) {
    progress_stage("draw render");  // the wait for the render thread
    renders.get();
    written.push_back("render.png");
    written.push_back("render_uv.png");
  }
  if (obj_writer.valid()) {
    progress_stage("write obj");
    obj_writer.get();
  }
  if (oo.summary) {
    progress_stage("write summary");
    nlohmann::json j = embedding_summary_json(r, eo);
    j["outputs"] = {{"written", written}, {"skipped", skipped}};
    for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
    write_text_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
  }
  progress_end_stage();
}

void write_error_summary(const std::string& dir, const std::string& run, const std::string& message, int exit_code,
                         const nlohmann::json& extra) {
  std::error_code ec;
  fs::remove_all(dir, ec);  // a run folder in the staging area: only what this run wrote
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  const char* kind = exit_code == 3 ? "solver" : exit_code == 5 ? "internal" : "input";
  nlohmann::json j = {{"run", run}, {"status", "error"}, {"usable", false}, {"error", kind},
                      {"exit_code", exit_code}, {"message", message}, {"git_revision", git_revision()}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  write_text_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
}

}  // namespace orb
