// orbifold_marks_bench: `--cones auto` (suggest_marks, seeded at the vertex farthest from the
// mean) against the same sampling seeded at vertex 0 (seed_vertex0, the rule before 2026-12-16,
// one more shortest-path tree) and against the plain farthest-point sampling before that (a full
// shortest-path tree per cone, plus the edge topology), on noisy icospheres and given meshes, in
// the same run: wall and CPU seconds (median of --reps), the ratios, and whether seed_vertex0
// chose the plain sampling's cones. --embed also embeds with both seeds' cones (cotan, default
// options) and prints the distortion of each. Usage: orbifold_marks_bench
// [--sizes 164000,655362] [--group 442] [--reps 3] [--mesh FILE]... [--embed]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>
#include <sys/resource.h>

#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/cut.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/groups/group.h"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// The earlier suggest_marks for closed meshes (cones only): a full tree from vertex 0, then per
/// cone the farthest vertex and a full tree from it.
std::vector<int> full_tree_cones(const orb::TriMesh& m, int cones) {
  orb::EdgeTopology t(m);
  std::vector<double> dmin = orb::shortest_path_tree(m, t, {0}).dist;
  std::vector<int> out;
  for (int j = 0; j < cones; ++j) {
    int best = -1;
    double bestv = -1;
    for (int v = 0; v < m.num_vertices(); ++v)
      if (dmin[v] > bestv && std::isfinite(dmin[v])) {
        bestv = dmin[v];
        best = v;
      }
    out.push_back(best);
    const auto d = orb::shortest_path_tree(m, t, {best}).dist;
    for (int v = 0; v < m.num_vertices(); ++v) dmin[v] = std::min(dmin[v], d[v]);
  }
  return out;
}

struct Timing {
  double wall = 0, cpu = 0;
};

Timing median_of(int reps, const std::function<void()>& fn) {
  std::vector<Timing> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = cpu_seconds();
    fn();
    t.push_back({std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), cpu_seconds() - c0});
  }
  std::sort(t.begin(), t.end(), [](const Timing& a, const Timing& b) { return a.wall < b.wall; });
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);
  std::vector<int> sizes = {164000, 655362};
  std::vector<std::string> files;
  std::string group = "442";
  int reps = 3;
  bool embed = false;
  for (int i = 1; i < argc; ++i)
    if (!std::strcmp(argv[i], "--embed")) embed = true;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--group")) group = argv[++i];
    else if (!std::strcmp(argv[i], "--mesh")) files.push_back(argv[++i]);
    else if (!std::strcmp(argv[i], "--sizes")) {
      sizes.clear();
      std::stringstream ss(argv[++i]);
      for (std::string x; std::getline(ss, x, ',');) sizes.push_back(std::atoi(x.c_str()));
    }
  }
  const orb::WallpaperGroup& g = orb::find_group(group);
  int cones = 0;
  for (const auto& r : g.marks()) {
    if (r.kind != orb::RoleKind::Cone) {
      std::fprintf(stderr, "orbifold_marks_bench: group %s has corners; use a sphere group\n", group.c_str());
      return 2;
    }
    ++cones;
  }
  std::printf("| mesh | vertices | new wall / CPU s | seed_vertex0 wall / CPU s | full trees wall / CPU s | new / seed_vertex0 (CPU) | seed_vertex0 = full trees |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::vector<std::pair<std::string, orb::TriMesh>> cases;
  for (int n : sizes) cases.push_back({"icosphere", orb::make_icosphere_near(n, 0.2, 1)});
  for (const auto& f : files) cases.push_back({f.substr(f.find_last_of('/') + 1), orb::read_mesh(f)});
  struct Cones {
    std::string name;
    int nv;
    std::vector<int> fresh, seeded;
  };
  std::vector<Cones> chosen;
  for (const auto& [name, m] : cases) {
    std::vector<int> a, b, c;
    orb::SuggestMarksOptions seeded;
    seeded.seed_vertex0 = true;
    const Timing tn = median_of(reps, [&] { a = orb::suggest_marks(m, g); });
    const Timing ts = median_of(reps, [&] { b = orb::suggest_marks(m, g, seeded); });
    const Timing to = median_of(reps, [&] { c = full_tree_cones(m, cones); });
    std::printf("| %s | %d | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.2f | %s |\n", name.c_str(), m.num_vertices(),
                tn.wall, tn.cpu, ts.wall, ts.cpu, to.wall, to.cpu, tn.cpu / ts.cpu, b == c ? "yes" : "NO");
    std::fflush(stdout);
    chosen.push_back({name, m.num_vertices(), a, b});
  }
  if (embed) {
    std::printf("\n| mesh | vertices | new cones | distortion mean / max | status | seed_vertex0 cones | distortion mean / max | status |\n");
    std::printf("|---|---|---|---|---|---|---|---|\n");
    auto ids = [](const std::vector<int>& v) {
      std::string s;
      for (int x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
      return s;
    };
    for (size_t i = 0; i < cases.size(); ++i) {
      const orb::TriMesh& m = cases[i].second;
      std::string cells[2];
      for (int k = 0; k < 2; ++k) {
        const std::vector<int>& marks = k == 0 ? chosen[i].fresh : chosen[i].seeded;
        char buf[256];
        try {
          const orb::EmbedResult r = orb::embed(m, g, marks);
          std::snprintf(buf, sizeof buf, "%s | %.4f / %.4g | %s", ids(marks).c_str(), r.distortion_mean,
                        r.distortion_max, orb::to_string(r.status));
        } catch (const std::exception& e) {
          std::snprintf(buf, sizeof buf, "%s | - | error: %.80s", ids(marks).c_str(), e.what());
        }
        cells[k] = buf;
      }
      std::printf("| %s | %d | %s | %s |\n", chosen[i].name.c_str(), chosen[i].nv, cells[0].c_str(), cells[1].c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
