// The orbifold-Tutte method: normalization, checks, boundary-chord refinement, cut, weights, then
// the shared parts (frames, glued assembly, linear-system solver, measurement, shape fix) and status.
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/auto_marks.h"
#include <Eigen/Dense>
#include <complex>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include "orbifold/core/amg.h"
#include "orbifold/core/distortion.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/refine.h"
#include "orbifold/core/report.h"
#include "orbifold/core/progress.h"
#include "orbifold/embeddings/frames.h"
#include "orbifold/embeddings/glued_system.h"
#include "orbifold/embeddings/map_quality.h"
#include "orbifold/embeddings/measure.h"
#include "orbifold/embeddings/shape_fix.h"

namespace orb {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

const std::vector<EmbedStatus>& all_embed_statuses() { return all_map_statuses(); }

LinearSystemSolverOptions EmbedOptions::linear_solver_options(bool symmetric) const {
  return linear_solver_options_of(*this, symmetric);
}

bool tile_shape_valid(const Eigen::Matrix2d& D, std::string* why) {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (!D.allFinite() || !(D.determinant() > 1e-12) || !(D.determinant() < 1e12))
    return fail("tile_shape must be a finite 2x2 map with a positive determinant in (1e-12, 1e12)");
  const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix2d>(D).singularValues();
  if (!(sv[0] <= kMaxTileAspect * (1 + 1e-9) * sv[1])) {  // (1 + 1e-9): diag(1e4, 1e-4) is at the bound
    std::ostringstream s;
    s << "tile_shape stretches the tile by " << sv[0] / sv[1] << " (ratio of its singular values); at most "
      << kMaxTileAspect << " is accepted: beyond it the UVs lose the precision the seam check needs";
    return fail(s.str());
  }
  return true;
}

bool EmbedOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (!(max_residual > 0) || !std::isfinite(max_residual)) return fail("max_residual must be a positive number");
  if (!linear_solver_options(true).valid(why)) return false;
  if (!tile_shape_valid(tile_shape, why)) return false;
  if (weights == WeightType::MeanValue &&
      needs_symmetric(solver))
    return fail(std::string("mean-value weights give a non-symmetric system; solver '") + to_string(solver) +
                "' needs a symmetric one (use umfpack, eigen-lu or auto)");
  return true;
}

MeshReport check_topology(const TriMesh& mesh, const WallpaperGroup& group) { return check_topology(mesh, group, nullptr); }

MeshReport check_topology(const TriMesh& mesh, const WallpaperGroup& group, EdgeTopology* topology) {
  MeshReport r = make_report(mesh, topology);
  require_clean(r, "mesh");
  if (r.surface != group.topology) {
    std::ostringstream s;
    s << "group " << group.conway << " (" << group.iuc << ") needs a " << to_string(group.topology) << " mesh, but this mesh is ";
    if (r.surface == SurfaceType::Other) s << r.topology_string();
    else s << "a " << to_string(r.surface) << " (" << r.topology_string() << ")";
    throw MeshError(s.str());
  }
  return r;
}

