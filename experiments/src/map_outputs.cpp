#include "orbifold/experiments/map_outputs.h"
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include "orbifold/analysis/render.h"
#include "orbifold/analysis/application_renders.h"
#include "orbifold/analysis/image.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

Eigen::VectorXd transfer_field(const TriMesh& m) {
  Eigen::VectorXd f(m.num_vertices());
  if (m.num_vertices() == 0) return f;
  const Eigen::RowVector3d lo = m.V.colwise().minCoeff();
  const double diag = (m.V.colwise().maxCoeff() - lo).norm();
  const double k = 2 * M_PI * 4 / std::max(diag, 1e-300);
  for (int v = 0; v < m.num_vertices(); ++v) {
    const Eigen::RowVector3d x = (m.V.row(v) - lo) * k;
    f(v) = std::sin(x.x()) * std::sin(x.y()) * std::sin(x.z());
  }
  return f;
}

Eigen::VectorXd pull_field(const MapDirection& d, const TriMesh& source, const Eigen::VectorXd& field) {
  Eigen::VectorXd out(static_cast<Eigen::Index>(d.image.size()));
  for (size_t v = 0; v < d.image.size(); ++v) {
    const SurfacePoint& p = d.image[v];
    double x = std::numeric_limits<double>::quiet_NaN();
    if (p.face >= 0) {
      x = 0;
      for (int k = 0; k < 3; ++k) x += p.bary(k) * field(source.F(p.face, k));
    }
    out(static_cast<Eigen::Index>(v)) = x;
  }
  return out;
}

namespace {

std::string locations_text(const MapDirection& d) {
  std::string s;
  s.reserve(d.image.size() * 64);
  char line[160];
  for (const SurfacePoint& p : d.image) {
    if (p.face < 0) {
      s += "-1 0 0 0\n";
      continue;
    }
    std::snprintf(line, sizeof line, "%d %.17g %.17g %.17g\n", p.face, p.bary(0), p.bary(1), p.bary(2));
    s += line;
  }
  return s;
}

std::string moved_obj(const SurfaceMapResult& r) {
  const TriMesh& A = r.a.mesh;
  std::string s = "# orbifold map: the vertices of A at their images on B (faces of A)\n";
  char line[160];
  for (int v = 0; v < A.num_vertices(); ++v) {
    const bool ok = r.a_to_b.image[static_cast<size_t>(v)].face >= 0;
    const Eigen::RowVector3d x = ok ? Eigen::RowVector3d(r.a_to_b.positions.row(v)) : Eigen::RowVector3d(A.V.row(v));
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", x.x(), x.y(), x.z());
    s += line;
  }
  for (int f = 0; f < A.num_faces(); ++f) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", A.F(f, 0) + 1, A.F(f, 1) + 1, A.F(f, 2) + 1);
    s += line;
  }
  return s;
}

/// One embedding drawn in the plane, faces coloured by a vertex field of the mesh as read.
void field_picture(const MappedSurface& s, const Eigen::VectorXd& field, const std::string& title, int width,
                   const std::string& png) {
  const EmbedResult& e = s.embedding;
  Picture pic;
  pic.uv = &e.uv;
  pic.F = &e.uv_faces;
  pic.face_value.resize(e.uv_faces.rows());
  for (int f = 0; f < e.uv_faces.rows(); ++f) {
    const int p = s.parent_face[static_cast<size_t>(f)];
    double v = 0;
    for (int k = 0; k < 3; ++k) v += field(s.mesh.F(p, k)) / 3;
    pic.face_value(f) = 2.0 + v;  // [-1, 1] onto the colour scale [1, 3]
  }
  for (const auto& tv : e.tile.vertices) pic.tile.push_back(tv.pos);
  PictureOptions po;
  po.width = width;
  po.title = title;
  po.distortion_cap = 3.0;
  po.value_label = "field (1 + (value + 1))";
  po.draw_edges = false;
  write_picture(pic, po, png, "");
}

}  // namespace

void write_map_outputs(const std::string& dir, const SurfaceMapResult& r, const OutputOptions& oo,
                       const nlohmann::json& extra) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  write_text_file_atomic(dir + "/a_to_b.txt", locations_text(r.a_to_b));
  write_text_file_atomic(dir + "/b_to_a.txt", locations_text(r.b_to_a));
  write_text_file_atomic(dir + "/a_to_b.obj", moved_obj(r));
  nlohmann::json written = {"a_to_b.txt", "b_to_a.txt", "a_to_b.obj", "summary.json"};
  nlohmann::json skipped = nlohmann::json::object();
  if (oo.png) {
    const Eigen::VectorXd fa = transfer_field(r.a.mesh);
    const Eigen::VectorXd fb = pull_field(r.b_to_a, r.a.mesh, fa);
    const long long nf = std::max(r.a.mesh.num_faces(), r.b.mesh.num_faces());
    if (!oo.render || nf > oo.render_face_budget) {
      skipped["transfer.png"] = !oo.render ? "render output is off"
                                           : "not written: a mesh has " + std::to_string(nf) +
                                                 " faces, above render_face_budget " + std::to_string(oo.render_face_budget);
    } else {
      const int w = std::max(200, oo.image_width / 2);
      write_png(render_transfer(r, fa, fb, application_view(oo, nf, w)), dir + "/transfer.png");
      written.push_back("transfer.png");
    }
    const std::string pa = dir + "/.transfer_a.png", pb = dir + "/.transfer_b.png";
    const int w = std::max(200, oo.image_width / 2);
    field_picture(r.a, fa, "A: field sin(kx) sin(ky) sin(kz) in A's embedding", w, pa);
    field_picture(r.b, fb, "B: A's field carried by the map, in B's embedding", w, pb);
    write_png(side_by_side(read_png(pa), read_png(pb)), dir + "/transfer_plane.png");
    fs::remove(pa, ec);
    fs::remove(pb, ec);
    written.push_back("transfer_plane.png");
  } else {
    skipped["transfer.png"] = "png output is off";
    skipped["transfer_plane.png"] = "png output is off";
  }
  nlohmann::json j = r.to_json();
  j["git_revision"] = git_revision();
  j["outputs"] = {{"written", written}, {"skipped", skipped},
                  {"transfer_png", "a field on A (left) and the same field carried to B by the map (right), in 3D, marks as spheres"},
                  {"transfer_plane_png", "the same two fields, each drawn in its embedding"}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  write_text_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
}

}  // namespace orb
