// `orbifold cetm`: CETM (analysis/cetm.h) beside the orbifold-Tutte embedding of the same mesh,
// group and marks, on the same cut disk: both maps, their distortion, time and CETM's iterations.
#include "verb.h"
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include "cli_common.h"
#include "orbifold/analysis/cetm.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/experiments/output_folder.h"
#include "orbifold/experiments/outputs.h"

namespace orb::cli {
namespace {

struct CetmArgs {
  std::string mesh, group = "2222", cones = "auto", out, minimizer = "newton";
  int max_iterations = CetmOptions{}.max_iterations;
  double angle_tolerance = CetmOptions{}.angle_tolerance;
  bool force = false;
};

int cmd_cetm(const CetmArgs& a) {
  CetmOptions co;
  co.minimizer = cetm_minimizer_from_string(a.minimizer);
  co.max_iterations = a.max_iterations;
  co.angle_tolerance = a.angle_tolerance;
  std::string why;
  if (!co.valid(&why)) throw InputError(why);
  const WallpaperGroup& g = find_group(a.group);
  if (!cetm_supports(g, &why)) throw InputError(why);
  OutputFolder folder(a.out, a.force);  // refuses a folder of other files before any work
  const TriMesh m = read_mesh(a.mesh);
  std::vector<int> marks = parse_marks(a.cones);
  if (marks.empty() && !g.marks().empty()) {
    check_topology(m, g);
    marks = suggest_marks(m, g);
  }
  const EmbedOptions eo;  // cotan weights, the defaults
  const EmbedResult e = embed(m, g, marks, eo);
  const TriMesh& used = e.mesh(m);
  const CetmResult c = cetm_on_cut(used, g, e.cut, co);
  OutputOptions oo;
  oo.svg = false;
  write_embedding_outputs(folder.path() + "/orbifold", m, g, e, eo, oo, {{"mesh", a.mesh}, {"marks", marks}});
  std::filesystem::create_directories(folder.path() + "/cetm");
  const TriMesh disk = to_trimesh(c.cut.cut, used);
  write_obj(folder.path() + "/cetm/embedding.obj", disk, &c.uv);
  nlohmann::json s = {{"mesh", a.mesh}, {"group", g.conway}, {"marks", marks}, {"cetm", c.to_json()},
                      {"orbifold", {{"status", to_string(e.status)},
                                    {"distortion", {{"area_weighted_mean", e.distortion_mean}, {"max", e.distortion_max}}},
                                    {"flipped_faces", e.flipped_faces},
                                    {"seconds", e.times.total},
                                    {"solver", e.solver}}},
                      {"time_ratio_cetm_to_orbifold", c.times.total / std::max(e.times.total, 1e-12)}};
  {
    std::ofstream f(folder.path() + "/summary.json");
    f << s.dump(2) << "\n";
    std::ofstream csv(folder.path() + "/compare.csv");
    csv.precision(10);
    csv << "method,status,seconds,iterations,mean_K,max_K,flips,max_angle_error,violated_faces\n";
    csv << "orbifold," << to_string(e.status) << "," << e.times.total << ",1," << e.distortion_mean << ","
        << e.distortion_max << "," << e.flipped_faces << ",0,0\n";
    csv << "cetm-" << c.minimizer << "," << to_string(c.status) << "," << c.times.total << "," << c.iterations << ","
        << c.distortion_mean << "," << c.distortion_max << "," << c.flipped_faces << "," << c.max_angle_error << ","
        << c.violated_faces.size() << "\n";
    if (!f || !csv) throw IOError(folder.path() + ": cannot write summary.json / compare.csv");
  }
  if (!folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
  folder.commit();
  std::printf("%s -> %s\n  %s\n  %s\n", a.mesh.c_str(), a.out.c_str(), e.brief_report().c_str(),
              c.brief_report().c_str());
  if (!c.usable()) {
    std::fprintf(stderr, "orbifold: CETM result not usable: %s\n", c.message.c_str());
    return 4;
  }
  return e.usable() ? 0 : 4;
}

}  // namespace

Verb cetm_verb(CLI::App& app) {
  auto a = std::make_shared<CetmArgs>();
  auto* c = app.add_subcommand("cetm", "CETM (Springborn et al. 2008) beside the orbifold embedding, same marks and cut");
  c->add_option("mesh", a->mesh, "mesh file (OBJ, OFF, PLY)")->required();
  c->add_option("--group,-g", a->group, "group (Conway, IUC or paper type); default 2222 (the paper's Fig. 12)");
  c->add_option("--cones,--marks,-c", a->cones, "marked vertex ids (0-based, Conway order), or auto");
  c->add_option("--cetm-solver", a->minimizer, "newton | ceres");
  c->add_option("--max-iterations", a->max_iterations, "Newton steps / Ceres iterations");
  c->add_option("--angle-tolerance", a->angle_tolerance, "converged at this max |angle sum - target| (radians)");
  c->add_option("--out,-o", a->out, "output folder")->required();
  add_force_flag(c, a->force);
  return {c, [a] { return cmd_cetm(*a); }};
}

}  // namespace orb::cli
