#include "orbifold/embeddings/tutte_fixed_boundary.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include "orbifold/core/errors.h"
#include "orbifold/core/linear_solver.h"
#include "orbifold/core/report.h"
#include "orbifold/embeddings/frames.h"
#include "orbifold/embeddings/glued_system.h"
#include "orbifold/embeddings/measure.h"

namespace orb {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr NameEntry<BoundaryShape> kShapeNames[] = {{BoundaryShape::Circle, "circle"}, {BoundaryShape::Square, "square"}};
constexpr double kPi = 3.14159265358979323846;

/// Point at arc-length fraction t in [0, 1) of the boundary curve, CCW: the unit circle from
/// angle 0, or the square [-1, 1]^2 from its corner (-1, -1).
Eigen::Vector2d boundary_point(BoundaryShape b, double t) {
  if (b == BoundaryShape::Circle) return {std::cos(2 * kPi * t), std::sin(2 * kPi * t)};
  // Square [-1, 1]^2 CCW from the corner (-1, -1): bottom, right, top, left side.
  const double s = 4 * t;
  const int side = std::min(3, static_cast<int>(std::floor(s)));
  const double u = 2 * (s - side) - 1;  // -1 .. 1 along the side
  switch (side) {
    case 0: return {u, -1};
    case 1: return {1, u};
    case 2: return {-u, 1};
    default: return {-1, -u};
  }
}
/// Curve parameter in [0, 1) of every loop vertex (loop order): arc length over the whole loop,
/// or with corners, corner k at k/4 and arc length in between. Rotates `loop` to start at the
/// first corner. Throws InputError for corners off the loop or out of the loop's order.
std::vector<double> boundary_parameters(const TriMesh& mesh, std::vector<int>& loop, const std::vector<int>& corners) {
  const size_t n = loop.size();
  auto len = [&](size_t i) { return (mesh.V.row(loop[(i + 1) % n]) - mesh.V.row(loop[i])).norm(); };
  std::vector<double> t(n, 0.0);
  if (corners.empty()) {
    std::vector<double> s(n + 1, 0.0);
    for (size_t i = 0; i < n; ++i) s[i + 1] = s[i] + len(i);
    for (size_t i = 0; i < n; ++i) t[i] = s[i] / s.back();
    return t;
  }
  std::vector<size_t> at;
  for (int c : corners) {
    const auto it = std::find(loop.begin(), loop.end(), c);
    if (it == loop.end())
      throw InputError("square corner " + std::to_string(c) + " is not a boundary vertex of the disk");
    at.push_back(static_cast<size_t>(it - loop.begin()));
  }
  const size_t shift = at[0];
  std::rotate(loop.begin(), loop.begin() + static_cast<std::ptrdiff_t>(shift), loop.end());
  for (size_t& a : at) a = (a + n - shift) % n;
  for (size_t k = 1; k < 4; ++k)
    if (at[k] <= at[k - 1])
      throw InputError("square corners " + std::to_string(corners[0]) + ", " + std::to_string(corners[1]) + ", " +
                       std::to_string(corners[2]) + ", " + std::to_string(corners[3]) +
                       " are not in the boundary loop's order (interior on the left)");
  for (size_t k = 0; k < 4; ++k) {
    const size_t b = at[k], e = k + 1 < 4 ? at[k + 1] : n;
    double total = 0;
    for (size_t i = b; i < e; ++i) total += len(i);
    double run = 0;
    for (size_t i = b; i < e; ++i) {
      t[i] = (k + (total > 0 ? run / total : 0.0)) / 4.0;
      run += len(i);
    }
  }
  return t;
}
}  // namespace

ORB_DEFINE_NAME_TABLE(BoundaryShape, "boundary shape", kShapeNames, all_boundary_shapes)
BoundaryShape boundary_shape_from_string(const std::string& s) { return value_of<BoundaryShape>(s); }

bool TutteOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (!(max_residual > 0) || !std::isfinite(max_residual)) return fail("max_residual must be a positive number");
  if (!square_corners.empty()) {
    if (boundary != BoundaryShape::Square) return fail("square_corners are only used with the square boundary");
    if (square_corners.size() != 4)
      return fail("square_corners: expected 4 boundary vertices, found " + std::to_string(square_corners.size()));
    for (size_t i = 0; i < 4; ++i) {
      if (square_corners[i] < 0) return fail("square_corners: negative vertex id " + std::to_string(square_corners[i]));
      for (size_t j = 0; j < i; ++j)
        if (square_corners[i] == square_corners[j])
          return fail("square_corners: vertex " + std::to_string(square_corners[i]) + " given twice");
    }
  }
  if (weights == WeightType::MeanValue && needs_symmetric(solver))
    return fail(std::string("mean-value weights give a non-symmetric system; solver '") + to_string(solver) +
                "' needs a symmetric one (use umfpack, eigen-lu or auto)");
  return linear_solver_options(true).valid(why);
}

LinearSystemSolverOptions TutteOptions::linear_solver_options(bool symmetric) const {
  return linear_solver_options_of(*this, symmetric);
}

nlohmann::json to_json(const TutteOptions& o) {
  return {{"weights", to_string(o.weights)},         {"negative_weights", to_string(o.negative_weights)},
          {"boundary", to_string(o.boundary)},       {"solver", to_string(o.solver)},
          {"cg_tolerance", o.cg_tolerance},          {"amg_min_unknowns", o.amg_min_unknowns},
          {"ordering", to_string(o.ordering)},       {"memory_budget_mb", o.memory_budget_mb},
          {"max_residual", o.max_residual},          {"square_corners", o.square_corners}};
}

