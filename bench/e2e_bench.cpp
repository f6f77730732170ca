// orbifold_e2e_bench: the whole command as a user runs it. For each mesh (generated noisy icospheres
// written once to a temporary folder, or given mesh files) it runs, as child processes on the same
// file with the same cones and cotan weights,
//   ours:  orbifold embed MESH --group G --cones a,b,c --weights cotan --out TMP/ours --quiet
//          (its default outputs), process wall, CPU (user+sys of the child) and peak RSS (wait4),
//          and the library's internal total from that run's summary.json (timings_s.total);
//   CGAL:  orbifold_cgal_peer --mesh MESH --cones ... --obj TMP/cgal.obj (CGAL's
//          Orbifold_Tutte_parameterizer_3 writing an OBJ with the UVs), process wall, CPU, peak RSS.
// Ratios: CGAL wall / ours wall and ours wall / internal total. See bench/README.md
// ("End to end against CGAL"). Only files this program wrote are removed afterwards.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "bench_common.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/version.h"
#include "orbifold/groups/group.h"

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Case {
  std::string file;        ///< given mesh file, or empty: generated icosphere
  int target = 0;          ///< icosphere target vertex count
  std::vector<int> cones;  ///< 0-based, Conway order; empty: suggest_marks (computed here, given to both)
};

/// CommonOptions: cases, group, repeat (runs of ours per case, fastest wall reported; CGAL runs
/// once), json_out, noise, seed, cgal (the CGAL peer), cgal_max_vertices.
struct Options : orb::bench::CommonOptions<Case> {
  Options() { repeat = 3; }
  std::string orbifold = "auto";  ///< the orbifold executable (auto: beside this one)
  std::string reference;          ///< another orbifold executable, run alternately with ours
  std::vector<std::string> extra;  ///< extra arguments for orbifold embed
};

[[noreturn]] void usage(const std::string& err) {
  if (!err.empty()) std::fprintf(stderr, "orbifold_e2e_bench: %s\n\n", err.c_str());
  std::fprintf(stderr,
               "usage: orbifold_e2e_bench [--sizes 10000,40000,160000,650000] [--mesh FILE [--cones a,b,c]]...\n"
               "                          [--group 442] [--repeat 3] [--orbifold auto|PATH] [--cgal auto|off|PATH]\n"
               "                          [--cgal-max-vertices 700000] [--reference OTHER_ORBIFOLD] [--json OUT]\n"
               "                          [-- extra embed arguments]\n"
               "  runs `orbifold embed` and the CGAL peer as child processes on the same mesh file and cones;\n"
               "  icospheres (make_icosphere_near, noise 0.2) are written once to a temporary folder;\n"
               "  --reference: another orbifold build run alternately with ours (before/after table)\n");
  std::exit(err.empty() ? 0 : 2);
}

Options parse_args(int argc, char** argv) {
  Options o;
  orb::bench::parse_bench_args(argc, argv, usage, o, [&](const std::string& a, auto& next, auto& rest) {
    if (a == "--orbifold") o.orbifold = next();
    else if (a == "--reference") o.reference = next();
    else if (a == "--") o.extra = rest();
    else return false;
    return true;
  });
  return o;
}

struct ChildRun {
  int rc = -1;
  double wall = 0, cpu = 0;
  long maxrss_kb = 0;
};