struct OrbifoldSolver::Impl {
  TriMesh mesh;
  WallpaperGroup group;
  EmbedOptions opt;
  std::unique_ptr<EdgeTopology> topo;
  OrbifoldCut oc;
  FaceWeights W;
  WeightStats wstats;
  bool symmetric = true;
  bool symmetrized = false;
  int added_vertices = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double unit = 1.0;
  StageTimes setup;
  std::vector<int> corner_cut;  // 3*#F: cut vertex of original corner (f,k)
  ConstraintFrames frames;      // built for the shape frames_D
  Eigen::Matrix2d frames_D = Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());
  LinearSystem sys;             // assembled, until handed to the solver
  LinearSystemSolver solver;
  SystemSpectrum spectrum;      // opt.conditioning: of the system last factored
  bool single_solve = false;    // solve_once(): release the factorization after the solve
  // The last solve's reference positions and shape (warm start of the next solve).
  std::vector<Eigen::Vector2d> last_uref;
  Eigen::Matrix2d last_D = Eigen::Matrix2d::Identity();
  // The 3D half of every cut face's Jacobian and the 3D face areas: the same for every solve.
  std::vector<Eigen::Matrix2d> face_bases;
  Eigen::VectorXd face_area3;

  GluedEquations equations() const { return GluedEquations{*topo, W, corner_cut}; }
  // A policy that can flip keeps the request, to rebuild with kFlipFreePolicy (flip_fallback).
  TriMesh input;
  std::vector<int> input_marks;
  std::string weight_fallback;  // why kFlipFreePolicy replaced the requested policy

  // The mesh the result refers to: mesh in the input's units (only needed with added vertices).
  TriMesh output_mesh() const {
    TriMesh out = mesh;
    out.V = ((mesh.V * unit).rowwise() + center.transpose()).eval();
    return out;
  }

  std::vector<int> marks;  // as given, or as suggested after the check (suggest = true)

  Impl(const TriMesh& m, const WallpaperGroup& g, const std::vector<int>& given_marks, const EmbedOptions& o,
       const CutReadyHook& on_cut = nullptr, bool suggest = false)
      : mesh(m), group(g), opt(o), marks(given_marks) {
    const bool keep_input = opt.flip_fallback && can_flip(opt.negative_weights);
    if (keep_input) input = m;
    std::string why;
    if (!opt.valid(&why)) throw InputError("invalid embed options: " + why);
    progress_stage("check");
    auto t0 = Clock::now();
    // Work in normalized coordinates (centroid at 0, bounding-box diagonal 1): weights, areas and
    // the report then never underflow or overflow, whatever units the mesh came in. The map to
    // the orbifold does not depend on them (all weights are scale invariant up to a factor).
    if (mesh.num_vertices() > 0 && mesh.V.allFinite()) {
      center = mesh.V.colwise().mean();
      const double diag = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
      if (diag > 0 && std::isfinite(diag)) unit = diag;
      mesh.V.rowwise() -= center.transpose();
      mesh.V /= unit;
    }
    topo = std::make_unique<EdgeTopology>();
    const MeshReport rep = check_topology(mesh, group, topo.get());  // a clean mesh: topo built too
    if (opt.split_boundary_chords && rep.boundary_edges > 0) added_vertices = split_boundary_chords(mesh);
    if (added_vertices > 0 || topo->face_edge.size() != 3 * static_cast<size_t>(mesh.num_faces()))
      topo = std::make_unique<EdgeTopology>(mesh);
    setup.validate = seconds_since(t0);
    if (suggest) {
      progress_stage("cones");
      marks = suggest_marks(m, group);  // the caller's mesh and units: the cones suggest_marks(m) gives
    }
    if (keep_input) input_marks = marks;
    progress_stage("cut");
    t0 = Clock::now();
    oc = make_orbifold_cut(mesh, *topo, group, marks, opt.cut_seed);
    setup.cut = seconds_since(t0);
    if (on_cut) {
      if (added_vertices > 0)
        on_cut(output_mesh(), oc);
      else
        on_cut(m, oc);  // the caller's mesh itself (a conditional expression would copy it)
    }
    progress_stage("weights");
    t0 = Clock::now();
    W = compute_face_weights(mesh, *topo, opt.weights, opt.negative_weights, &wstats, &oc.is_cut_edge);
    symmetric = is_symmetric(opt.weights) && !wstats.fell_back_to_mvc;
    if (!symmetric && !oc.tile.pins.empty()) {
      // Groups whose translations are not all pinned by cones (o, **, xx, *x) have a null space
      // that pins remove. With non-symmetric weights the pinned vertex's equation is not implied
      // by the others, and a harmonic map with a non-degenerate lattice does not exist in general
      // (the left null vector of the Laplacian constrains the periods). Use (w_ij + w_ji) / 2.
      for (int f = 0; f < mesh.num_faces(); ++f)
        for (int s = 0; s < 3; ++s) {
          const double avg = 0.5 * (W(f, 2 * s) + W(f, 2 * s + 1));
          W(f, 2 * s) = W(f, 2 * s + 1) = avg;
        }
      symmetric = true;
      symmetrized = true;
    }
    setup.weights = seconds_since(t0);
    corner_cut = cut_corner_copies(oc.cut, mesh);
    progress_stage("assemble");
    t0 = Clock::now();
    build_frames(Eigen::Matrix2d::Identity());
    assemble_matrix();
    setup.assemble = seconds_since(t0);
    factor();
  }

  void factor() {
    progress_stage("factor");
    setup.analyze = setup.factorize = 0;
    // The conditioning estimate needs the matrices, which the solver may release once factored.
    LinearSystem kept;
    if (opt.conditioning) kept = sys;
    solver.setup(std::move(sys), opt.linear_solver_options(symmetric), &setup.analyze, &setup.factorize);
    sys = LinearSystem();
    progress_detail(std::to_string(solver.unknowns()) + " unknowns");
    if (opt.conditioning) {
      spectrum = SystemSpectrum();
      if (symmetric) spectrum = system_spectrum(kept, solver);
      else spectrum.message = "not computed: the system is not symmetric (mean-value weights)";
    }
  }

  void build_frames(const Eigen::Matrix2d& D) {
    frames_D = D;
    frames = orbifold_frames(oc, mesh.num_vertices(), D);
  }

  /// The matrix depends only on the frame directions and the linear parts of the copy maps of
  /// the reference tile (a shape map commuting with the point group keeps them).
  void assemble_matrix() {
    const CopyMaps B = orbifold_copy_maps(oc, frames, Eigen::Matrix2d::Identity());
    const bool complex_solver = symmetric && (opt.solver == LinearSolver::Auto || opt.solver == LinearSolver::Cholmod ||
                                              opt.solver == LinearSolver::AmgCG);
    const LinearSystem::Form form = choose_glued_form(frames, B, opt.decouple, complex_solver);
    sys = assemble_glued_matrix(equations(), frames, B, form);
  }

  Eigen::VectorXd assemble_rhs(const Eigen::Matrix2d& D) const {
    return assemble_glued_rhs(equations(), frames, orbifold_copy_maps(oc, frames, D));
  }

  RowMat2d reconstruct(const Eigen::VectorXd& z, const Eigen::Matrix2d& D) const {
    return reconstruct_copies(frames, orbifold_copy_maps(oc, frames, D), z);
  }

  /// Residuals of every equation family, the exact orientation census, distortion (from the
  /// faces' Jacobians J), and the findings they give (last_verdict: flipped / zero-area /
  /// collapsed faces, extreme K).
  FaceVerdict last_verdict;
  void measure(EmbedResult& r, const Eigen::Matrix2d& D, const std::vector<Eigen::Matrix2d>& J) {
    r.residuals = orbifold_residuals(oc, equations(), frames, r.uv, r.tile, D);
    r.harmonic_residual = r.residuals.harmonic;
    const FaceOrientation o = face_orientation(oc.cut.F, r.uv, tile_diameter(r.tile));
    r.flipped_faces += o.flipped;
    r.degenerate_faces += o.degenerate;
    r.collapsed_faces += o.collapsed;
    const RowMat3i F3 = faces_in_mesh_ids(oc.cut);
    const FaceDistortion d = face_conformal_distortion(J, face_area3);
    r.distortion = d.per_face;
    r.distortion_mean = d.mean;
    r.distortion_max = d.max;
    MapQualityInput q;
    q.V = &mesh.V;
    q.F3 = &F3;
    for (const std::string& role : oc.mark_roles) q.marks.push_back(oc.role_vertex.at(role));
    q.unit = unit;
    q.center = center;
    const NegativeWeightPolicy p = wstats.policy;
    if (wstats.clamped_edges > 0 && p != NegativeWeightPolicy::Keep)
      q.distortion_cause = std::to_string(wstats.clamped_edges) + " negative cotan weights were replaced (" +
                           to_string(p) + " policy; small weights let regions collapse): try --negative-weights keep "
                           "(the default) or mvc";
    last_verdict = face_verdict(o, r.distortion, q);
    r.findings = last_verdict.findings;
  }

  /// Solve for shape D (warm-started for the iterative paths), reconstruct, shape fix, measure.
  void solve_and_measure(EmbedResult& r, const Eigen::Matrix2d& D, const Eigen::VectorXd& rhs, bool allow_fix,
                         double t_frames) {
    progress_stage("solve");
    auto t0 = Clock::now();
    // Warm start for the iterative paths: a linear map commuting with the group takes the
    // harmonic map for one tile to the one for the mapped tile, so D D_last^-1 applied to the
    // last reference positions, read in the new frames, is the new solution up to rounding.
    Eigen::VectorXd guess;
    const int n = frames.n;
    if (!last_uref.empty() && n > 0) {
      const Eigen::Matrix2d M = D * last_D.inverse();
      std::vector<Eigen::Vector2d> u(last_uref.size());
      for (size_t v = 0; v < u.size(); ++v) u[v] = M * last_uref[v];
      guess = unknowns_from_positions(frames, u);
    }
    const Eigen::VectorXd z = n > 0 ? solver.solve(rhs, guess.size() ? &guess : nullptr) : Eigen::VectorXd();
    r.solver = solver.description();
    r.solver_iterations = solver.iterations();
    r.solver_residual = solver.residual();
    // solve_once(): the factorization goes before the measures (what auto's fall-back to
    // CHOLMOD needs stays).
    if (single_solve) solver.release_factorization();
    progress_detail(r.solver_iterations > 0 ? std::to_string(r.solver_iterations) + " CG iterations" : "direct");
    r.uv = reconstruct(z, D);
    last_D = D;
    last_uref.assign(frames.num_vertices(), Eigen::Vector2d::Zero());
    for (int v = 0; v < frames.num_vertices(); ++v)
      if (oc.reference_copy[v] >= 0) last_uref[v] = r.uv.row(oc.reference_copy[v]).transpose();
    r.times.solve = t_frames + seconds_since(t0);
    r.shape_map = D;
    // One Jacobian per face serves the shape fix and the distortion (after the fix L: L J).
    progress_stage("shape fix");
    t0 = Clock::now();
    if (face_bases.empty() && oc.cut.F.rows() > 0) {
      const RowMat3i F3 = faces_in_mesh_ids(oc.cut);
      face_bases = face_jacobian_bases(mesh.V, F3);
      face_area3 = face_areas(mesh.V, F3);
    }
    std::vector<Eigen::Matrix2d> J = face_jacobians(face_bases, r.uv, oc.cut.F);
    {
      // Without a fix (turned off, none for the group, or a re-solve with a given shape) the
      // identity comes back with the result's own energy, so the energy is always reported.
      const ShapeFix kind = allow_fix && opt.shape_fix ? group.shape_fix : ShapeFix::None;
      r.shape_fix_applied = kind != ShapeFix::None;
      ShapeFixEnergy e;
      const Eigen::Matrix2d L =
          lscm_shape_map(J, opt.shape_fix_weights == ShapeFixWeights::Area
                                ? face_area3
                                : Eigen::VectorXd::Ones(face_area3.size()).eval(),
                         kind, &e);
      r.lscm_before = e.before;
      r.lscm_after = e.after;
      if (kind != ShapeFix::None) {
        r.uv = (r.uv * L.transpose()).eval();
        r.shape_map = L * D;
        for (Eigen::Matrix2d& j : J) j = (L * j).eval();
      }
      r.times.shape_fix = seconds_since(t0);
    }
    r.tile = mapped_tile(oc.tile, r.shape_map);
    progress_stage("measure");
    t0 = Clock::now();
    measure(r, r.shape_map, J);
    r.times.measure = seconds_since(t0);
    progress_end_stage();
  }

  EmbedResult run(const Eigen::Matrix2d& D, bool allow_fix) {
    EmbedResult r;
    r.method = "orbifold-tutte";
    r.options = to_json(opt);
    r.group_conway = group.conway;
    r.marks = marks;
    r.group_iuc = group.iuc;
    r.group_paper_type = group.paper_type;
    r.shape_fix_kind = group.shape_fix;
    r.times = setup;
    r.weight_stats = wstats;
    r.weights_symmetrized = symmetrized;
    r.added_vertices = added_vertices;
    if (added_vertices > 0) r.refined_mesh = output_mesh();
    r.unknowns = frames.n;
    r.predicted_factor_mb = solver.predicted_bytes() / 1048576.0;
    auto t0 = Clock::now();
    {
      // Frames (line offsets, pins) follow the shape; the matrix depends only on the frame
      // directions, which a shape map commuting with the point group keeps.
      if (D != frames_D) {
        const ConstraintFrames before = frames;
        build_frames(D);
        if (!frames.same_directions(before)) {
          assemble_matrix();
          factor();
        }
      }
    }
    const Eigen::VectorXd rhs = assemble_rhs(D);
    const double t_frames = seconds_since(t0);
    const EmbedResult fresh = r;  // measure() accumulates: a retry starts from here
    solve_and_measure(r, D, rhs, allow_fix, t_frames);
    // Auto's multigrid solves to a residual target; a face whose image is smaller than what that
    // target leaves (meshes with faces collapsed near precision) can come out flipped where the
    // direct solve keeps it. Then auto re-solves with CHOLMOD and keeps that result.
    if (solver.can_fall_back() && (r.flipped_faces > 0 || r.residuals.harmonic > opt.max_residual)) {
      std::ostringstream why;
      why << "the AMG-CG result had ";
      if (r.flipped_faces > 0) why << r.flipped_faces << " flipped faces";
      else why << "a harmonic residual of " << r.residuals.harmonic << " (max_residual " << opt.max_residual << ")";
      solver.use_direct(&setup.analyze, &setup.factorize, why.str());
      r = fresh;
      r.times.analyze = setup.analyze;
      r.times.factorize = setup.factorize;
      last_uref.clear();
      solve_and_measure(r, D, rhs, allow_fix, t_frames);
    }
    // The cut goes into the result last (the measures read oc); solve_once() hands it over.
    if (single_solve) r.cut = std::move(oc);
    else r.cut = oc;
    r.uv_faces = r.cut.cut.F;
    r.conditioning = spectrum;
    r.times.total = r.times.validate + r.times.cut + r.times.weights + r.times.assemble + r.times.analyze +
                    r.times.factorize + r.times.solve + r.times.shape_fix + r.times.measure;
    const double twin_tol = 1e-9 * std::sqrt(r.tile.area());
    std::ostringstream msg;
    if (r.residuals.harmonic > opt.max_residual || r.residuals.twin > twin_tol || !r.uv.allFinite()) {
      r.status = EmbedStatus::InaccurateSolve;
      msg << "residual too large (harmonic " << r.residuals.harmonic << ", twin " << r.residuals.twin
          << "): the result is not usable";
    } else {
      r.status = last_verdict.status;
      msg << last_verdict.message;
      if (r.flipped_faces + r.degenerate_faces > 0 && r.weight_stats.negative_edges > 0 &&
          opt.negative_weights == NegativeWeightPolicy::Keep)
        msg << " (negative cotan weights were kept)";
    }
    r.message = msg.str();
    return r;
  }
};

