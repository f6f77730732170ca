#include "orbifold/experiments/measure_outputs.h"
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include "orbifold/analysis/face_ply.h"
#include "orbifold/analysis/histogram.h"
#include "orbifold/analysis/histogram_plot.h"
#include "orbifold/analysis/render.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/map_status.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

LayoutMeasurement measure_uv_layout(const TriMesh* mesh, const UvObj& layout) {
  if (!mesh) return measure_layout(layout.V, layout.F, layout.uv, layout.Fuv);
  if (mesh->F.rows() != layout.Fuv.rows())
    throw InputError("face count mismatch: the mesh has " + std::to_string(mesh->F.rows()) + " faces, " +
                     layout.source + " has " + std::to_string(layout.Fuv.rows()));
  if (mesh->V.rows() > 0 && mesh->V.allFinite()) {
    const double diag = (mesh->V.colwise().maxCoeff() - mesh->V.colwise().minCoeff()).norm();
    const double tol = 1e-6 * diag;
    for (int f = 0; f < mesh->F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = layout.F(f, k), b = mesh->F(f, k);
        if (b < 0 || b >= mesh->V.rows()) continue;  // measure_layout names it
        const double d = (layout.V.row(a) - mesh->V.row(b)).norm();
        if (!(d <= tol))
          throw InputError(layout.source + ": face " + std::to_string(f) + " corner " + std::to_string(k) +
                           " is at distance " + std::to_string(d) + " from the mesh's vertex " + std::to_string(b) +
                           " (tolerance " + std::to_string(tol) +
                           "): the layout's faces are in another order or it is another mesh");
      }
  }
  return measure_layout(mesh->V, mesh->F, layout.uv, layout.Fuv);
}

std::string measure_status(const LayoutMeasurement& m) {
  return to_string(m.flipped_faces > 0     ? MapStatus::FlippedFaces
                   : m.collapsed_faces > 0 ? MapStatus::CollapsedFaces
                                           : MapStatus::Ok);
}

namespace {

std::string histogram_csv(const LayoutMeasurement& m) {
  constexpr int kBins = 40;
  const double hi = std::max(m.conformal.max, 1.0) * (1 + 1e-12) + 1e-12;  // the max falls in the last bin
  const Histogram faces = histogram(m.faces.of("conformal"), kBins, 1.0, hi);
  const Histogram area = histogram(m.faces.of("conformal"), kBins, 1.0, hi, m.faces.area3d);
  double total = 0;
  for (double a : area.counts) total += a;
  std::string s = "k_lo,k_hi,faces,area_fraction\n";
  for (int b = 0; b < kBins; ++b) {
    char line[128];
    std::snprintf(line, sizeof line, "%.17g,%.17g,%.0f,%.17g\n", 1.0 + faces.bin_width() * b,
                  1.0 + faces.bin_width() * (b + 1), faces.counts[b], total > 0 ? area.counts[b] / total : 0.0);
    s += line;
  }
  return s;
}

}  // namespace

void write_measure_outputs(const std::string& dir, const LayoutMeasurement& m, const UvObj& layout,
                           const nlohmann::json& extra) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  write_text_file_atomic(dir + "/faces.csv", m.faces_csv());
  write_text_file_atomic(dir + "/conformal_histogram.csv", histogram_csv(m));
  Picture pic;
  pic.uv = &layout.uv;
  pic.F = &layout.Fuv;
  pic.face_value = m.faces.of("conformal");
  PictureOptions po;
  po.title = "conformal distortion, area-weighted mean " + std::to_string(m.conformal.weighted_mean).substr(0, 6);
  write_picture(pic, po, dir + "/layout.png", "");
  {
    constexpr int kBins = 40;
    const double hi = std::max(m.conformal.max, 1.0) * (1 + 1e-12) + 1e-12;
    HistogramPlotOptions ho;
    ho.title = po.title;
    write_histogram_png({{"", histogram(m.faces.of("conformal"), kBins, 1.0, hi)}}, ho, dir + "/conformal_histogram.png");
  }
  write_text_file_atomic(dir + "/faces.ply", face_measures_ply(layout.V, layout.F, m.faces));
  nlohmann::json j;
  j["status"] = measure_status(m);
  j["faces"] = m.faces.of("conformal").size();
  j["uv_vertices"] = layout.uv.rows();
  j["flipped_faces"] = m.flipped_faces;
  j["collapsed_faces"] = m.collapsed_faces;
  j["distortion"] = m.distortion_json();
  j["measures"] = measures_to_json(m.faces);
  j["git_revision"] = git_revision();
  j["outputs"] = {{"written", {"faces.csv", "faces.ply", "conformal_histogram.csv", "conformal_histogram.png", "layout.png",
                               "summary.json"}}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  write_text_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
}

}  // namespace orb
