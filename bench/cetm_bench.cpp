// orbifold_bench_cetm: CETM (Newton, optionally Ceres) against the orbifold-Tutte embedding of the
// same mesh, group and marks: wall time, iterations, final angle error, distortion; the times as
// a ratio to the orbifold solve. Prints a markdown table, optionally JSON.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/analysis/cetm.h"
#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"

namespace {

struct Args {
  std::string mesh;           // a file; else a generated noisy icosphere of `vertices`
  int vertices = 50000;
  std::string group = "442";
  std::vector<int> cones;     // empty: suggest_marks
  int repeat = 1;
  bool ceres = false;
  std::string json;
};

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "orbifold_bench_cetm: %s\n"
               "usage: orbifold_bench_cetm [--mesh FILE | --vertices N] [--group 442] [--cones a,b,c]\n"
               "                           [--repeat N] [--ceres] [--json OUT]\n",
               why.c_str());
  std::exit(1);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(s + " needs a value");
      return argv[++i];
    };
    if (s == "--mesh") a.mesh = next();
    else if (s == "--vertices") a.vertices = std::stoi(next());
    else if (s == "--group") a.group = next();
    else if (s == "--repeat") a.repeat = std::stoi(next());
    else if (s == "--ceres") a.ceres = true;
    else if (s == "--json") a.json = next();
    else if (s == "--cones") {
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) a.cones.push_back(std::stoi(t));
    } else usage("unknown option " + s);
  }
  if (a.repeat < 1) usage("--repeat must be at least 1");
  return a;
}

struct Row {
  std::string method, status, solver;
  double seconds = 0, solve_seconds = 0, mean_k = 0, max_k = 0, angle_error = 0;
  int iterations = 0;
  int violated = 0;  // faces breaking the triangle inequality (CETM)
  double factor_seconds = 0;  // Newton: analysis + factorization over all steps
  int symbolic_reused = 0;    // Newton: factorizations on the first step's analysis
};

template <class Fn>
Row fastest(int repeat, Fn fn) {
  Row best;
  for (int i = 0; i < repeat; ++i) {
    Row r = fn();
    if (i == 0 || r.seconds < best.seconds) best = r;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);
  const Args a = parse(argc, argv);
  try {
    const orb::TriMesh mesh = a.mesh.empty() ? orb::make_icosphere_near(a.vertices, 0.2, 1) : orb::read_mesh(a.mesh);
    const orb::WallpaperGroup& g = orb::find_group(a.group);
    const std::vector<int> marks = a.cones.empty() ? orb::suggest_marks(mesh, g) : a.cones;
    std::vector<Row> rows;
    rows.push_back(fastest(a.repeat, [&] {
      const orb::EmbedResult r = orb::embed(mesh, g, marks);
      return Row{"orbifold-tutte", orb::to_string(r.status), r.solver, r.times.total,
                 r.times.analyze + r.times.factorize + r.times.solve, r.distortion_mean, r.distortion_max, 0, 1};
    }));
    // Newton twice: reusing the first step's symbolic analysis (the default) and a fresh
    // analysis per step, for the ratio in the same run.
    struct Variant {
      orb::CetmMinimizer m;
      bool reuse;
      const char* name;
    };
    std::vector<Variant> vs = {{orb::CetmMinimizer::Newton, true, "cetm-newton"},
                               {orb::CetmMinimizer::Newton, false, "cetm-newton-no-reuse"}};
    if (a.ceres) vs.push_back({orb::CetmMinimizer::Ceres, true, "cetm-ceres"});
    for (const Variant& v : vs)
      rows.push_back(fastest(a.repeat, [&] {
        orb::CetmOptions o;
        o.minimizer = v.m;
        o.reuse_symbolic = v.reuse;
        const orb::CetmResult r = orb::cetm(mesh, g, marks, o);
        Row row{v.name, orb::to_string(r.status), r.solver, r.times.total,
                r.times.solve, r.distortion_mean, r.distortion_max, r.max_angle_error, r.iterations,
                static_cast<int>(r.violated_faces.size())};
        row.factor_seconds = r.factor_seconds;
        row.symbolic_reused = r.symbolic_reused;
        return row;
      }));
    const double base = rows[0].seconds;
    std::printf("mesh: %s, %d vertices, group %s, marks", a.mesh.empty() ? "icosphere_near" : a.mesh.c_str(),
                mesh.num_vertices(), g.conway.c_str());
    for (int m : marks) std::printf(" %d", m);
    std::printf("\n\n| method | status | iterations | total s | solve s | total / orbifold | mean K | max K | angle error | violated faces |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    nlohmann::json out = {{"mesh", a.mesh.empty() ? "icosphere_near" : a.mesh},
                          {"vertices", mesh.num_vertices()},
                          {"group", g.conway},
                          {"marks", marks},
                          {"repeat", a.repeat},
                          {"rows", nlohmann::json::array()}};
    for (const Row& r : rows) {
      std::printf("| %s | %s | %d | %.3f | %.3f | %.2f | %.4g | %.3g | %.2e | %d |\n", r.method.c_str(), r.status.c_str(),
                  r.iterations, r.seconds, r.solve_seconds, r.seconds / base, r.mean_k, r.max_k, r.angle_error, r.violated);
      out["rows"].push_back({{"method", r.method},       {"status", r.status},   {"solver", r.solver},
                             {"iterations", r.iterations}, {"seconds", r.seconds}, {"solve_seconds", r.solve_seconds},
                             {"ratio_to_orbifold", r.seconds / base}, {"mean_K", r.mean_k}, {"max_K", r.max_k},
                             {"max_angle_error", r.angle_error}, {"violated_faces", r.violated},
                             {"factor_seconds", r.factor_seconds}, {"symbolic_reused", r.symbolic_reused}});
    }
    // The symbolic reuse's gain: Newton with / without it, same run.
    const Row &reuse = rows[1], &fresh = rows[2];
    std::printf("\nNewton symbolic reuse (%d of %d factorizations reused): analysis + factorization %.3f s vs %.3f s "
                "(ratio %.2f), Newton total %.3f s vs %.3f s (ratio %.2f)\n",
                reuse.symbolic_reused, reuse.iterations, reuse.factor_seconds, fresh.factor_seconds,
                fresh.factor_seconds > 0 ? reuse.factor_seconds / fresh.factor_seconds : 0.0, reuse.solve_seconds,
                fresh.solve_seconds, fresh.solve_seconds > 0 ? reuse.solve_seconds / fresh.solve_seconds : 0.0);
    out["symbolic_reuse"] = {{"factor_seconds_ratio", fresh.factor_seconds > 0 ? reuse.factor_seconds / fresh.factor_seconds : 0.0},
                             {"newton_seconds_ratio", fresh.solve_seconds > 0 ? reuse.solve_seconds / fresh.solve_seconds : 0.0}};
    if (!a.json.empty()) {
      std::ofstream f(a.json);
      if (!f) throw orb::IOError(a.json + ": cannot write");
      f << out.dump(2) << "\n";
    }
    return 0;
  } catch (const orb::Error& e) {
    std::fprintf(stderr, "orbifold_bench_cetm: %s\n", e.what());
    return 2;
  }
}
