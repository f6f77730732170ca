#include "orbifold/analysis/cetm.h"
#include <chrono>
#include <sstream>
#include "orbifold/analysis/cetm_energy.h"
#include "orbifold/analysis/cetm_layout.h"
#include "orbifold/analysis/cetm_minimize.h"
#include "orbifold/analysis/cetm_targets.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/refine.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/measure.h"

namespace orb {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string face_list(const std::vector<int>& faces, size_t most = 20) {
  std::ostringstream s;
  for (size_t i = 0; i < faces.size() && i < most; ++i) s << (i ? ", " : "") << faces[i];
  if (faces.size() > most) s << ", ... (" << faces.size() << " in all)";
  return s.str();
}

}  // namespace

bool cetm_supports(const WallpaperGroup& group, std::string* why) {
  bool glide = false, cone = false;
  for (const Tile& t : group.tiles)
    for (const TileSide& s : t.sides) glide = glide || (s.kind == SideKind::Paired && s.g.det() < 0);
  for (const Role& r : group.roles) cone = cone || r.kind == RoleKind::Cone;
  if (glide && !cone) {
    if (why)
      *why = "CETM does not support group " + group.conway + " (" + group.iuc +
             "): its tile pairs sides by glide reflections and no cone fixes the glide axes, so the flat metric puts "
             "the cut's base point elsewhere relative to the axes than the tile does and the layout cannot meet the "
             "tile's side maps";
    return false;
  }
  return true;
}

namespace {

void check_options(const WallpaperGroup& group, const CetmOptions& opt) {
  std::string why;
  if (!opt.valid(&why)) throw InputError("CETM options: " + why);
  if (!cetm_supports(group, &why)) throw InputError(why);
}

/// Solve, lay out and measure on the cut mesh of r.cut (mesh: the mesh it was cut from).
void solve_on_cut(const TriMesh& mesh, const WallpaperGroup& group, const CetmOptions& opt, CetmResult& r) {
  auto t0 = Clock::now();
  const EdgeTopology topo(mesh);
  r.target = cetm_target_angles(mesh, topo, group, r.cut);
  const CetmProblem problem = cetm_problem(mesh, r.target);
  r.times.assemble = since(t0);
  const CetmMinimization m = cetm_minimize(problem, opt, 0);
  r.times.solve = m.seconds;
  r.u = m.u;
  r.converged = m.converged;
  r.iterations = m.iterations;
  r.halvings = m.halvings;
  r.regularized = m.regularized;
  r.symbolic_reused = m.symbolic_reused;
  r.factor_seconds = m.factor_seconds;
  r.max_angle_error = m.max_angle_error;
  r.energy = m.energy;
  r.error_history = m.error_history;
  r.violated_faces = m.violated;
  r.solver = m.solver;
  r.solver_iterations = m.iterations;
  r.harmonic_residual = m.max_angle_error;
  r.unknowns = mesh.num_vertices() - 1;
  t0 = Clock::now();
  const CetmLayout L = cetm_layout(problem, r.u, r.cut, group);
  r.uv = L.uv;
  r.uv_faces = r.cut.cut.F;
  r.tile = L.tile;
  r.shape_map = L.shape_map;
  r.corner_residual = L.corner_residual;
  r.seam_residual = L.seam_residual;
  r.mirror_residual = L.mirror_residual;
  r.times.shape_fix = since(t0);
  t0 = Clock::now();
  const FaceOrientation o = face_orientation(r.cut.cut.F, r.uv, tile_diameter(r.tile));
  r.flipped_faces = o.flipped;
  r.degenerate_faces = o.degenerate;
  r.collapsed_faces = o.collapsed;
  const FaceDistortion d = face_conformal_distortion(mesh.V, faces_in_mesh_ids(r.cut.cut), r.uv, r.cut.cut.F);
  r.distortion = d.per_face;
  r.distortion_mean = d.mean;
  r.distortion_max = d.max;
  r.times.measure = since(t0);

  std::ostringstream msg;
  msg.precision(3);
  const double layout_res = std::max({r.corner_residual, r.seam_residual, r.mirror_residual});
  if (!r.violated_faces.empty()) {
    r.status = MapStatus::FlippedFaces;
    msg << "the CETM lengths violate the triangle inequality in " << r.violated_faces.size()
        << " faces (no flat metric on this triangulation; laid out flat): " << face_list(r.violated_faces);
  } else if (!r.converged) {
    r.status = MapStatus::InaccurateSolve;
    msg << "CETM did not converge: max angle error " << r.max_angle_error << " > " << opt.angle_tolerance << " ("
        << m.message << ")";
  } else if (!(layout_res <= opt.max_layout_residual)) {
    r.status = MapStatus::InaccurateSolve;
    msg << "the layout misses the tile: residuals corner " << r.corner_residual << ", seam " << r.seam_residual
        << ", mirror " << r.mirror_residual << " (tolerance " << opt.max_layout_residual << ")";
  } else if (r.flipped_faces + r.degenerate_faces > 0) {
    r.status = MapStatus::FlippedFaces;
    msg << r.flipped_faces << " flipped and " << r.degenerate_faces << " zero-area faces in the layout";
  } else if (r.collapsed_faces > 0) {
    r.status = MapStatus::CollapsedFaces;
    msg << r.collapsed_faces << " faces of the layout collapsed below double precision (positive, not flipped)";
  }
  r.message = msg.str();
}

CetmResult fresh_result(const WallpaperGroup& group, const CetmOptions& opt) {
  CetmResult r;
  r.method = "cetm";
  r.options = to_json(opt);
  r.group_conway = group.conway;
  r.minimizer = to_string(opt.minimizer);
  return r;
}

}  // namespace

