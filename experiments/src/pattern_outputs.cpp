#include "orbifold/experiments/pattern_outputs.h"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include "orbifold/analysis/application_renders.h"
#include "orbifold/analysis/point_location.h"
#include "orbifold/analysis/uv_plane_picture.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/version.h"

namespace fs = std::filesystem;

namespace orb {

nlohmann::json PatternInvariance::to_json() const {
  return {{"samples", samples}, {"side_maps", side_maps}, {"pattern_max_difference", pattern_max},
          {"texture_max_difference", texture_max}, {"texture_mean_difference", texture_mean},
          {"what", "colour difference (0..1 per channel) between x and g(x), g every side map of the tile, x spread over the tile"}};
}

namespace {
double difference(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
}
}  // namespace

PatternInvariance check_pattern_invariance(const SymmetricPattern& p, const Image& texture, const Tile& tile,
                                           int samples) {
  PatternInvariance out;
  out.side_maps = static_cast<int>(tile.sides.size());
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> U(0, 1);
  const int n = static_cast<int>(tile.vertices.size());
  double sum = 0;
  int count = 0;
  for (int s = 0; s < samples && n >= 3; ++s) {
    // A point of the fan triangle (v0, v_k, v_k+1), uniformly.
    const int k = 1 + static_cast<int>(U(rng) * (n - 2)) % (n - 2);
    double a = U(rng), b = U(rng);
    if (a + b > 1) {
      a = 1 - a;
      b = 1 - b;
    }
    const Eigen::Vector2d x = tile.vertices[0].pos + a * (tile.vertices[k].pos - tile.vertices[0].pos) +
                              b * (tile.vertices[k + 1].pos - tile.vertices[0].pos);
    for (const TileSide& side : tile.sides) {
      const Eigen::Vector2d y = side.g(x);
      out.pattern_max = std::max(out.pattern_max, difference(p.colour(x), p.colour(y)));
      const double d = difference(sample_repeating(texture, p.texture_coordinates(x)),
                                  sample_repeating(texture, p.texture_coordinates(y)));
      out.texture_max = std::max(out.texture_max, d);
      sum += d;
      ++count;
    }
    ++out.samples;
  }
  out.texture_mean = count ? sum / count : 0;
  return out;
}

namespace {

std::string pattern_obj(const TriMesh& mesh, const EmbedResult& r, const SymmetricPattern& p) {
  std::string s = "# orbifold pattern: the cut mesh, vt = texture coordinates (one lattice cell = the unit square)\n";
  s += "mtllib pattern.mtl\nusemtl pattern\n";
  char line[200];
  const std::vector<int>& orig = r.cut.cut.orig;
  for (size_t c = 0; c < orig.size(); ++c) {
    const Eigen::RowVector3d x = mesh.V.row(orig[c]);
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", x.x(), x.y(), x.z());
    s += line;
  }
  for (int c = 0; c < r.uv.rows(); ++c) {
    const Eigen::Vector2d t = p.texture_coordinates(r.uv.row(c).transpose());
    std::snprintf(line, sizeof line, "vt %.17g %.17g\n", t.x(), t.y());
    s += line;
  }
  for (int f = 0; f < r.uv_faces.rows(); ++f) {
    const int a = r.uv_faces(f, 0) + 1, b = r.uv_faces(f, 1) + 1, c = r.uv_faces(f, 2) + 1;
    std::snprintf(line, sizeof line, "f %d/%d %d/%d %d/%d\n", a, a, b, b, c, c);
    s += line;
  }
  return s;
}

}  // namespace

void write_pattern_outputs(const std::string& dir, const TriMesh& mesh, const EmbedResult& r,
                           const SymmetricPattern& p, const PatternOptions& po, int texture_size,
                           const OutputOptions& oo, const nlohmann::json& extra) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IOError(dir + ": cannot create folder (" + ec.message() + ")");
  const Image tex = p.texture(texture_size, texture_size);
  write_png(tex, dir + "/texture.png");
  write_text_file_atomic(dir + "/pattern.mtl", "newmtl pattern\nKa 1 1 1\nKd 1 1 1\nmap_Kd texture.png\n");
  write_text_file_atomic(dir + "/pattern.obj", pattern_obj(mesh, r, p));
  nlohmann::json written = {"pattern.obj", "pattern.mtl", "texture.png", "summary.json"};
  nlohmann::json skipped = nlohmann::json::object();
  const long long nf = mesh.num_faces();
  if (!oo.png || !oo.render || nf > oo.render_face_budget) {
    skipped["render.png"] = !oo.png ? "png output is off"
                            : !oo.render ? "render output is off"
                                         : "not written: the mesh has " + std::to_string(nf) +
                                               " faces, above render_face_budget " + std::to_string(oo.render_face_budget);
  } else {
    write_png(render_pattern(mesh, r, p, tex, application_view(oo, nf, oo.image_width)), dir + "/render.png");
    written.push_back("render.png");
  }
  if (oo.png) {
    write_png(pattern_plane_picture(r, p, oo.image_width), dir + "/pattern_plane.png");
    written.push_back("pattern_plane.png");
  } else {
    skipped["pattern_plane.png"] = "png output is off";
  }
  const PatternInvariance inv = check_pattern_invariance(p, tex, r.tile);
  const GroupFrame& fr = p.frame();
  nlohmann::json j;
  j["status"] = to_string(r.status);
  j["usable"] = r.usable();
  j["message"] = r.message;
  j["pattern"] = {{"kind", to_string(po.kind)}, {"scale", po.scale}, {"image", po.image},
                  {"texture_size", texture_size},
                  {"lattice", {{fr.lattice(0, 0), fr.lattice(1, 0)}, {fr.lattice(0, 1), fr.lattice(1, 1)}}},
                  {"origin", {fr.origin.x(), fr.origin.y()}},
                  {"point_group_order", fr.cosets.size()}};
  j["invariance"] = inv.to_json();
  j["embedding"] = r.to_json();
  j["git_revision"] = git_revision();
  j["outputs"] = {{"written", written}, {"skipped", skipped},
                  {"render_png", "the mesh in 3D textured with the pattern (texture.png through pattern.obj's texture coordinates), marks as spheres"},
                  {"pattern_plane_png", "the embedding in the plane coloured by the pattern (the surface's texture, unfolded)"}};
  for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
  write_text_file_atomic(dir + "/summary.json", j.dump(2) + "\n");
}

}  // namespace orb
