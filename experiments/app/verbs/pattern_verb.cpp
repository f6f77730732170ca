// `orbifold pattern`: a group-invariant planar pattern pulled back onto a mesh through its embedding.
#include "verb.h"
#include <cstdio>
#include <filesystem>
#include <memory>
#include "cli_common.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/pattern_outputs.h"
#include "orbifold/groups/group_json.h"

namespace orb::cli {
namespace {

struct PatternArgs {
  std::string mesh, group = "442", group_file, cones = "auto", pattern = "squares", out;
  int scale = 4, texture_size = 1024;
  PictureFlags pictures;
  bool force = false, quiet = false;
  TableFlags<EmbedOptions> run_flags;
};

int cmd_pattern(const PatternArgs& a) {
  ProgressReporter progress(progress_options(a.quiet));  // stages of the embeddings inside
  ProgressScope scope(&progress);
  EmbedOptions eo;
  a.run_flags.apply(eo);
  std::string why;
  if (!eo.valid(&why)) throw InputError(why);
  PatternOptions po;
  // A PNG file name means an image motif; otherwise a built-in motif name.
  const bool image = a.pattern.size() > 4 && a.pattern.substr(a.pattern.size() - 4) == ".png";
  po.kind = image ? PatternKind::Image : pattern_kind_from_string(a.pattern);
  if (image) po.image = a.pattern;
  po.scale = a.scale;
  if (!po.valid(&why)) throw InputError("--pattern/--scale: " + why);
  if (a.texture_size < 8 || a.texture_size > 8192)
    throw InputError("--texture-size: expected 8..8192 pixels, found " + std::to_string(a.texture_size));
  const OutputOptions outputs = a.pictures.outputs();
  OutputFolder folder(a.out, a.force);  // refuses a folder of other files before any work
  const WallpaperGroup g = a.group_file.empty() ? find_group(a.group) : load_group_file(a.group_file);
  const TriMesh m = read_clean_mesh(a.mesh);
  const std::vector<int> marks = marks_or_suggested(a.cones, m, g);
  const EmbedResult r = embed(m, g, marks, eo);
  const SymmetricPattern pat(group_frame(g, r.tile), po);
  write_pattern_outputs(folder.path(), r.mesh(m), r, pat, po, a.texture_size, outputs,
                        {{"mesh", a.mesh}, {"marks", marks}});
  commit_with_notice(folder);
  progress.finish("wall");
  std::printf("%s -> %s: %s pattern (scale %d) on %s; %s\n", a.mesh.c_str(), a.out.c_str(), to_string(po.kind), po.scale,
              g.conway.c_str(), r.brief_report().c_str());
  if (!r.usable()) {
    std::fprintf(stderr, "orbifold: embedding not usable (the pattern has seams or folds): %s\n", r.message.c_str());
    return 4;
  }
  return 0;
}

}  // namespace

Verb pattern_verb(CLI::App& app) {
  auto a = std::make_shared<PatternArgs>();
  auto* c = app.add_subcommand("pattern", "Put a pattern invariant under the group on a mesh (textured OBJ, texture, picture)");
  c->add_option("mesh", a->mesh, "mesh file (OBJ, OFF, PLY)")->required();
  c->add_option("--group,-g", a->group, "group: Conway (442, *442), IUC (p4) or paper type");
  c->add_option("--group-file", a->group_file, "a group JSON file instead of a built-in group");
  c->add_option("--cones,--marks,-c", a->cones, "marked vertex ids (0-based, Conway order), or auto");
  c->add_option("--pattern,-p", a->pattern, "stripes, squares, triangles, hexagons, checker, or IMAGE.png (symmetrized over the point group)");
  c->add_option("--scale,-s", a->scale, "motif repeats per lattice period (integer >= 1)");
  c->add_option("--texture-size", a->texture_size, "texture.png side in pixels");
  a->pictures.add_to(c, "render.png, pattern_plane.png", "render.png");
  a->run_flags.add_to(c, run_option_table());
  c->add_option("--out,-o", a->out, "output folder")->required();
  add_force_flag(c, a->force);
  add_quiet_flag(c, a->quiet);
  return {c, [a] { return cmd_pattern(*a); }};
}

}  // namespace orb::cli
