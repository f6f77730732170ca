#include "orbifold/experiments/outputs.h"
#include <filesystem>
#include <system_error>
#include "orbifold/analysis/render.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/groups/mark_label.h"
#include "orbifold/groups/verify.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

namespace {
nlohmann::json mat2(const Eigen::Matrix2d& m) { return {{m(0, 0), m(0, 1)}, {m(1, 0), m(1, 1)}}; }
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
                             const nlohmann::json& extra) {
  const TriMesh& mesh = r.mesh(input);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  nlohmann::json written = nlohmann::json::array(), skipped = nlohmann::json::object();
  const int n_input = input.num_vertices();
  const int nc = r.cut.cut.num_vertices();
  if (oo.obj) {
    // Cut mesh: vertex c is a copy of mesh vertex orig[c]. Input vertices take the input's own
    // coordinates (exact: the refined mesh's are de-normalized and differ by rounding).
    TriMesh cut;
    cut.V.resize(nc, 3);
    for (int c = 0; c < nc; ++c) {
      const int v = r.cut.cut.orig[c];
      cut.V.row(c) = v < n_input ? input.V.row(v) : mesh.V.row(v);
    }
    cut.F = r.cut.cut.F;
    write_obj(dir + "/embedding.obj", cut, &r.uv, &r.cut.cut.F);
    std::string csv = "cut_vertex,mesh_vertex,added\n";
    csv.reserve(csv.size() + static_cast<size_t>(nc) * 16);
    for (int c = 0; c < nc; ++c) {
      const int v = r.cut.cut.orig[c];
      csv += std::to_string(c) + ',' + std::to_string(v) + (v < n_input ? ",0\n" : ",1\n");
    }
    write_text_file_atomic(dir + "/cut_vertices.csv", csv);
    written.push_back("embedding.obj");
    written.push_back("cut_vertices.csv");
  }
  Picture pic;
  pic.uv = &r.uv;
  pic.F = &r.cut.cut.F;
  pic.face_value = r.distortion;
  for (const auto& v : r.tile.vertices) pic.tile.push_back(v.pos);
  for (const auto& [name, v] : r.cut.role_vertex) {
    const Role& role = g.role(name);
    if (role.kind != RoleKind::Cone && role.kind != RoleKind::Corner) continue;
    for (int c = 0; c < nc; ++c)
      if (r.cut.cut.orig[c] == v) pic.marks.push_back({Eigen::Vector2d(r.uv.row(c)), mark_label(role)});
  }
  PictureOptions po;
  po.width = oo.image_width;
  po.title = g.conway + " (" + g.iuc + "), " + to_string(eo.weights) + " weights, mean distortion " +
             std::to_string(r.distortion_mean).substr(0, 6);
  auto picture = [&](const std::string& stem, long long faces_drawn) {
    std::string note;
    const bool svg = oo.svg && svg_within_budget(faces_drawn, oo, &note);
    if (oo.svg && !svg) skipped[stem + ".svg"] = note;
    if (!oo.png && !svg) return;
    write_picture(pic, po, oo.png ? dir + "/" + stem + ".png" : "", svg ? dir + "/" + stem + ".svg" : "");
    if (oo.png) written.push_back(stem + ".png");
    if (svg) written.push_back(stem + ".svg");
  };
  picture("tile", r.cut.cut.F.rows());
  if (oo.tiling) {
    double diam = 0;
    for (const auto& a : r.tile.vertices)
      for (const auto& b : r.tile.vertices) diam = std::max(diam, (a.pos - b.pos).norm());
    pic.elements = group_elements_near(r.tile, 1.25 * diam);
    pic.marks.clear();
    po.title = g.conway + " tiling (" + std::to_string(pic.elements.size()) + " images of the embedding)";
    picture("tiling", static_cast<long long>(pic.elements.size()) * r.cut.cut.F.rows());
  }
  if (oo.summary) {
    nlohmann::json j = embedding_summary_json(r, eo);
    j["outputs"] = {{"written", written}, {"skipped", skipped}};
    for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
    write_text_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
  }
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
