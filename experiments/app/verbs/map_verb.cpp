// `orbifold map`: a surface-to-surface map A -> B (and B -> A) through a common orbifold.
#include "verb.h"
#include <cstdio>
#include <memory>
#include "cli_common.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/map_outputs.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/groups/group_json.h"

namespace orb::cli {
namespace {

struct MapArgs {
  std::string a, b, group = "2222", group_file, cones_a = "auto", cones_b = "auto", out;
  double locate_tolerance = SurfaceMapOptions{}.locate_tolerance;
  bool force = false, quiet = false;
  PictureFlags pictures{false, 1600};
  TableFlags<EmbedOptions> run_flags;
};

int cmd_map(const MapArgs& a) {
  ProgressReporter progress(progress_options(a.quiet));  // stages of the embeddings inside
  ProgressScope scope(&progress);
  SurfaceMapOptions so;
  a.run_flags.apply(so.embed);
  so.locate_tolerance = a.locate_tolerance;
  std::string why;
  if (!so.valid(&why)) throw InputError(why);
  const OutputOptions outputs = a.pictures.outputs();
  OutputFolder folder(a.out, a.force);  // refuses a folder of other files before any work
  const WallpaperGroup g = a.group_file.empty() ? find_group(a.group) : load_group_file(a.group_file);
  const TriMesh A = read_clean_mesh(a.a), B = read_clean_mesh(a.b);
  std::vector<int> ma = parse_marks(a.cones_a), mb = parse_marks(a.cones_b);
  const bool automatic = ma.empty() || mb.empty();
  if (ma.empty()) ma = suggest_marks(A, g);
  if (mb.empty()) mb = suggest_marks(B, g);
  const SurfaceMapResult r = compute_surface_map(A, B, g, ma, mb, so);
  write_map_outputs(folder.path(), r, outputs,
                    {{"a", a.a}, {"b", a.b}, {"marks_a", ma}, {"marks_b", mb}, {"marks_chosen_automatically", automatic}});
  commit_with_notice(folder);
  progress.finish("wall");
  std::printf("%s -> %s via %s -> %s: %s; located %d/%d and %d/%d vertices exactly once; round trip a-b-a median %.3g max %.3g "
              "(of the diagonal); conformal distortion of A -> B area-weighted mean %.4g; %.2f s\n",
              a.a.c_str(), a.b.c_str(), g.conway.c_str(), a.out.c_str(), to_string(r.status),
              A.num_vertices() - r.a_to_b.not_located - r.a_to_b.multiply_located, A.num_vertices(),
              B.num_vertices() - r.b_to_a.not_located - r.b_to_a.multiply_located, B.num_vertices(),
              r.round_trip_a.median, r.round_trip_a.max, measure_stats(r.distortion.of("conformal"), r.distortion.area3d).weighted_mean,
              r.seconds_total);
  if (automatic) std::fprintf(stderr, "orbifold: marks chosen automatically on each mesh (they need not correspond)\n");
  if (r.status != MapStatus::Ok) {
    std::fprintf(stderr, "orbifold: map not usable: %s\n", r.message.c_str());
    return 4;
  }
  return 0;
}

}  // namespace

Verb map_verb(CLI::App& app) {
  auto a = std::make_shared<MapArgs>();
  auto* c = app.add_subcommand("map", "Map surface A onto surface B (and back) through a common orbifold, marks on marks");
  c->add_option("a", a->a, "mesh A (OBJ, OFF, PLY)")->required();
  c->add_option("b", a->b, "mesh B (same topology)")->required();
  c->add_option("--group,-g", a->group, "group (default 2222, the paper's type iv with four marks)");
  c->add_option("--group-file", a->group_file, "a group JSON file instead of a built-in group");
  c->add_option("--cones-a", a->cones_a, "marks on A (0-based, Conway order), or auto");
  c->add_option("--cones-b", a->cones_b, "the corresponding marks on B, or auto");
  c->add_option("--locate-tolerance", a->locate_tolerance, "barycentric slack of point location");
  a->pictures.add_to(c, "transfer.png", "transfer.png");
  a->run_flags.add_to(c, run_option_table());
  c->add_option("--out,-o", a->out, "output folder")->required();
  add_force_flag(c, a->force);
  add_quiet_flag(c, a->quiet);
  return {c, [a] { return cmd_map(*a); }};
}

}  // namespace orb::cli
