// orbifold: command-line front end. Exit codes (README "Exit codes"):
//   0 success; 1 bad command line; 2 bad input (mesh, file, marks, config, topology);
//   3 solver failure; 4 solved but the result is not usable (flips / residual; outputs written);
//   5 internal error (a bug).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>
#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/repair.h"
#include "orbifold/core/report.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/measure_outputs.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/outputs.h"
#include "orbifold/experiments/version.h"
#include "orbifold/groups/group_json.h"
#include "orbifold/groups/verify.h"

using namespace orb;

namespace {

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

/// --repair: the default repairs (plus the largest component if asked), each action on stderr.
PolyMesh repaired(const PolyMesh& p, bool keep_largest, RepairLog* log) {
  RepairOptions ro;
  ro.largest_component = keep_largest;
  PolyMesh out = repair(p, ro, log);
  if (log->actions.empty()) std::fprintf(stderr, "orbifold: repair: nothing to repair\n");
  for (const auto& line : log->actions) std::fprintf(stderr, "orbifold: repair: %s\n", line.c_str());
  return out;
}

/// Marks given as ids of the file's vertices, renumbered for the repaired mesh (said on stderr).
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

/// One line naming every problem of the report, with a hint when --repair may help.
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

int cmd_info(const std::string& path, bool as_json, bool do_repair, bool keep_largest) {
  PolyMesh p = read_poly_mesh(path);
  RepairLog log;
  if (do_repair) p = repaired(p, keep_largest, &log);
  const MeshReport r = make_report(p);
  if (as_json) {
    nlohmann::json j = {{"file", path}, {"vertices", r.vertices}, {"faces", r.faces}, {"edges", r.edges},
                        {"components", r.components}, {"boundary_loops", r.boundary_loops},
                        {"euler_characteristic", r.euler_characteristic}, {"genus", r.genus},
                        {"surface", to_string(r.surface)}, {"edge_manifold", r.edge_manifold},
                        {"vertex_manifold", r.vertex_manifold}, {"oriented", r.oriented}, {"orientable", r.orientable},
                        {"degenerate_faces", r.degenerate_faces}, {"non_triangle_faces", r.non_triangle_faces},
                        {"unreferenced_vertices", r.unreferenced_vertices}, {"clean", r.clean()},
                        {"problems", r.problems()}};
    if (do_repair) j["repairs"] = log.actions;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << path << "\n" << r.text();
  }
  std::cout.flush();
  if (r.clean()) return 0;
  std::fprintf(stderr, "orbifold: %s\n", problems_line(path, r, do_repair).c_str());
  return 2;
}

int cmd_groups(bool as_json, bool verify) {
  if (as_json) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& g : builtin_groups()) j.push_back(group_to_json(g));
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  int bad = 0;
  std::printf("%-6s %-7s %-5s %-17s %-28s %s\n", "IUC", "Conway", "type", "topology", "user marks", verify ? "verify" : "tile");
  for (const auto& g : builtin_groups()) {
    std::string extra;
    if (verify) {
      const GroupCheck c = verify_group(g);
      extra = c.ok ? "ok" : "FAILED: " + (c.failures.empty() ? std::string() : c.failures.front());
      if (!c.ok) ++bad;
    } else {
      extra = g.tiles.front().name + " (" + std::to_string(g.tiles.front().vertices.size()) + " corners)";
    }
    std::printf("%-6s %-7s %-5s %-17s %-28s %s\n", g.iuc.c_str(), g.conway.c_str(),
                g.paper_type ? std::to_string(g.paper_type).c_str() : "-", to_string(g.topology),
                g.marks_string().c_str(), extra.c_str());
  }
  if (verify) std::printf("%d of %zu groups pass\n", static_cast<int>(builtin_groups().size()) - bad, builtin_groups().size());
  return bad ? 2 : 0;
}

struct EmbedArgs {
  std::string mesh, group = "442", group_file, cones = "auto", out;
  bool repair = false, keep_largest = false, force = false;
};

/// CLI flags made from an option table: a text value per option, a count per bool flag.
template <class T>
struct TableFlags {
  const std::vector<OptionSpec<T>>* table = nullptr;
  std::vector<std::string> text;
  std::vector<bool> set;