namespace {
/// Builds the solver's Impl; if the system with kept negative weights cannot be solved, rebuilds it
/// with kFlipFreePolicy (suggesting the marks again: the same mesh gives the same marks).
template <class Impl>
std::unique_ptr<Impl> make_impl(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                                bool suggest, const EmbedOptions& options, const CutReadyHook& on_cut) {
  bool cut_reported = false;  // a rebuild makes the same cut: reported once
  const CutReadyHook once = [&](const TriMesh& m, const OrbifoldCut& c) {
    cut_reported = true;
    if (on_cut) on_cut(m, c);
  };
  std::unique_ptr<Impl> impl;
  try {
    impl.reset(new Impl(mesh, group, marks, options, on_cut ? once : CutReadyHook(), suggest));
  } catch (const SolverError& e) {
    // Kept negative weights can make the glued system indefinite.
    if (!(options.flip_fallback && can_flip(options.negative_weights))) throw;
    EmbedOptions o = options;
    o.negative_weights = kFlipFreePolicy;
    impl.reset(new Impl(mesh, group, marks, o, on_cut && !cut_reported ? once : CutReadyHook(), suggest));
    impl->weight_fallback = std::string("the system with ") + to_string(options.negative_weights) +
                            " negative weights could not be solved (" + e.what() + ")";
  }
  return impl;
}
}  // namespace

