// orbifold_map_bench: the cost of a surface map's point location (analysis/surface_map.h) apart
// from the two embeddings: locating every vertex of A in B's embedding modulo the group (grid over
// B's faces, first hit) and the exhaustive uniqueness check, on generated meshes of given sizes.
//   orbifold_map_bench [--repeat 3] [--json OUT]
// Cases: a torus of exactly 100000 vertices onto a jittered copy (group o), and icospheres of
// 40962 / 163842 vertices onto bumpy blobs of the same size (442).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/surface_map.h"
#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"

int main(int argc, char** argv) {
  orb::tune_allocator(argv);  // re-executes once with allocator tunables (process_tuning.h)
  int repeat = 3;
  std::string json_out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--json" && i + 1 < argc) json_out = argv[++i];
    else {
      std::fprintf(stderr, "usage: orbifold_map_bench [--repeat N] [--json OUT]\n");
      return 1;
    }
  }
  struct Case {
    std::string name, group;
    orb::TriMesh a, b;
  };
  std::vector<Case> cases;
  cases.push_back({"torus_100000", "o", orb::make_torus(400, 250, 1.0, 0.4, 0.0, 1), orb::make_torus(400, 250, 1.0, 0.4, 0.2, 2)});
  cases.push_back({"sphere_40962", "442", orb::make_icosphere(6, 0.1, 1), orb::make_bumpy_blob(6, 0.3, 2)});
  cases.push_back({"sphere_163842", "442", orb::make_icosphere(7, 0.1, 1), orb::make_bumpy_blob(7, 0.3, 2)});
  nlohmann::json out = nlohmann::json::array();
  std::printf("%-16s %8s %6s %12s %12s %12s %10s\n", "case", "V", "group", "embed a+b s", "locate s", "check s", "us/vertex");
  for (const Case& c : cases) {
    const orb::WallpaperGroup& g = orb::find_group(c.group);
    const auto t0 = std::chrono::steady_clock::now();
    const orb::MappedSurface A = orb::embed_for_map(c.a, g, orb::suggest_marks(c.a, g), {});
    const orb::MappedSurface B = orb::embed_for_map(c.b, g, orb::suggest_marks(c.b, g), {});
    const double embed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    double locate = 1e300, check = 1e300;
    int failures = 0;
    for (int r = 0; r < repeat; ++r) {
      const orb::MapDirection d = orb::map_vertices(A, B, 1e-9);
      locate = std::min(locate, d.locate_seconds);
      check = std::min(check, d.check_seconds);
      failures = d.not_located + d.multiply_located;
    }
    const int nv = c.a.num_vertices();
    std::printf("%-16s %8d %6s %12.3f %12.4f %12.4f %10.2f%s\n", c.name.c_str(), nv, c.group.c_str(), embed_s, locate,
                check, 1e6 * locate / nv, failures ? "  (FAILURES)" : "");
    out.push_back({{"case", c.name}, {"vertices", nv}, {"group", c.group}, {"embed_both_s", embed_s},
                   {"locate_s", locate}, {"check_s", check}, {"locate_us_per_vertex", 1e6 * locate / nv},
                   {"not_located_or_multiple", failures}});
  }
  if (!json_out.empty()) std::ofstream(json_out) << out.dump(2) << "\n";
  return 0;
}