  void add_to(CLI::App* app, const std::vector<OptionSpec<T>>& t, const std::string& json_prefix = "") {
    table = &t;
    text.assign(t.size(), "");
    set.assign(t.size(), false);
    for (size_t i = 0; i < t.size(); ++i) {
      const auto& s = t[i];
      const bool off = s.flag.rfind("--no-", 0) == 0;
      const std::string help = (off ? "turn off: " : "") + s.help + " [" + s.type + "; JSON " + json_prefix + s.key +
                               ", default " + default_text(s) + "]";
      if (s.is_flag()) {
        app->add_flag_callback(s.flag, [this, i] { set[i] = true; }, help);
      } else {
        auto* opt = app->add_option(s.flag, text[i], help)->each([this, i](const std::string&) { set[i] = true; });
        // A mistyped number is a command-line error (exit 1), like CLI11's own typed options.
        if (s.type == "number" || s.type == "integer")
          opt->check([&s](const std::string& v) {
            try {
              s.parse_text(v);
            } catch (const InputError& e) {
              return std::string(e.what());
            }
            return std::string();
          });
      }
    }
  }
  /// The given flags applied over `o` (bad values: InputError naming the flag and the JSON key).
  void apply(T& o) const {
    for (size_t i = 0; i < table->size(); ++i) {
      if (!set[i]) continue;
      const auto& s = (*table)[i];
      try {
        const nlohmann::json v = s.is_flag() ? nlohmann::json(s.first_flag().rfind("--no-", 0) != 0) : s.parse_text(text[i]);
        s.read(v, o);
      } catch (const InputError& e) {
        throw InputError(s.first_flag() + " (" + s.key + "): " + e.what());
      }
    }
  }
};