OrbifoldSolver::OrbifoldSolver(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                               const EmbedOptions& options, const CutReadyHook& on_cut)
    : impl_(make_impl<Impl>(mesh, group, marks, false, options, on_cut)) {}
OrbifoldSolver::OrbifoldSolver(const TriMesh& mesh, const WallpaperGroup& group, SuggestedMarks,
                               const EmbedOptions& options, const CutReadyHook& on_cut)
    : impl_(make_impl<Impl>(mesh, group, {}, true, options, on_cut)) {}
OrbifoldSolver::~OrbifoldSolver() = default;
OrbifoldSolver::OrbifoldSolver(OrbifoldSolver&&) noexcept = default;
namespace {
void check_not_released(bool single_solve) {
  if (single_solve)
    throw InputError("OrbifoldSolver: solve_once() was called, the factorization is released (make a new solver)");
}
void check_shape(const Eigen::Matrix2d& D, const Tile& t, const WallpaperGroup& g) {
  std::string why;
  if (!tile_shape_valid(D, &why)) throw InputError(why);
  for (const auto& s : t.sides)
    if ((D * s.g.A - s.g.A * D).norm() > 1e-9 * D.norm())
      throw InputError("tile shape map does not commute with the point group of " + g.conway +
                       " (" + std::to_string(g.moduli) + " moduli; rectangular groups take diag(s1,s2))");
}
}  // namespace

