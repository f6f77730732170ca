// `orbifold quads`: a quad mesh from the integer iso-lines of a 2222 / 442 embedding.
#include "verb.h"
#include <cstdio>
#include <memory>
#include "cli_common.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/quad_outputs.h"

namespace orb::cli {
namespace {

struct QuadArgs {
  std::string mesh, group = "2222", cones = "auto", out;
  int resolution = 8;
  PictureFlags pictures;
  bool force = false, quiet = false;
  TableFlags<EmbedOptions> run_flags;
};

int cmd_quads(const QuadArgs& a) {
  ProgressReporter progress(progress_options(a.quiet));  // stages of the embeddings inside
  ProgressScope scope(&progress);
  EmbedOptions eo;
  a.run_flags.apply(eo);
  std::string why;
  if (!eo.valid(&why)) throw InputError(why);
  QuadMeshOptions qo;
  qo.resolution = a.resolution;
  if (!qo.valid(&why)) throw InputError("--resolution: " + why);
  const WallpaperGroup& g = find_group(a.group);
  if (g.conway != "2222" && g.conway != "442") throw InputError("--group: quads need 2222 or 442, found " + a.group);
  const OutputOptions outputs = a.pictures.outputs();
  OutputFolder folder(a.out, a.force);  // refuses a folder of other files before any work
  const TriMesh m = read_clean_mesh(a.mesh);
  const std::vector<int> marks = marks_or_suggested(a.cones, m, g);
  const MappedSurface s = embed_for_map(m, g, marks, eo);
  const QuadMeshResult q = extract_quads(s, g, qo);
  write_quad_outputs(folder.path(), s, q, qo, outputs, {{"mesh", a.mesh}, {"marks", marks}});
  commit_with_notice(folder);
  progress.finish("wall");
  const int chi = m.num_vertices() - EdgeTopology(m).num_edges() + m.num_faces();
  const std::string st = quad_status(q, chi, &why);
  std::printf("%s -> %s: %d quads, %d vertices, Euler characteristic %d, %d inverted, %d irregular off the marks: %s\n",
              a.mesh.c_str(), a.out.c_str(), static_cast<int>(q.quads.size()), static_cast<int>(q.V.rows()),
              q.euler_characteristic, q.inverted_quads, q.irregular_vertices, st.c_str());
  if (!s.embedding.usable() || st != "ok") {
    std::fprintf(stderr, "orbifold: not a usable quad mesh: %s%s\n", why.c_str(),
                 s.embedding.usable() ? "" : (" (embedding: " + s.embedding.message + ")").c_str());
    return 4;
  }
  return 0;
}

}  // namespace

Verb quads_verb(CLI::App& app) {
  auto a = std::make_shared<QuadArgs>();
  auto* c = app.add_subcommand("quads", "Quad mesh from the integer grid lines of a 2222 / 442 embedding (cones on grid points)");
  c->add_option("mesh", a->mesh, "mesh file (sphere topology)")->required();
  c->add_option("--group,-g", a->group, "2222 or 442");
  c->add_option("--cones,--marks,-c", a->cones, "marked vertex ids (0-based, Conway order), or auto");
  c->add_option("--resolution,-n", a->resolution, "grid cells per tile unit");
  a->pictures.add_to(c, "quads.png, quads_plane.png", "quads.png");
  a->run_flags.add_to(c, run_option_table());
  c->add_option("--out,-o", a->out, "output folder")->required();
  add_force_flag(c, a->force);
  add_quiet_flag(c, a->quiet);
  return {c, [a] { return cmd_quads(*a); }};
}

}  // namespace orb::cli