int cmd_embed(const EmbedArgs& a, const TableFlags<EmbedOptions>& run_flags, const TableFlags<OutputOptions>& out_flags) {
  EmbedOptions eo;
  run_flags.apply(eo);
  std::string why;
  if (!eo.valid(&why)) throw InputError(why);
  OutputOptions oo;
  out_flags.apply(oo);
  if (!oo.valid(&why)) throw InputError(why);
  OutputFolder folder(a.out, a.force);  // refuses a folder of other files before any work
  const WallpaperGroup g = a.group_file.empty() ? find_group(a.group) : load_group_file(a.group_file);
  PolyMesh p = read_poly_mesh(a.mesh);
  std::vector<int> marks = parse_marks(a.cones);
  RepairLog repair_log;
  if (a.repair) {
    p = repaired(p, a.keep_largest, &repair_log);
    marks = marks_after_repair(marks, repair_log);
  }
  {
    // Every group needs a clean mesh (check_topology); naming the file and all problems here.
    const MeshReport rep = make_report(p);
    if (!rep.clean()) throw MeshError(problems_line(a.mesh, rep, a.repair));
  }
  const TriMesh m = to_trimesh(p);
  if (marks.empty() && !g.marks().empty()) {
    check_topology(m, g);
    marks = suggest_marks(m, g);
  }
  const EmbedResult r = embed(m, g, marks, eo);
  nlohmann::json extra = {{"mesh", a.mesh}, {"marks", marks}};  // the options are in the result's record
  if (a.repair) extra["repairs"] = repair_log.actions;  // marks are ids of the repaired mesh then
  write_embedding_outputs(folder.path(), m, g, r, eo, oo, extra);
  if (!folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
  folder.commit();
  std::printf("%s -> %s: %s\n", a.mesh.c_str(), a.out.c_str(), r.brief_report().c_str());
  if (!r.usable()) {
    std::fprintf(stderr, "orbifold: result not usable: %s\n", r.message.c_str());
    return 4;
  }
  return 0;
}

int cmd_run(const std::string& file, std::string out, const std::vector<std::string>& sets, bool force) {
  const auto e = load_experiment(file, sets);
  if (out.empty()) out = "results/" + e->name();
  RunExperimentOptions ro;
  ro.force = force;
  const ExperimentSummary s = run_experiment(*e, out, ro);
  std::printf("experiment %s: %zu runs, %d usable, results in %s\n", e->name().c_str(), s.runs.size(), s.usable_runs(),
              s.out_dir.c_str());
  const auto failed = s.failed_runs();
  if (!failed.empty()) {
    std::string names;
    for (const auto& r : s.runs)
      if (r.exit_code != 0) names += (names.empty() ? "" : ", ") + r.name + " (" + r.status + ")";
    std::fprintf(stderr, "orbifold: %zu of %zu runs failed: %s; see their summary.json\n", failed.size(), s.runs.size(),
                 names.c_str());
  }
  return s.exit_code();
}

/// `orbifold measure [MESH] UV.obj --out DIR`: with one file, its own v lines are the 3D mesh;
/// with two, the first is the mesh (unless it is the same file as the second).
int cmd_measure(const std::vector<std::string>& files, const std::string& out, bool force) {
  if (files.empty() || files.size() > 2) throw InputError("measure: expected [MESH] UV.obj");
  const std::string& uv_path = files.back();
  std::error_code ec;
  const bool own = files.size() == 1 || std::filesystem::equivalent(files.front(), uv_path, ec);
  OutputFolder folder(out, force);  // refuses a folder of other files before any work
  const UvObj layout = read_uv_obj(uv_path);
  TriMesh mesh;
  if (!own) mesh = read_mesh(files.front());
  const LayoutMeasurement m = measure_uv_layout(own ? nullptr : &mesh, layout);
  write_measure_outputs(folder.path(), m, layout,
                        {{"mesh", own ? uv_path : files.front()}, {"uv", uv_path}, {"geometry_from", own ? "uv_obj" : "mesh"}});
  if (!folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
  folder.commit();
  std::printf("%s -> %s: %d faces, %d flipped; conformal distortion area-weighted mean %.6g, median %.6g, p95 %.6g, max %.6g\n",
              uv_path.c_str(), out.c_str(), m.conformal.count + m.conformal.nonfinite, m.flipped_faces,
              m.conformal.weighted_mean, m.conformal.median, m.conformal.p95, m.conformal.max);
  if (m.flipped_faces > 0)
    std::fprintf(stderr, "orbifold: the layout has %d flipped faces (status flipped-faces); measures written\n",
                 m.flipped_faces);
  return 0;
}

/// The option tables as the README's markdown list (`orbifold options`).
int cmd_options() {
  std::printf("| JSON key | `embed` flag | type | default | what |\n|---|---|---|---|---|\n");
  auto cell = [](std::string t) {
    for (size_t i = 0; (i = t.find('|', i)) != std::string::npos; i += 2) t.insert(i, "\\");
    return t;
  };
  auto row = [&](const std::string& key, const auto& s) {
    std::printf("| `%s` | `%s` | %s | `%s` | %s |\n", key.c_str(), s.first_flag().c_str(), cell(s.type).c_str(),
                default_text(s).c_str(), cell(s.help).c_str());
  };
  for (const auto& s : run_option_table()) row(s.key, s);
  for (const auto& s : output_option_table()) row("outputs." + s.key, s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);  // re-executes once with allocator tunables (process_tuning.h)
  CLI::App app{"orbifold: Tutte embeddings onto the 17 Euclidean orbifolds (version " + version_string() + ")"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version_string() + " (" + git_revision() + ")");

  std::string info_mesh;
  bool info_json = false;
  auto* info = app.add_subcommand("info", "Print the mesh report (topology, manifoldness, problems)");
  info->add_option("mesh", info_mesh, "mesh file (OBJ, OFF, PLY)")->required();
  info->add_flag("--json", info_json, "print JSON");
  bool info_repair = false, info_largest = false;
  auto* info_rep = info->add_flag("--repair", info_repair,
                                  "report on the mesh after the safe repairs (weld duplicates, drop unreferenced "
                                  "vertices, triangulate, orient); each repair is printed on stderr");
  info->add_flag("--keep-largest-component", info_largest, "with --repair: also keep only the largest component")
      ->needs(info_rep);

  bool groups_json = false, groups_verify = false;
  auto* groups = app.add_subcommand("groups", "List the 17 wallpaper groups and what each needs");
  groups->add_flag("--json", groups_json, "export the group table as JSON");
  groups->add_flag("--verify", groups_verify, "check every built-in group's tile data");

  EmbedArgs ea;
  auto* emb = app.add_subcommand("embed", "Embed a mesh onto an orbifold");
  emb->add_option("mesh", ea.mesh, "mesh file (OBJ, OFF, PLY)")->required();
  emb->add_option("--group,-g", ea.group, "group: Conway (442, *442), IUC (p4) or paper type (type1..type4)");
  emb->add_option("--group-file", ea.group_file, "a group JSON file instead of a built-in group");
  emb->add_option("--cones,--marks,-c", ea.cones, "marked vertex ids (0-based, Conway order), or auto");
  TableFlags<EmbedOptions> run_flags;
  run_flags.add_to(emb, run_option_table());
  TableFlags<OutputOptions> out_flags;
  out_flags.add_to(emb, output_option_table(), "outputs.");
  auto* emb_rep = emb->add_flag("--repair", ea.repair,
                                "repair first (weld duplicates, drop unreferenced vertices, triangulate, orient); "
                                "each repair is printed on stderr");
  emb->add_flag("--keep-largest-component", ea.keep_largest, "with --repair: also keep only the largest component")
      ->needs(emb_rep);
  emb->add_option("--out,-o", ea.out, "output folder")->required();
  emb->add_flag("--force", ea.force,
                "write into a non-empty folder orbifold did not write (its other files are never touched)");

  std::string run_file, run_out;
  std::vector<std::string> run_sets;
  bool run_force = false;
  auto* run = app.add_subcommand("run", "Run a JSON experiment file");
  run->add_option("file", run_file, "experiment JSON")->required();
  run->add_option("--out,-o", run_out, "output folder (default results/<name>)");
  run->add_option("--set", run_sets, "override a key of the file by its path, e.g. runs.0.weights=mvc (repeatable)");
  run->add_flag("--force", run_force,
                "write into a non-empty folder orbifold did not write (its other files are never touched)");

  std::vector<std::string> measure_files;
  std::string measure_out;
  bool measure_force = false;
  auto* meas = app.add_subcommand("measure", "Score a UV layout OBJ (vt + f v/vt, any tool's) with the distortion measures");
  meas->add_option("files", measure_files,
                   "[MESH] UV.obj: the 3D mesh (faces in the OBJ's order) and the layout; without MESH the OBJ's "
                   "own v lines")
      ->required()
      ->expected(1, 2);
  meas->add_option("--out,-o", measure_out, "output folder")->required();
  meas->add_flag("--force", measure_force,
                 "write into a non-empty folder orbifold did not write (its other files are never touched)");

  auto* opts = app.add_subcommand("options", "Print every run and output option (JSON key, flag, type, default) as markdown");

  std::string gen_name, gen_out;
  std::vector<std::string> gen_params;
  auto* gen = app.add_subcommand("generate", "Write a generated mesh to a file");
  gen->add_option("name", gen_name, "generator name")->required();
  gen->add_option("--param,-p", gen_params, "key=value parameters");
  gen->add_option("--out,-o", gen_out, "output mesh file")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 1;
  }
  try {
    if (*info) return cmd_info(info_mesh, info_json, info_repair, info_largest);
    if (*groups) return cmd_groups(groups_json, groups_verify);
    if (*emb) return cmd_embed(ea, run_flags, out_flags);
    if (*run) return cmd_run(run_file, run_out, run_sets, run_force);
    if (*meas) return cmd_measure(measure_files, measure_out, measure_force);
    if (*opts) return cmd_options();
    if (*gen) {
      std::map<std::string, double> params;
      for (const auto& kv : gen_params) {
        const auto eq = kv.find('=');
        if (eq == std::string::npos) throw InputError("--param: expected key=value, found '" + kv + "'");
        try {
          params[kv.substr(0, eq)] = std::stod(kv.substr(eq + 1));
        } catch (...) {
          throw InputError("--param " + kv + ": value is not a number");
        }
      }
      write_mesh(gen_out, make_generated(gen_name, params));
      return 0;
    }
  } catch (const InternalError& e) {
    std::fprintf(stderr, "orbifold: %s\n", e.what());
    return 5;
  } catch (const SolverError& e) {
    std::fprintf(stderr, "orbifold: solver error: %s\n", e.what());
    return 3;
  } catch (const Error& e) {
    std::fprintf(stderr, "orbifold: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "orbifold: out of memory\n");
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orbifold: internal error: %s\n", e.what());
    return 5;
  }
  return 1;
}