/// Runs args as a child process (stdout/stderr to `log`), waits with wait4 for its resource usage.
ChildRun spawn(const std::vector<std::string>& args, const std::string& log) {
  std::vector<char*> cargv;
  for (const auto& a : args) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  ChildRun r;
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return r;
  if (pid == 0) {
    if (!log.empty()) {
      if (std::FILE* f = std::fopen(log.c_str(), "w")) {
        dup2(fileno(f), 1);
        dup2(fileno(f), 2);
      }
    }
    execv(cargv[0], cargv.data());
    std::fprintf(stderr, "orbifold_e2e_bench: cannot exec %s: %s\n", cargv[0], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  struct rusage ru {};
  if (wait4(pid, &status, 0, &ru) < 0) return r;
  r.wall = since(t0);
  r.cpu = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  r.maxrss_kb = ru.ru_maxrss;
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return r;
}

/// The stage lines `orbifold embed` prints on stderr (ORB_PROGRESS_DELAY=0: every stage, one line
/// each when stderr is not a terminal): "orbifold: NAME S s[, DETAIL] (elapsed E s)" and the final
/// "orbifold: total S s wall (...)". Returns {"stages": {name: seconds, ...}, "in_process": S}.
json parse_progress(const std::string& log) {
  json out = {{"stages", json::object()}};
  static const std::regex stage_re(R"(^orbifold: (.+?) ([0-9.]+) s(?:, [^(]+)? \(elapsed [0-9.]+ s\)$)");  // ", DETAIL" optional
  static const std::regex total_re(R"(^orbifold: total ([0-9.]+) s wall)");
  std::istringstream in(log);
  std::string line;
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, total_re)) out["in_process"] = std::stod(m[1].str());
    else if (std::regex_match(line, m, stage_re)) {
      const std::string name = m[1].str();
      out["stages"][name] = out["stages"].value(name, 0.0) + std::stod(m[2].str());
    }
  }
  return out;
}

