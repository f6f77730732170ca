#include "orbifold/experiments/study_outputs.h"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include "json_checks.h"
#include "orbifold/analysis/face_ply.h"
#include "orbifold/analysis/histogram_plot.h"
#include "orbifold/analysis/render.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace orb {

bool HistogramSettings::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (bins < 1 || bins > 10000) return fail("histogram.bins must be in [1, 10000], found " + std::to_string(bins));
  if (!(k_max == 0 || (k_max > 1 && std::isfinite(k_max))))
    return fail("histogram.k_max must be 0 (from the data) or a finite number > 1");
  return true;
}

HistogramSettings parse_histogram_settings(const json& j, const std::string& path) {
  using namespace detail;
  HistogramSettings h;
  expect_object(j, path);
  only_keys(j, path, {"bins", "k_max", "log_counts"});
  if (j.contains("bins")) {
    if (!j["bins"].is_number_integer()) throw ConfigError(key_path(path, "bins") + ": expected an integer, found " + j["bins"].dump());
    h.bins = j["bins"].get<int>();
  }
  if (j.contains("k_max")) {
    if (!j["k_max"].is_number()) throw ConfigError(key_path(path, "k_max") + ": expected a number, found " + j["k_max"].dump());
    h.k_max = j["k_max"].get<double>();
  }
  read_bool(j, path, "log_counts", h.log_counts);
  std::string why;
  if (!h.valid(&why)) throw ConfigError(why);
  return h;
}

json to_json(const HistogramSettings& h) { return {{"bins", h.bins}, {"k_max", h.k_max}, {"log_counts", h.log_counts}}; }

double histogram_k_max(const HistogramSettings& h, const std::vector<const MapStatistics*>& maps) {
  if (h.k_max > 0) return h.k_max;
  double k = 1.0;
  for (const MapStatistics* m : maps)
    if (m && std::isfinite(m->K.p99)) k = std::max(k, m->K.p99);
  return std::max(1.05, 1.05 * k);
}

Histogram conformal_histogram(const MapStatistics& s, int bins, double k_max) {
  return histogram(s.faces.of("conformal"), bins, 1.0, k_max);
}

void write_study_outputs(const std::string& dir, const TriMesh& cut_mesh, const ParameterizationResult& r,
                       const MapStatistics& s, const StudyPicture& mp, const Histogram& hist, bool log_counts,
                       const OutputOptions& oo, json record, const json& extra) {
  if (r.uv.rows() != cut_mesh.V.rows())
    throw InputError("map outputs: " + std::to_string(r.uv.rows()) + " UVs for a cut mesh of " +
                     std::to_string(cut_mesh.V.rows()) + " vertices");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  json written = json::array();
  if (oo.obj) {
    TriMesh m;
    m.V = cut_mesh.V;
    m.F = r.uv_faces;
    write_obj(dir + "/embedding.obj", m, &r.uv, &r.uv_faces);
    written.push_back("embedding.obj");
  }
  if (oo.png) {
    Picture pic;
    pic.uv = &r.uv;
    pic.F = &r.uv_faces;
    pic.face_value = s.faces.of("conformal");
    pic.tile = mp.outline;
    pic.marks = mp.marks;
    PictureOptions po;
    po.width = oo.image_width;
    po.title = mp.title;
    write_picture(pic, po, dir + "/tile.png", "");
    HistogramPlotOptions ho;
    ho.log_counts = log_counts;
    ho.title = mp.title;
    write_histogram_png({{"", hist}}, ho, dir + "/conformal_histogram.png");
    written.push_back("tile.png");
    written.push_back("conformal_histogram.png");
    // The mesh in 3D coloured by K on the tile picture's scale (the paper's distortion figures).
    if (oo.render && r.uv_faces.rows() <= oo.render_face_budget) {
      Scene3d sc;
      sc.V = &cut_mesh.V;
      sc.F = &r.uv_faces;
      sc.face_value = pic.face_value;
      Render3dOptions ro = application_view(oo, r.uv_faces.rows(), oo.image_width).render;
      ro.value_hi = po.distortion_cap;
      write_png(render_scene(sc, ro), dir + "/render.png");
      written.push_back("render.png");
    }
  }
  write_text_file_atomic(dir + "/conformal_histogram.csv", histogram_csv({{"faces", hist}}));
  write_text_file_atomic(dir + "/faces.ply", face_measures_ply(cut_mesh.V, r.uv_faces, s.faces, &r.uv));
  written.push_back("conformal_histogram.csv");
  written.push_back("faces.ply");
  record["statistics"] = s.to_json();
  record["git_revision"] = git_revision();
  for (auto it = extra.begin(); it != extra.end(); ++it) record[it.key()] = it.value();
  written.push_back("summary.json");
  record["outputs"] = {{"written", written}};
  write_text_file_atomic(dir + "/summary.json", record.dump(2) + "\n");
}

}  // namespace orb
