// orbifold_solver_bench: CHOLMOD against AMG-CG on the same embedding (the two paths `--solver
// auto` chooses between by the number of unknowns), on mesh files (optionally Loop-subdivided
// once more) and noisy icospheres. Per case: unknowns, the median over --reps of the embedding's
// total and of its analyze+factorize+solve, wall and CPU, for each solver (run alternately, so
// load drift hits both), the ratio AMG / CHOLMOD, and what auto picks today.
// Usage: orbifold_solver_bench [--group 442] [--reps 3] [--sizes 10000,40000] [--mesh FILE]...
//        [--subdivided FILE]...   (a FILE Loop-subdivided once: about 4x the vertices)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>
#include <sys/resource.h>

#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/subdivision.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/groups/group.h"

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Sample {
  std::vector<double> total, solve, wall, cpu;
  std::string status, solver;
  int unknowns = 0, iterations = 0;
};

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);
  std::string group = "442";
  int reps = 3;
  std::vector<int> sizes;
  std::vector<std::pair<std::string, bool>> files;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps")) reps = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--group")) group = argv[++i];
    else if (!std::strcmp(argv[i], "--mesh")) files.push_back({argv[++i], false});
    else if (!std::strcmp(argv[i], "--subdivided")) files.push_back({argv[++i], true});
    else if (!std::strcmp(argv[i], "--sizes")) {
      std::stringstream ss(argv[++i]);
      for (std::string x; std::getline(ss, x, ',');) sizes.push_back(std::atoi(x.c_str()));
    }
  }
  const orb::WallpaperGroup& g = orb::find_group(group);
  std::vector<std::pair<std::string, orb::TriMesh>> cases;
  for (const auto& [f, sub] : files) {
    const std::string name = f.substr(f.find_last_of('/') + 1);
    orb::TriMesh m = orb::read_mesh(f);
    if (sub) m = orb::subdivide(m, orb::Subdivision::Loop).mesh;
    cases.push_back({sub ? name + " (Loop x1)" : name, m});
  }
  for (int n : sizes) cases.push_back({"icosphere", orb::make_icosphere_near(n, 0.2, 1)});
  std::printf("| mesh | V | unknowns | CHOLMOD total s (a+f+s), CPU s | AMG total s (a+f+s), CPU s | AMG iterations | AMG / CHOLMOD wall | AMG / CHOLMOD CPU | auto today |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const auto& [name, m] : cases) {
    const std::vector<int> marks = orb::suggest_marks(m, g);
    Sample s[2];
    const orb::LinearSolver kinds[2] = {orb::LinearSolver::Cholmod, orb::LinearSolver::AmgCG};
    for (int r = 0; r < reps; ++r)
      for (int k0 = 0; k0 < 2; ++k0) {
        const int k = (r % 2) ? 1 - k0 : k0;  // alternate the order
        orb::EmbedOptions eo;
        eo.solver = kinds[k];
        const auto t0 = std::chrono::steady_clock::now();
        const double c0 = cpu_seconds();
        const orb::EmbedResult res = orb::embed(m, g, marks, eo);
        s[k].wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        s[k].cpu.push_back(cpu_seconds() - c0);
        s[k].total.push_back(res.times.total);
        s[k].solve.push_back(res.times.analyze + res.times.factorize + res.times.solve);
        s[k].status = orb::to_string(res.status);
        s[k].solver = res.solver;
        s[k].unknowns = res.unknowns;
        s[k].iterations = res.solver_iterations;
      }
    const std::string auto_solver = orb::embed(m, g, marks, orb::EmbedOptions{}).solver;
    const bool auto_amg = auto_solver.find("conjugate gradient") != std::string::npos;
    const bool fell_back = s[1].solver.find("fell back") != std::string::npos;
    std::printf("| %s | %d | %d | %.3f (%.3f), %.3f | %.3f (%.3f), %.3f | %d%s | %.2f | %.2f | %s |\n", name.c_str(),
                m.num_vertices(), s[0].unknowns, median(s[0].total), median(s[0].solve), median(s[0].cpu),
                median(s[1].total), median(s[1].solve), median(s[1].cpu), s[1].iterations,
                fell_back ? " (fell back)" : "", median(s[1].total) / median(s[0].total),
                median(s[1].cpu) / median(s[0].cpu), auto_amg ? "AMG" : "CHOLMOD");
    if (s[0].status != "ok" || s[1].status != "ok")
      std::fprintf(stderr, "%s: status cholmod %s, amg %s (%s)\n", name.c_str(), s[0].status.c_str(), s[1].status.c_str(),
                   s[1].solver.c_str());
    std::fflush(stdout);
  }
  return 0;
}