namespace {
/// Runs a solve; if the weights could flip and did, rebuilds `impl` with kFlipFreePolicy and
/// re-solves (later solves keep the fall-back). The result names the fall-back and why.
template <class Impl, class Run>
EmbedResult solve_with_flip_fallback(std::unique_ptr<Impl>& impl, Run run) {
  EmbedResult r = run(*impl);
  const EmbedOptions& opt = impl->opt;
  if (r.flipped_faces > 0 && r.weight_stats.negative_edges > 0 && opt.flip_fallback && can_flip(opt.negative_weights)) {
    std::ostringstream why;
    why << r.flipped_faces << " flipped faces with " << to_string(opt.negative_weights) << " negative cotan weights ("
        << r.weight_stats.negative_edges << " edges)";
    EmbedOptions o = opt;
    o.negative_weights = kFlipFreePolicy;
    std::unique_ptr<Impl> next;
    try {
      next.reset(new Impl(impl->input, impl->group, impl->input_marks, o));
    } catch (const Error& e) {  // e.g. a solver that needs symmetric weights
      r.message += std::string("; the fall-back to ") + to_string(kFlipFreePolicy) + " weights failed: " + e.what();
      return r;
    }
    next->weight_fallback = why.str();
    next->single_solve = impl->single_solve;
    impl = std::move(next);
    r = run(*impl);
  }
  r.weight_fallback = impl->weight_fallback;
  return r;
}
}  // namespace

