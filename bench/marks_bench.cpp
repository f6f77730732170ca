// orbifold_marks_bench: `--cones auto` (suggest_marks) against the plain farthest-point sampling
// it replaced (a full shortest-path tree per cone, plus the edge topology), on noisy icospheres
// and given meshes, in the same run: wall and CPU seconds (median of --reps), the ratio, and
// whether both chose the same cones; also check_topology, which `orbifold embed --cones auto`
// runs in its "cones" stage before suggest_marks. Usage: orbifold_marks_bench [--sizes 164000,655362]
// [--group 442] [--reps 3] [--mesh FILE]...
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
  std::printf("| mesh | vertices | suggest_marks wall / CPU s | full trees wall / CPU s | new / old (wall) | same cones "
              "| check_topology wall / CPU s |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::vector<std::pair<std::string, orb::TriMesh>> cases;
  for (int n : sizes) cases.push_back({"icosphere", orb::make_icosphere_near(n, 0.2, 1)});
  for (const auto& f : files) cases.push_back({f.substr(f.find_last_of('/') + 1), orb::read_mesh(f)});
  for (const auto& [name, m] : cases) {
    std::vector<int> a, b;
    const Timing tn = median_of(reps, [&] { a = orb::suggest_marks(m, g); });
    const Timing to = median_of(reps, [&] { b = full_tree_cones(m, cones); });
    const Timing tc = median_of(reps, [&] { orb::check_topology(m, g); });
    std::printf("| %s | %d | %.3f / %.3f | %.3f / %.3f | %.2f | %s | %.3f / %.3f |\n", name.c_str(), m.num_vertices(),
                tn.wall, tn.cpu, to.wall, to.cpu, tn.wall / to.wall, a == b ? "yes" : "NO", tc.wall, tc.cpu);
    std::fflush(stdout);
  }
  return 0;
}
