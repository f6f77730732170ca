// `orbifold embed`: one mesh onto one orbifold, with the output folder of the default outputs.
#include "verb.h"
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include "cli_common.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/early_pictures.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/outputs.h"
#include "orbifold/groups/group_json.h"

namespace orb::cli {
namespace {

struct EmbedArgs {
  std::string mesh, group = "442", group_file, cones = "auto", out;
  bool repair = false, keep_largest = false, force = false, quiet = false;
  TableFlags<EmbedOptions> run_flags;
  TableFlags<OutputOptions> out_flags;
};

/// What the "total" line names inside the wall time: the library's own total and its solve.
std::string inside_total(const EmbedResult& r) {
  char b[160];
  std::snprintf(b, sizeof b, "wall (embedding %.2f s, of which factor+solve %.2f s; the rest: reading, cones, outputs)",
                r.times.total, r.times.analyze + r.times.factorize + r.times.solve);
  return b;
}

int cmd_embed(const EmbedArgs& a) {
  ProgressReporter progress(progress_options(a.quiet));  // its clock starts the "total"
  ProgressScope scope(&progress);
  EmbedOptions eo;
  a.run_flags.apply(eo);
  std::string why;
  if (!eo.valid(&why)) throw InputError(why);
  OutputOptions oo;
  a.out_flags.apply(oo);
  if (!oo.valid(&why)) throw InputError(why);
  OutputFolder folder(a.out, a.force);  // refuses a folder of other files before any work
  const WallpaperGroup g = a.group_file.empty() ? find_group(a.group) : load_group_file(a.group_file);
  progress.stage("read");
  PolyMesh p = read_poly_mesh(a.mesh);
  std::vector<int> marks = parse_marks(a.cones);
  RepairLog repair_log;
  if (a.repair) {
    p = repaired(p, a.keep_largest, &repair_log);
    marks = marks_after_repair(marks, repair_log);
  }
  progress.stage("check mesh");
  // Every group needs a clean mesh. The embedding checks it (check_topology); a mesh it refuses
  // is reported here naming the file and all its problems (the report made again only then).
  // Polygons and repaired meshes are reported before any work.
  auto name_the_problems = [&] {
    const MeshReport rep = make_report(p);
    if (!rep.clean()) throw MeshError(problems_line(a.mesh, rep, a.repair));
  };
  bool triangles = true;
  for (int f = 0; f < p.num_faces() && triangles; ++f) triangles = p.face_size(f) == 3;
  if (!triangles || a.repair) name_the_problems();
  const TriMesh m = to_trimesh(p);
  // The pictures begin on another thread once the cut is known (the renders' raster, the font).
  EarlyPictures early_pictures(m, g, oo);
  EmbedResult r;
  try {
    if (marks.empty() && !g.marks().empty()) {
      r = embed(m, g, kSuggestedMarks, eo, early_pictures.hook());  // cones chosen after embed's mesh check
      marks = r.marks;
    } else {
      r = embed(m, g, marks, eo, early_pictures.hook());
    }
  } catch (const MeshError&) {
    name_the_problems();
    throw;
  }
  nlohmann::json extra = {{"mesh", a.mesh}, {"marks", marks}};  // the options are in the result's record
  if (a.repair) extra["repairs"] = repair_log.actions;  // marks are ids of the repaired mesh then
  write_embedding_outputs(folder.path(), m, g, r, eo, oo, extra, &early_pictures);
  if (!folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
  progress.stage("commit");
  folder.commit();
  progress.finish(inside_total(r));
  std::printf("%s -> %s: %s\n", a.mesh.c_str(), a.out.c_str(), r.brief_report().c_str());
  if (!r.usable()) {
    std::fprintf(stderr, "orbifold: result not usable: %s\n", r.message.c_str());
    return 4;
  }
  if (is_warning(r.status)) std::fprintf(stderr, "orbifold: warning (%s): %s\n", to_string(r.status), r.message.c_str());
  return 0;
}

}  // namespace

Verb embed_verb(CLI::App& app) {
  auto a = std::make_shared<EmbedArgs>();
  auto* c = app.add_subcommand("embed", "Embed a mesh onto an orbifold");
  c->add_option("mesh", a->mesh, "mesh file (OBJ, OFF, PLY)")->required();
  c->add_option("--group,-g", a->group, "group: Conway (442, *442), IUC (p4) or paper type (type1..type4)");
  c->add_option("--group-file", a->group_file, "a group JSON file instead of a built-in group");
  c->add_option("--cones,--marks,-c", a->cones, "marked vertex ids (0-based, Conway order), or auto");
  a->run_flags.add_to(c, run_option_table());
  a->out_flags.add_to(c, output_option_table(), "outputs.");
  auto* rep = c->add_flag("--repair", a->repair,
                          "repair first (weld duplicates, drop unreferenced vertices, triangulate, orient); "
                          "each repair is printed on stderr");
  c->add_flag("--keep-largest-component", a->keep_largest, "with --repair: also keep only the largest component")
      ->needs(rep);
  c->add_option("--out,-o", a->out, "output folder")->required();
  add_force_flag(c, a->force);
  add_quiet_flag(c, a->quiet);
  return {c, [a] { return cmd_embed(*a); }};
}

}  // namespace orb::cli