EmbedResult OrbifoldSolver::solve() {
  check_not_released(impl_->single_solve);
  check_shape(impl_->opt.tile_shape, impl_->oc.tile, impl_->group);
  return solve_with_flip_fallback(impl_, [](Impl& i) { return i.run(i.opt.tile_shape, true); });
}
EmbedResult OrbifoldSolver::solve_once() {
  check_not_released(impl_->single_solve);
  check_shape(impl_->opt.tile_shape, impl_->oc.tile, impl_->group);
  impl_->single_solve = true;
  return solve_with_flip_fallback(impl_, [](Impl& i) { return i.run(i.opt.tile_shape, true); });
}
EmbedResult OrbifoldSolver::solve_with_shape(const Eigen::Matrix2d& D) {
  check_not_released(impl_->single_solve);
  check_shape(D, impl_->oc.tile, impl_->group);
  return solve_with_flip_fallback(impl_, [&D](Impl& i) { return i.run(D, false); });
}
const OrbifoldCut& OrbifoldSolver::cut() const { return impl_->oc; }
const StageTimes& OrbifoldSolver::setup_times() const { return impl_->setup; }

EmbedResult embed(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                  const EmbedOptions& options, const CutReadyHook& on_cut) {
  OrbifoldSolver s(mesh, group, marks, options, on_cut);
  return s.solve_once();
}
EmbedResult embed(const TriMesh& mesh, const WallpaperGroup& group, SuggestedMarks,
                  const EmbedOptions& options, const CutReadyHook& on_cut) {
  OrbifoldSolver s(mesh, group, kSuggestedMarks, options, on_cut);
  return s.solve_once();
}

}  // namespace orb