CetmResult cetm(const TriMesh& input, const WallpaperGroup& group, const std::vector<int>& marks,
                const CetmOptions& opt) {
  check_options(group, opt);
  const auto t_all = Clock::now();
  auto t0 = Clock::now();
  CetmResult r = fresh_result(group, opt);
  TriMesh mesh = input;
  const MeshReport rep = check_topology(mesh, group);
  if (opt.split_boundary_chords && rep.boundary_edges > 0) r.added_vertices = split_boundary_chords(mesh);
  r.times.validate = since(t0);
  t0 = Clock::now();
  {
    const EdgeTopology topo(mesh);
    r.cut = make_orbifold_cut(mesh, topo, group, marks);
  }
  r.times.cut = since(t0);
  solve_on_cut(mesh, group, opt, r);
  if (r.added_vertices > 0) r.refined_mesh = std::move(mesh);
  r.times.total = since(t_all);
  return r;
}

CetmResult cetm_on_cut(const TriMesh& mesh, const WallpaperGroup& group, const OrbifoldCut& cut, const CetmOptions& opt) {
  check_options(group, opt);
  const auto t_all = Clock::now();
  if (cut.cut.F.rows() != mesh.num_faces() || static_cast<int>(cut.kind.size()) != mesh.num_vertices())
    throw InputError("CETM: the cut has " + std::to_string(cut.cut.F.rows()) + " faces and " +
                     std::to_string(cut.kind.size()) + " vertices, the mesh " + std::to_string(mesh.num_faces()) +
                     " and " + std::to_string(mesh.num_vertices()) + ": a cut of another mesh");
  CetmResult r = fresh_result(group, opt);
  r.cut = cut;
  solve_on_cut(mesh, group, opt, r);
  r.times.total = since(t_all);
  return r;
}

std::string CetmResult::brief_report() const {
  std::ostringstream s;
  s.precision(4);
  s << ParameterizationResult::brief_report() << "\n  cetm (" << minimizer << "): "
    << (converged ? "converged" : "not converged") << " in " << iterations << " iterations, max angle error "
    << max_angle_error << ", " << violated_faces.size() << " faces violate the triangle inequality";
  return s.str();
}

nlohmann::json CetmResult::to_json() const {
  nlohmann::json j = ParameterizationResult::to_json();
  j["group"] = group_conway;
  j["cetm"] = {{"minimizer", minimizer},
               {"converged", converged},
               {"iterations", iterations},
               {"line_search_halvings", halvings},
               {"regularized_steps", regularized},
               {"symbolic_reused", symbolic_reused},
               {"factor_seconds", factor_seconds},
               {"max_angle_error", max_angle_error},
               {"energy", energy},
               {"error_history", error_history},
               {"violated_faces", violated_faces},
               {"added_vertices", added_vertices}};
  j["layout"] = {{"corner_residual", corner_residual},
                 {"seam_residual", seam_residual},
                 {"mirror_residual", mirror_residual},
                 {"shape_map", {{shape_map(0, 0), shape_map(0, 1)}, {shape_map(1, 0), shape_map(1, 1)}}},
                 {"tile", tile.name}};
  return j;
}

}  // namespace orb
