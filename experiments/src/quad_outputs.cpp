#include "orbifold/experiments/quad_outputs.h"
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <cmath>
#include "orbifold/analysis/point_location.h"
#include "orbifold/analysis/uv_plane_picture.h"
#include "orbifold/analysis/application_renders.h"
#include "orbifold/analysis/image.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/version.h"

namespace orb {

std::string quad_status(const QuadMeshResult& q, int input_euler, std::string* why) {
  std::string w;
  const auto add = [&](const std::string& s) { w += (w.empty() ? "" : "; ") + s; };
  if (q.unlocated) add(std::to_string(q.unlocated) + " grid points not located");
  if (q.boundary_edges) add(std::to_string(q.boundary_edges) + " edges with one quad");
  if (q.nonmanifold_edges) add(std::to_string(q.nonmanifold_edges) + " edges with more than two quads");
  if (q.euler_characteristic != input_euler)
    add("Euler characteristic " + std::to_string(q.euler_characteristic) + ", the input's is " + std::to_string(input_euler));
  if (q.irregular_vertices) add(std::to_string(q.irregular_vertices) + " vertices of valence != 4 away from the marks");
  if (q.inverted_quads) add(std::to_string(q.inverted_quads) + " inverted quads");
  if (why) *why = w;
  return w.empty() ? "ok" : "not-a-quad-mesh";
}

int quad_plane_width(const OutputOptions& oo) { return std::min(1000, oo.image_width); }

void write_quad_outputs(const std::string& dir, const MappedSurface& s, const QuadMeshResult& q,
                        const QuadMeshOptions& o, const OutputOptions& oo, const nlohmann::json& extra) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  std::string obj = "# orbifold quads: integer iso-lines of the embedding, resolution " + std::to_string(o.resolution) + "\n";
  char line[200];
  for (int v = 0; v < q.V.rows(); ++v) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", q.V(v, 0), q.V(v, 1), q.V(v, 2));
    obj += line;
  }
  for (const auto& f : q.quads) {
    std::snprintf(line, sizeof line, "f %d %d %d %d\n", f[0] + 1, f[1] + 1, f[2] + 1, f[3] + 1);
    obj += line;
  }
  write_text_file_atomic(dir + "/quads.obj", obj);
  nlohmann::json written = {"quads.obj", "summary.json"};
  nlohmann::json skipped = nlohmann::json::object();
  const long long nf = 2 * static_cast<long long>(q.quads.size());
  if (!oo.png || !oo.render || nf > oo.render_face_budget || q.quads.empty()) {
    skipped["quads.png"] = !oo.png ? "png output is off"
                           : !oo.render ? "render output is off"
                           : q.quads.empty() ? "no quads"
                                             : "not written: " + std::to_string(nf) + " triangles, above render_face_budget " +
                                                   std::to_string(oo.render_face_budget);
  } else {
    write_png(render_quads(q, s, application_view(oo, nf, oo.image_width)), dir + "/quads.png");
    written.push_back("quads.png");
  }
  if (oo.png) {
    write_png(quad_plane_picture(s.embedding, o.resolution, quad_plane_width(oo)), dir + "/quads_plane.png");
    written.push_back("quads_plane.png");
  } else {
    skipped["quads_plane.png"] = "png output is off";
  }
  const int chi = s.mesh.num_vertices() - EdgeTopology(s.mesh).num_edges() + s.mesh.num_faces();
  std::string why;
  nlohmann::json j;
  j["status"] = quad_status(q, chi, &why);
  j["message"] = why;
  j["resolution"] = o.resolution;
  j["input_euler_characteristic"] = chi;
  j["quads"] = q.to_json();
  j["embedding"] = s.embedding.to_json();
  j["git_revision"] = git_revision();
  j["outputs"] = {{"written", written}, {"skipped", skipped},
                  {"quads_png", "the quad mesh in 3D, its edges as tubes, the marks as spheres"},
                  {"quads_plane_png", "the embedding in the plane with the quad cells as a checkerboard"}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  write_text_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
}

}  // namespace orb
