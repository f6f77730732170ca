#include "cli_common.h"
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <unistd.h>
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/analysis/render3d.h"

namespace orb::cli {

CLI::Option* add_quiet_flag(CLI::App* command, bool& quiet) {
  return command->add_flag("--quiet,-q", quiet, "no progress lines on stderr (a command running over 2 s prints its stages)");
}

ProgressOptions progress_options(bool quiet) {
  ProgressOptions o;
  o.quiet = quiet;
  o.terminal = isatty(fileno(stderr)) != 0;
  // ORB_PROGRESS_DELAY=seconds: print from that point on (0: always; used by the CLI tests).
  if (const char* d = std::getenv("ORB_PROGRESS_DELAY")) {
    char* end = nullptr;
    const double v = std::strtod(d, &end);
    if (end != d && *end == '\0' && v >= 0 && v < 1e9) o.delay_s = v;
  }
  return o;
}

std::vector<int> parse_marks(const std::string& s) {
  std::vector<int> out;
  if (s.empty() || s == "auto") return out;
  std::stringstream ss(s);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    size_t pos = 0;
    int v = 0;
    try {
      v = std::stoi(tok, &pos);
    } catch (...) {
      throw InputError("--cones: '" + tok + "' is not a vertex id (expected e.g. 12,40,77)");
    }
    if (pos != tok.size()) throw InputError("--cones: '" + tok + "' is not a vertex id (expected e.g. 12,40,77)");
    out.push_back(v);
  }
  return out;
}

PolyMesh repaired(const PolyMesh& p, bool keep_largest, RepairLog* log) {
  RepairOptions ro;
  ro.largest_component = keep_largest;
  PolyMesh out = repair(p, ro, log);
  if (log->actions.empty()) std::fprintf(stderr, "orbifold: repair: nothing to repair\n");
  for (const auto& line : log->actions) std::fprintf(stderr, "orbifold: repair: %s\n", line.c_str());
  return out;
}

std::vector<int> marks_after_repair(const std::vector<int>& marks, const RepairLog& log) {
  std::vector<int> out;
  std::string moved;
  const int nv = static_cast<int>(log.vertex_map.size());
  for (size_t i = 0; i < marks.size(); ++i) {
    const int m = marks[i];
    if (m < 0 || m >= nv)
      throw InputError("marked vertex " + std::to_string(m) + " (position " + std::to_string(i + 1) +
                       ") is out of range: the file has " + std::to_string(nv) + " vertices (ids are 0-based)");
    const int r = log.vertex_map[static_cast<size_t>(m)];
    if (r < 0)
      throw InputError("marked vertex " + std::to_string(m) + " (position " + std::to_string(i + 1) +
                       ") was removed by --repair (unreferenced, or not in the largest component)");
    if (r != m) moved += (moved.empty() ? "" : ", ") + std::to_string(m) + " -> " + std::to_string(r);
    out.push_back(r);
  }
  if (!moved.empty()) std::fprintf(stderr, "orbifold: repair: marked vertices renumbered: %s\n", moved.c_str());
  return out;
}

std::string problems_line(const std::string& path, const MeshReport& r, bool repaired_already) {
  std::string msg = path + ": ";
  const auto p = r.problems();
  for (size_t i = 0; i < p.size(); ++i) msg += (i ? "; " : "") + p[i];
  const bool fixable = r.non_triangle_faces > 0 || r.unreferenced_vertices > 0 || (r.orientable && !r.oriented) ||
                       r.duplicate_vertices > 0 || r.components > 1;
  if (!repaired_already && fixable)
    msg += std::string(" (try --repair") + (r.components > 1 ? " --keep-largest-component" : "") + ")";
  return msg;
}

TriMesh read_clean_mesh(const std::string& path) {
  const PolyMesh p = read_poly_mesh(path);
  const MeshReport rep = make_report(p);
  if (!rep.clean()) throw MeshError(problems_line(path, rep, false));
  return to_trimesh(p);
}

std::vector<int> marks_or_suggested(const std::string& cones, const TriMesh& m, const WallpaperGroup& g) {
  std::vector<int> marks = parse_marks(cones);
  if (marks.empty() && !g.marks().empty()) {
    check_topology(m, g);
    marks = suggest_marks(m, g);
  }
  return marks;
}

void PictureFlags::add_to(CLI::App* c, const std::string& pictures, const std::string& sized) {
  c->add_flag("--no-png", no_png, "no " + pictures);
  c->add_option("--width", width, sized + " width in pixels");
  c->add_option("--render-up", render_up, "the mesh's up axis in " + sized + ": y, z, x, -y, -z, -x");
}

OutputOptions PictureFlags::outputs() const {
  OutputOptions o;
  o.png = !no_png;
  o.image_width = width;
  o.render_up = up_axis_from_string(render_up);
  std::string why;
  if (!o.valid(&why)) throw InputError("--width: " + why + ", found " + std::to_string(width));
  return o;
}

void commit_with_notice(OutputFolder& folder) {
  if (!folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
  folder.commit();
}

}  // namespace orb::cli