std::vector<int> disk_boundary_loop(const TriMesh& mesh) {
  const MeshReport rep = make_report(mesh);
  require_clean(rep, "mesh");
  if (rep.surface != SurfaceType::Disk)
    throw MeshError("fixed-boundary Tutte needs a disk, but this mesh is " + rep.topology_string());
  const EdgeTopology topo(mesh);
  // next[a] = b for every boundary side a -> b in its face's order (interior on the left).
  std::vector<int> next(mesh.num_vertices(), -1);
  int start = -1, count = 0;
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int s = 0; s < 3; ++s) {
      if (!topo.is_boundary(topo.face_edge[3 * f + s])) continue;
      const int a = mesh.F(f, s), b = mesh.F(f, (s + 1) % 3);
      ORB_ASSERT(next[a] < 0, "boundary vertex with two outgoing boundary sides on a clean disk");
      next[a] = b;
      if (start < 0) start = a;
      ++count;
    }
  std::vector<int> loop;
  for (int v = start; loop.empty() || v != start; v = next[v]) {
    ORB_ASSERT(v >= 0 && static_cast<int>(loop.size()) < count, "boundary loop does not close");
    loop.push_back(v);
  }
  ORB_ASSERT(static_cast<int>(loop.size()) == count, "a clean disk has one boundary loop");
  return loop;
}

ParameterizationResult tutte_fixed_boundary(const TriMesh& mesh, const TutteOptions& opt) {
  std::string why;
  if (!opt.valid(&why)) throw InputError("invalid Tutte options: " + why);
  ParameterizationResult r;
  r.method = "tutte-fixed-boundary";
  r.options = to_json(opt);
  auto t0 = Clock::now();
  std::vector<int> loop = disk_boundary_loop(mesh);
  const EdgeTopology topo(mesh);
  r.times.validate = seconds_since(t0);

  // Boundary by arc length of the 3D loop.
  t0 = Clock::now();
  const int nv = mesh.num_vertices();
  std::vector<char> pinned(nv, 0);
  RowMat2d pos = RowMat2d::Zero(nv, 2);
  const std::vector<double> t = boundary_parameters(mesh, loop, opt.square_corners);
  for (size_t i = 0; i < loop.size(); ++i) {
    pinned[loop[i]] = 1;
    pos.row(loop[i]) = boundary_point(opt.boundary, t[i]).transpose();
  }
  const ConstraintFrames fr = pinned_frames(pinned, pos);
  const CopyMaps copies = identity_copy_maps(fr);
  const std::vector<int> corners = identity_corner_copies(mesh);
  WeightStats ws;
  const FaceWeights W = compute_face_weights(mesh, topo, opt.weights, opt.negative_weights, &ws);
  const bool symmetric = is_symmetric(opt.weights) && !ws.fell_back_to_mvc;
  r.times.weights = seconds_since(t0);

  t0 = Clock::now();
  const GluedEquations eq{topo, W, corners};
  LinearSystem sys = assemble_glued_matrix(eq, fr, copies, choose_glued_form(fr, copies, true, false));
  const Eigen::VectorXd rhs = assemble_glued_rhs(eq, fr, copies);
  r.times.assemble = seconds_since(t0);
  LinearSystemSolver solver;
  solver.setup(std::move(sys), opt.linear_solver_options(symmetric), &r.times.analyze, &r.times.factorize);
  t0 = Clock::now();
  const Eigen::VectorXd z = solver.solve(rhs);
  r.uv = reconstruct_copies(fr, copies, z);
  r.times.solve = seconds_since(t0);
  r.unknowns = fr.n;
  r.solver = solver.description();
  r.solver_iterations = solver.iterations();
  r.solver_residual = solver.residual();

  t0 = Clock::now();
  r.uv_faces = mesh.F;
  const double diam = 2.0 * (opt.boundary == BoundaryShape::Square ? std::sqrt(2.0) : 1.0);
  r.harmonic_residual = glued_harmonic_residual(eq, fr, copies.A, copies.vertex, r.uv, diam);
  const FaceOrientation o = face_orientation(mesh.F, r.uv, diam);
  r.flipped_faces = o.flipped;
  r.degenerate_faces = o.degenerate;
  r.collapsed_faces = o.collapsed;
  const FaceDistortion d = face_conformal_distortion(mesh.V, mesh.F, r.uv, mesh.F);
  r.distortion = d.per_face;
  r.distortion_mean = d.mean;
  r.distortion_max = d.max;
  r.times.measure = seconds_since(t0);
  r.times.total = r.times.sum();

  std::ostringstream msg;
  if (!(r.harmonic_residual <= opt.max_residual) || !r.uv.allFinite()) {
    r.status = MapStatus::InaccurateSolve;
    msg << "residual too large (harmonic " << r.harmonic_residual << "): the result is not usable";
  } else {
    MapQualityInput q;
    q.V = &mesh.V;
    q.F3 = &mesh.F;
    const FaceVerdict v = face_verdict(o, r.distortion, q);
    r.status = v.status;
    r.findings = v.findings;
    msg << v.message;
    if (r.flipped_faces + r.degenerate_faces > 0 && ws.negative_edges > 0 && opt.negative_weights == NegativeWeightPolicy::Keep)
      msg << " (negative cotan weights were kept)";
  }
  r.message = msg.str();
  return r;
}

}  // namespace orb
