// `orbifold measure`: score any UV layout OBJ (vt + f v/vt) with the distortion measures.
#include "verb.h"
#include <cstdio>
#include <filesystem>
#include <memory>
#include "cli_common.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/core/uv_obj.h"
#include "orbifold/experiments/measure_outputs.h"
#include "orbifold/experiments/output_folder.h"

namespace orb::cli {
namespace {

/// `orbifold measure [MESH] UV.obj --out DIR`: with one file, its own v lines are the 3D mesh;
/// with two, the first is the mesh (unless it is the same file as the second).
int cmd_measure(const std::vector<std::string>& files, const std::string& out, bool force, bool quiet) {
  ProgressReporter progress(progress_options(quiet));
  ProgressScope scope(&progress);
  progress.stage("read");
  if (files.empty() || files.size() > 2) throw InputError("measure: expected [MESH] UV.obj");
  const std::string& uv_path = files.back();
  std::error_code ec;
  const bool own = files.size() == 1 || std::filesystem::equivalent(files.front(), uv_path, ec);
  OutputFolder folder(out, force);  // refuses a folder of other files before any work
  const UvObj layout = read_uv_obj(uv_path);
  TriMesh mesh;
  if (!own) mesh = read_mesh(files.front());
  progress.stage("measure");
  const LayoutMeasurement m = measure_uv_layout(own ? nullptr : &mesh, layout);
  progress.stage("write");
  write_measure_outputs(folder.path(), m, layout,
                        {{"mesh", own ? uv_path : files.front()}, {"uv", uv_path}, {"geometry_from", own ? "uv_obj" : "mesh"}});
  if (!folder.notice().empty()) std::fprintf(stderr, "orbifold: %s\n", folder.notice().c_str());
  folder.commit();
  progress.finish("wall");
  std::printf("%s -> %s: %d faces, %d flipped; conformal distortion area-weighted mean %.6g, median %.6g, p95 %.6g, max %.6g\n",
              uv_path.c_str(), out.c_str(), m.conformal.count + m.conformal.nonfinite, m.flipped_faces,
              m.conformal.weighted_mean, m.conformal.median, m.conformal.p95, m.conformal.max);
  if (m.flipped_faces > 0)
    std::fprintf(stderr, "orbifold: the layout has %d flipped faces (status flipped-faces); measures written\n",
                 m.flipped_faces);
  if (m.collapsed_faces > 0)
    std::fprintf(stderr, "orbifold: warning: the layout has %d faces collapsed below the precision of its coordinates; "
                 "measures written\n", m.collapsed_faces);
  return 0;
}

}  // namespace

Verb measure_verb(CLI::App& app) {
  struct Args {
    std::vector<std::string> files;
    std::string out;
    bool force = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  auto* c = app.add_subcommand("measure", "Score a UV layout OBJ (vt + f v/vt, any tool's) with the distortion measures");
  c->add_option("files", a->files,
                "[MESH] UV.obj: the 3D mesh (faces in the OBJ's order) and the layout; without MESH the OBJ's "
                "own v lines")
      ->required()
      ->expected(1, 2);
  c->add_option("--out,-o", a->out, "output folder")->required();
  add_force_flag(c, a->force);
  add_quiet_flag(c, a->quiet);
  return {c, [a] { return cmd_measure(a->files, a->out, a->force, a->quiet); }};
}

}  // namespace orb::cli