std::string read_text(const std::string& path, size_t max_bytes = 4000) {
  std::ifstream in(path);
  std::string s((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (s.size() > max_bytes) s = s.substr(s.size() - max_bytes);
  return s;
}

double file_mb(const std::string& path) {
  struct stat sb {};
  return stat(path.c_str(), &sb) == 0 ? static_cast<double>(sb.st_size) / 1e6 : -1;
}

std::string self_dir() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  buf[n] = 0;
  std::string s = buf;
  return s.substr(0, s.find_last_of('/') + 1);
}

std::string loadavg() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

/// Removes an `orbifold embed` output folder: only the files its manifest lists, the manifest, then
/// the (then empty) folder. Anything else in it stays (rmdir fails and it is reported).
void remove_orbifold_output(const std::string& dir) {
  const json m = orb::bench::read_json_file(dir + "/.orbifold-manifest.json");
  if (m.is_object() && m.contains("files"))
    for (const auto& f : m["files"]) std::remove((dir + "/" + f.get<std::string>()).c_str());
  std::remove((dir + "/.orbifold-manifest.json").c_str());
  if (rmdir(dir.c_str()) != 0 && errno != ENOENT)
    std::fprintf(stderr, "orbifold_e2e_bench: left %s (holds files orbifold did not list)\n", dir.c_str());
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

std::string fmt(double v, int prec = 3) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}
double num(const json& j, const char* k) {
  return j.is_object() && j.contains(k) && j[k].is_number() ? j[k].get<double>() : std::numeric_limits<double>::quiet_NaN();
}

void print_table(const json& cases) {
  std::printf("\n### End to end: `orbifold embed` (default outputs) against the CGAL peer (process wall, s)\n\n");
  const std::vector<std::string> head = {"case", "V", "ours wall", "ours CPU", "internal total", "wall/internal",
                                         "ours peak MB", "solver", "CGAL wall", "CGAL CPU", "CGAL peak MB",
                                         "CGAL/ours (wall)", "CGAL/ours (CPU)", "load"};
  orb::bench::print_row(head);
  std::string sep = "|---|";
  for (size_t i = 1; i < head.size(); ++i) sep += "---:|";
  std::printf("%s\n", sep.c_str());
  for (const auto& c : cases) {
    const json& o = c["ours"];
    const json& g = c.contains("cgal") ? c["cgal"] : json();
    std::string cw = "-", cc = "-", cm = "-", rw = "-", rc = "-";
    if (g.is_object() && g.contains("wall")) {
      cw = fmt(num(g, "wall"), 2);
      cc = fmt(num(g, "cpu"), 2);
      cm = fmt(num(g, "peak_rss_kb") / 1024, 0);
      rw = fmt(num(g, "wall") / num(o, "wall"), 1);
      rc = fmt(num(g, "cpu") / num(o, "cpu"), 1);
    } else if (g.is_object() && g.contains("skipped")) {
      cw = "skip";
    } else if (g.is_object() && g.contains("error")) {
      cw = "failed";
    }
    orb::bench::print_row({c.value("label", "?"), std::to_string(c.value("vertices", 0)), fmt(num(o, "wall")), fmt(num(o, "cpu")),
               fmt(num(o, "internal_total")), fmt(num(o, "wall") / num(o, "internal_total"), 2),
               fmt(num(o, "peak_rss_kb") / 1024, 0), o.value("solver", std::string("?")), cw, cc, cm, rw, rc,
               c.value("load", std::string("?"))});
  }
  std::fflush(stdout);
}

/// Groups of `orbifold embed`'s stages (seconds): input (read, check mesh, cones), embedding (the
/// library's stages: check..measure), pictures (draw *), writing (write obj: the wait for the
/// writer thread; write summary; commit), untracked (in-process total - all stages), start+exit
/// (process wall - in-process total: exec, allocator re-exec, loading, destructors, teardown).
json stage_groups(const json& run) {
  json g = {{"input", 0.0}, {"embedding", 0.0}, {"pictures", 0.0}, {"writing", 0.0}};
  double sum = 0;
  if (run.contains("stages"))
    for (auto it = run["stages"].begin(); it != run["stages"].end(); ++it) {
      const std::string& k = it.key();
      const double v = it.value().get<double>();
      sum += v;
      const char* grp = k == "read" || k == "check mesh" || k == "cones" ? "input"
                        : k.rfind("draw", 0) == 0                            ? "pictures"
                        : k.rfind("write", 0) == 0 || k == "commit"          ? "writing"
                                                                             : "embedding";
      g[grp] = g[grp].get<double>() + v;
    }
  g["untracked"] = num(run, "in_process") - sum;
  g["start_exit"] = num(run, "outside_process");
  return g;
}

void print_breakdown(const json& cases) {
  std::printf("\n### Where `orbifold embed`'s wall goes (s; its stage lines, ORB_PROGRESS_DELAY=0)\n\n");
  const std::vector<std::string> head = {"case", "V", "wall", "input (read, check mesh)", "embedding stages",
                                         "internal total", "pictures", "writing (obj wait, summary, commit)",
                                         "untracked", "start + exit", "embedding.obj MB"};
  orb::bench::print_row(head);
  std::string sep = "|---|";
  for (size_t i = 1; i < head.size(); ++i) sep += "---:|";
  std::printf("%s\n", sep.c_str());
  for (const auto& c : cases) {
    const json& o = c["ours"];
    const json g = stage_groups(o);
    orb::bench::print_row({c.value("label", "?"), std::to_string(c.value("vertices", 0)), fmt(num(o, "wall")), fmt(num(g, "input"), 2),
               fmt(num(g, "embedding"), 2), fmt(num(o, "internal_total")), fmt(num(g, "pictures"), 2),
               fmt(num(g, "writing"), 2), fmt(num(g, "untracked"), 2), fmt(num(g, "start_exit"), 2),
               fmt(num(o, "obj_mb"), 1)});
  }
  std::fflush(stdout);
}

void print_reference(const json& cases) {
  std::printf("\n### Against the reference build (alternating runs; ours / ref per round, median [min..max])\n\n");
  const std::vector<std::string> head = {"case", "V", "ours wall", "ref wall", "ours CPU", "ref CPU", "wall ours/ref",
                                         "CPU ours/ref", "ours pictures", "ref pictures", "ours start+exit", "ref start+exit"};
  orb::bench::print_row(head);
  std::string sep = "|---|";
  for (size_t i = 1; i < head.size(); ++i) sep += "---:|";
  std::printf("%s\n", sep.c_str());
  for (const auto& c : cases) {
    if (!c.contains("vs_ref")) continue;
    const json &o = c["ours"], &r = c["ref"], &q = c["vs_ref"];
    const json go = stage_groups(o), gr = stage_groups(r);
    orb::bench::print_row({c.value("label", "?"), std::to_string(c.value("vertices", 0)), fmt(num(o, "wall")), fmt(num(r, "wall")),
               fmt(num(o, "cpu")), fmt(num(r, "cpu")),
               fmt(num(q, "wall_ratio_median"), 2) + " [" + fmt(num(q, "wall_ratio_min"), 2) + ".." + fmt(num(q, "wall_ratio_max"), 2) + "]",
               fmt(num(q, "cpu_ratio_median"), 2) + " [" + fmt(num(q, "cpu_ratio_min"), 2) + ".." + fmt(num(q, "cpu_ratio_max"), 2) + "]",
               fmt(num(go, "pictures"), 2), fmt(num(gr, "pictures"), 2), fmt(num(go, "start_exit"), 2), fmt(num(gr, "start_exit"), 2)});
  }
  std::fflush(stdout);
}

int run(const Options& o) {
  const std::string dir = self_dir();
  const std::string orbifold = o.orbifold == "auto" ? dir + "orbifold" : o.orbifold;
  if (access(orbifold.c_str(), X_OK) != 0) throw orb::InputError("orbifold executable '" + orbifold + "' not found");
  const orb::WallpaperGroup& group = orb::find_group(o.group);
  std::string cgal;
  if (o.cgal != "off") {
    cgal = o.cgal == "auto" ? dir + "orbifold_cgal_peer" : o.cgal;
    if (access(cgal.c_str(), X_OK) != 0) {
      if (o.cgal != "auto") throw orb::InputError("CGAL peer '" + cgal + "' not executable");
      std::fprintf(stderr, "orbifold_e2e_bench: no CGAL peer (built only when CMake finds CGAL: scripts/bench.sh --with-cgal)\n");
      cgal.clear();
    }
    if (!cgal.empty() && orb::bench::cgal_type_for(group.conway).empty()) {
      std::fprintf(stderr, "orbifold_e2e_bench: CGAL has no orbifold type for %s; peer not run\n", group.conway.c_str());
      cgal.clear();
    }
  }
  setenv("ORB_PROGRESS_DELAY", "0", 1);  // orbifold embed prints every stage (parse_progress)
  const std::string tmp = orb::bench::make_tmpdir("orbifold_e2e");
  json meta = {{"git", orb::git_revision()}, {"group", group.conway}, {"weights", "cotan"},
               {"loadavg_start", loadavg()}, {"repeat", o.repeat}, {"orbifold", orbifold}, {"cgal", cgal}};
  {
    // Process start floor: `orbifold --version` (exec, allocator re-exec, shared libraries), median of 5.
    std::vector<double> w;
    for (int i = 0; i < 5; ++i) w.push_back(spawn({orbifold, "--version"}, tmp + "/version.log").wall);
    std::remove((tmp + "/version.log").c_str());
    std::sort(w.begin(), w.end());
    meta["start_floor_s"] = w[w.size() / 2];
  }
  json cases = json::array();
  for (size_t k = 0; k < o.cases.size(); ++k) {
    const Case& mc = o.cases[k];
    json c;
    std::string mesh_file = mc.file;
    bool wrote_mesh = false;
    int V = 0;
    std::vector<int> cones = mc.cones;
    {
      // The mesh file both commands read (written once here for the icospheres), and the cones:
      // in a forked child, so that this process stays small (a child's ru_maxrss starts from the
      // resident set of the process that forked it).
      const std::string prep = tmp + "/prepare.json";
      std::fflush(stdout);
      std::fflush(stderr);
      const pid_t pid = fork();
      if (pid < 0) throw orb::IOError("fork failed");
      if (pid == 0) {
        int rc = 0;
        try {
          const orb::TriMesh m = mc.file.empty() ? orb::make_icosphere_near(mc.target, o.noise, o.seed) : orb::read_mesh(mc.file);
          json j = {{"vertices", m.num_vertices()}};
          if (mc.file.empty()) {
            j["mesh_file"] = tmp + "/icosphere_" + std::to_string(m.num_vertices()) + ".obj";
            orb::write_obj(j["mesh_file"].get<std::string>(), m);
          }
          j["cones"] = cones.empty() ? orb::suggest_marks(m, group) : cones;
          orb::write_text_file_atomic(prep, j.dump() + "\n");
        } catch (const std::exception& e) {
          std::fprintf(stderr, "orbifold_e2e_bench: %s\n", e.what());
          rc = 1;
        }
        std::fflush(stderr);
        _exit(rc);
      }
      int status = 0;
      waitpid(pid, &status, 0);
      const json j = orb::bench::read_json_file(prep);
      std::remove(prep.c_str());
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !j.is_object())
        throw orb::IOError("could not prepare " + (mc.file.empty() ? "icosphere " + std::to_string(mc.target) : mc.file));
      V = j["vertices"].get<int>();
      cones = j["cones"].get<std::vector<int>>();
      if (j.contains("mesh_file")) {
        mesh_file = j["mesh_file"].get<std::string>();
        wrote_mesh = true;
      }
    }
    c["label"] = mc.file.empty() ? "icosphere" : mc.file.substr(mc.file.find_last_of('/') + 1);
    c["vertices"] = V;
    c["mesh_mb"] = file_mb(mesh_file);
    c["cones"] = cones;
    c["cones_source"] = mc.cones.empty() ? "suggest_marks" : "given";
    std::fprintf(stderr, "orbifold_e2e_bench: [%zu/%zu] %s (%d vertices), cones %s\n", k + 1, o.cases.size(),
                 c["label"].get<std::string>().c_str(), V, join(cones).c_str());

    // Ours (and the --reference build, alternating with it): fastest wall of --repeat runs, each a
    // fresh process into a fresh folder.
    const std::string seam_obj = tmp + "/orbifold_cut.obj", seam_csv = tmp + "/orbifold_cut.csv";
    std::vector<std::pair<std::string, std::string>> variants = {{"ours", orbifold}};
    if (!o.reference.empty()) variants.push_back({"ref", o.reference});
    std::vector<json> best(variants.size()), runs(variants.size(), json::array());
    for (int rep = 0; rep < o.repeat; ++rep)
      for (size_t vi = 0; vi < variants.size(); ++vi) {
      const std::string out = tmp + "/ours";
      const std::string log = tmp + "/ours.log";
      std::vector<std::string> args = {variants[vi].second, "embed", mesh_file, "--group", group.conway, "--cones", join(cones),
                                       "--weights", "cotan", "--out", out};
      args.insert(args.end(), o.extra.begin(), o.extra.end());
      const std::string load = loadavg();
      const ChildRun r = spawn(args, log);
      json run = {{"wall", r.wall}, {"cpu", r.cpu}, {"peak_rss_kb", r.maxrss_kb}, {"exit", r.rc}, {"load", load}};
      const json s = orb::bench::read_json_file(out + "/summary.json");
      if (s.is_object()) {
        run["internal_total"] = s["timings_s"].value("total", 0.0);
        run["timings_s"] = s["timings_s"];
        run["status"] = s.value("status", std::string("?"));
        std::string solver = s.contains("solver") && s["solver"].is_string() ? s["solver"].get<std::string>() : "?";
        run["solver_full"] = solver;
        run["solver"] = solver.substr(0, solver.find_first_of(",("));  // "CHOLMOD supernodal Cholesky", ...
        if (s.contains("solver_iterations") && s["solver_iterations"].is_number() && s["solver_iterations"].get<int>() > 0)
          run["solver"] = run["solver"].get<std::string>() + " [" + std::to_string(s["solver_iterations"].get<int>()) + " it]";
        run["obj_mb"] = file_mb(out + "/embedding.obj");
        run["written"] = s["outputs"]["written"];
      }
      const json prog = parse_progress(read_text(log, 1 << 20));
      run["stages"] = prog["stages"];
      if (prog.contains("in_process")) {
        run["in_process"] = prog["in_process"];
        run["outside_process"] = r.wall - prog["in_process"].get<double>();  // start-up, exit
      }
      if (r.rc != 0 || !s.is_object()) {
        run["error"] = "orbifold embed exited with " + std::to_string(r.rc) + ": " + read_text(log, 600);
      }
      if (rep == 0 && vi == 0 && !cgal.empty() && V <= o.cgal_max_vertices) {
        // orbifold's cut, for the CGAL peer when its own shortest paths overlap (--seams-from)
        std::rename((out + "/embedding.obj").c_str(), seam_obj.c_str());
        std::rename((out + "/cut_vertices.csv").c_str(), seam_csv.c_str());
      }
      remove_orbifold_output(out);
      std::remove(log.c_str());
      run["stage_groups"] = stage_groups(run);
      runs[vi].push_back(run);
      if (!run.contains("error") && (best[vi].is_null() || r.wall < best[vi]["wall"].get<double>())) best[vi] = run;
    }
    for (size_t vi = 0; vi < variants.size(); ++vi) {
      const std::string& name = variants[vi].first;
      c[name + "_runs"] = runs[vi];
      c[name] = best[vi].is_null() ? runs[vi].back() : best[vi];
    }
    if (!o.reference.empty()) {
      // Per round (ours and ref back to back): ours / ref of wall and CPU; median over the rounds.
      std::vector<double> rw, rc;
      for (int rep = 0; rep < o.repeat; ++rep) {
        rw.push_back(runs[0][rep]["wall"].get<double>() / runs[1][rep]["wall"].get<double>());
        rc.push_back(runs[0][rep]["cpu"].get<double>() / runs[1][rep]["cpu"].get<double>());
      }
      std::sort(rw.begin(), rw.end());
      std::sort(rc.begin(), rc.end());
      c["vs_ref"] = {{"wall_ratio_median", rw[rw.size() / 2]}, {"wall_ratio_min", rw.front()}, {"wall_ratio_max", rw.back()},
                     {"cpu_ratio_median", rc[rc.size() / 2]}, {"cpu_ratio_min", rc.front()}, {"cpu_ratio_max", rc.back()}};
    }
    c["load"] = c["ours"].value("load", std::string("?"));

    if (!cgal.empty()) {
      if (V > o.cgal_max_vertices) {
        c["cgal"] = {{"skipped", "more than --cgal-max-vertices " + std::to_string(o.cgal_max_vertices)}};
      } else {
        std::vector<int> path;  // the cones in the order the group's cut visits them (CGAL's order)
        for (const auto& role : group.cut.path) {
          const orb::Role& r = group.role(role);
          if (r.mark_index >= 0) path.push_back(cones[r.mark_index]);
        }
        const std::string js = tmp + "/cgal.json", obj = tmp + "/cgal.obj", log = tmp + "/cgal.log";
        std::fprintf(stderr, "orbifold_e2e_bench: [%zu/%zu] CGAL peer ...\n", k + 1, o.cases.size());
        const std::string load = loadavg();
        const ChildRun r = spawn({cgal, "--type", orb::bench::cgal_type_for(group.conway), "--cones", join(path), "--mesh", mesh_file,
                                  "--weights", "cotan", "--seams-from", seam_obj, seam_csv, "--obj", obj, "--out", js},
                                 log);
        json g = orb::bench::read_json_file(js);
        if (!g.is_object()) g = json::object();
        g["wall"] = r.wall;
        g["cpu"] = r.cpu;
        if (g.contains("peak_rss_kb")) g["vmhwm_before_exit_kb"] = g["peak_rss_kb"];  // the peer's own VmHWM
        g["peak_rss_kb"] = r.maxrss_kb;
        g["exit"] = r.rc;
        g["load"] = load;
        g["obj_mb"] = file_mb(obj);
        if (r.rc != 0 && !g.contains("error")) g["error"] = "peer exited with " + std::to_string(r.rc) + ": " + read_text(log, 600);
        if (g.contains("error")) g.erase("wall");
        std::remove(js.c_str());
        std::remove(obj.c_str());
        std::remove(log.c_str());
        c["cgal"] = g;
      }
    }
    std::remove(seam_obj.c_str());
    std::remove(seam_csv.c_str());
    if (wrote_mesh) std::remove(mesh_file.c_str());
    cases.push_back(c);
  }
  if (rmdir(tmp.c_str()) != 0) std::fprintf(stderr, "orbifold_e2e_bench: could not remove %s\n", tmp.c_str());
  meta["loadavg_end"] = loadavg();
  print_table(cases);
  print_breakdown(cases);
  if (!o.reference.empty()) print_reference(cases);
  std::printf("\nprocess start floor (`orbifold --version`, median of 5): %.3f s\n", meta["start_floor_s"].get<double>());
  std::printf("load average (1, 5, 15 min) at start %s, at end %s\n", meta["loadavg_start"].get<std::string>().c_str(),
              meta["loadavg_end"].get<std::string>().c_str());
  if (!o.json_out.empty()) orb::write_text_file_atomic(o.json_out, json({{"meta", meta}, {"cases", cases}}).dump(1) + "\n");
  int failures = 0;
  for (const auto& c : cases) failures += c["ours"].contains("error") ? 1 : 0;
  // (a failing reference run is reported in the JSON, not counted)
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  // No tune_allocator here: the children must start from the user's environment and tune
  // themselves (re-exec included), as they do when a user runs them.
  const Options o = parse_args(argc, argv);
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orbifold_e2e_bench: %s\n", e.what());
    return 2;
  }
}
