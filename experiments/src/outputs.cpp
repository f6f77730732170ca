#include "orbifold/experiments/outputs.h"
#include <filesystem>
#include <system_error>
#include <unistd.h>
#include "orbifold/analysis/render.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/groups/verify.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

bool OutputOptions::valid(std::string* why) const {
  if (image_width < 16 || image_width > 20000) {
    if (why) *why = "image_width must be in [16, 20000]";
    return false;
  }
  return true;
}

nlohmann::json result_to_json(const EmbedResult& r, const WallpaperGroup&, const EmbedOptions&) {
  return r.to_json();  // the group and the options are recorded in the result
}

void write_embedding_outputs(const std::string& dir, const TriMesh& input, const WallpaperGroup& g,
                             const EmbedResult& r, const EmbedOptions& eo, const OutputOptions& oo,
                             const nlohmann::json& extra) {
  const TriMesh& mesh = r.mesh(input);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  // Cut mesh: vertices are the original 3D positions of the cut copies; vt per cut vertex.
  TriMesh cut;
  cut.V.resize(r.cut.cut.num_vertices(), 3);
  for (int c = 0; c < r.cut.cut.num_vertices(); ++c) cut.V.row(c) = mesh.V.row(r.cut.cut.orig[c]);
  cut.F = r.cut.cut.F;
  if (oo.obj) write_obj(dir + "/embedding.obj", cut, &r.uv, &r.cut.cut.F);
  Picture pic;
  pic.uv = &r.uv;
  pic.F = &r.cut.cut.F;
  pic.face_value = r.distortion;
  for (const auto& v : r.tile.vertices) pic.tile.push_back(v.pos);
  for (const auto& [name, v] : r.cut.role_vertex) {
    const Role& role = g.role(name);
    if (role.kind != RoleKind::Cone && role.kind != RoleKind::Corner) continue;
    for (int c = 0; c < r.cut.cut.num_vertices(); ++c)
      if (r.cut.cut.orig[c] == v) pic.marks.push_back({Eigen::Vector2d(r.uv.row(c)), name});
  }
  PictureOptions po;
  po.width = oo.image_width;
  po.title = g.conway + " (" + g.iuc + "), " + to_string(eo.weights) + " weights, mean distortion " +
             std::to_string(r.distortion_mean).substr(0, 6);
  if (oo.png || oo.svg) write_picture(pic, po, oo.png ? dir + "/tile.png" : "", oo.svg ? dir + "/tile.svg" : "");
  if (oo.tiling) {
    double diam = 0;
    for (const auto& a : r.tile.vertices)
      for (const auto& b : r.tile.vertices) diam = std::max(diam, (a.pos - b.pos).norm());
    pic.elements = group_elements_near(r.tile, 1.25 * diam);
    pic.marks.clear();
    po.title = g.conway + " tiling (" + std::to_string(pic.elements.size()) + " images of the embedding)";
    // A vector file of every copy of every face grows large fast; keep SVG to modest sizes.
    const bool svg = oo.svg && static_cast<double>(pic.elements.size()) * r.cut.cut.F.rows() <= 1.0e6;
    write_picture(pic, po, oo.png ? dir + "/tiling.png" : "", svg ? dir + "/tiling.svg" : "");
  }
  if (oo.summary) {
    nlohmann::json j = result_to_json(r, g, eo);
    j["git_revision"] = git_revision();
    for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
    write_text_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
  }
}

StagedDir::StagedDir(const std::string& final_dir) : final_(final_dir) {
  fs::path f(final_dir);
  if (f.filename().empty()) f = f.parent_path();
  final_ = f.string();
  tmp_ = final_ + ".partial-" + std::to_string(::getpid());
  std::error_code ec;
  fs::remove_all(tmp_, ec);
  fs::create_directories(tmp_, ec);
  if (ec) throw IOError(final_ + ": cannot create output folder (" + ec.message() + ")");
}

StagedDir::~StagedDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
}

void StagedDir::commit() {
  std::error_code ec;
  const std::string old = final_ + ".old-" + std::to_string(::getpid());
  if (fs::exists(final_)) {
    fs::rename(final_, old, ec);
    if (ec) throw IOError(final_ + ": cannot replace existing folder (" + ec.message() + ")");
  }
  fs::rename(tmp_, final_, ec);
  if (ec) throw IOError(final_ + ": cannot move results into place (" + ec.message() + ")");
  fs::remove_all(old, ec);
  committed_ = true;
}

}  // namespace orb
