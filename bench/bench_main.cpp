// orbifold_bench: stage-by-stage timing of the orbifold-Tutte pipeline on generated icospheres and
// given meshes, against a "floor" measured in the same process on the same mesh: one plain
// cotan Laplacian (one vertex pinned, i.e. its row and column removed: SPD) factored and solved
// for two right-hand sides by CHOLMOD supernodal through orb::SparseSolve.
//
// Every case runs in a child process (this executable re-executed with a hidden flag) so that the
// peak resident set (VmHWM) is per case. See bench/README.md for the columns.
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/CholmodSupport>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "bench_common.h"
#include "orbifold/apps/process_tuning.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/linear_solver.h"
#include "orbifold/core/sparse_solve.h"
#include "orbifold/core/weights.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/frames.h"
#include "orbifold/embeddings/glued_system.h"
#include "orbifold/experiments/version.h"

using nlohmann::json;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
/// CPU seconds of the whole process (all threads): less sensitive than wall time to other load on
/// the machine when BLAS runs single-threaded (OPENBLAS_NUM_THREADS=1).
double process_cpu() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// ---------------------------------------------------------------------------------------------
// Options

struct MeshCase {
  std::string file;       ///< empty: generated icosphere
  int target = 0;         ///< icosphere target vertex count
  std::vector<int> cones; ///< 0-based; empty = suggest_marks
  std::string label() const {
    if (!file.empty()) {
      const auto p = file.find_last_of('/');
      return p == std::string::npos ? file : file.substr(p + 1);
    }
    return "icosphere~" + std::to_string(target);
  }
};

/// CommonOptions: cases, group, repeat (run the pipeline and the floor N times per case, report
/// the fastest), json_out, noise, seed, cgal (the CGAL peer), cgal_max_vertices.
struct Options : orb::bench::CommonOptions<MeshCase> {
  orb::WeightType weights = orb::WeightType::Cotan;
  orb::LinearSolver solver = orb::LinearSolver::Auto;
  bool study = false;
  std::string cgal_solver = "umfpack";  ///< the peer's linear solver: umfpack (its fastest) or sparselu (its default)
  int study_max_vertices = 1000000; ///< skip the study above this (it factors ten variants)
  bool markdown = true;
  // hidden (child mode)
  int child_case = -1;
  std::string child_part = "embed";  ///< embed | floor
  std::string child_out;
};

[[noreturn]] void usage(const std::string& err) {
  if (!err.empty()) std::fprintf(stderr, "orbifold_bench: %s\n\n", err.c_str());
  std::fprintf(stderr,
               "usage: orbifold_bench [--sizes 10000,40000,160000,650000] [--group 442] [--weights cotan]\n"
               "                      [--solver auto] [--mesh FILE [--cones a,b,c]]... [--repeat N]\n"
               "                      [--noise 0.2] [--seed 1] [--study] [--cgal auto|off|PATH]\n"
               "                      [--cgal-max-vertices 700000] [--cgal-solver umfpack|sparselu]\n"
               "                      [--study-max-vertices 1000000] [--json OUT]\n"
               "  --sizes     icosphere target vertex counts (make_icosphere_near; default when no --mesh)\n"
               "  --mesh      a mesh file; the following --cones (0-based vertex ids) belong to it\n"
               "              (no --cones: orb::suggest_marks)\n"
               "  --repeat    run the pipeline and the floor N times per case, report the fastest\n"
               "  --study     solver study: re-assemble the system in alternative ways (direct CSR,\n"
               "              pruned zeros, complex Hermitian form) and factor with several orderings\n"
               "  --cgal      run orbifold_cgal_peer (CGAL Orbifold_Tutte_parameterizer_3) on each case\n");
  std::exit(err.empty() ? 0 : 2);
}

Options parse_args(int argc, char** argv) {
  Options o;
  orb::bench::parse_bench_args(argc, argv, usage, o, [&](const std::string& a, auto& next, auto&) {
    if (a == "--weights") o.weights = orb::weight_type_from_string(next());
    else if (a == "--solver") o.solver = orb::linear_solver_from_string(next());
    else if (a == "--study") o.study = true;
    else if (a == "--cgal-solver") {
      o.cgal_solver = next();
      if (o.cgal_solver != "umfpack" && o.cgal_solver != "sparselu") usage("--cgal-solver must be umfpack or sparselu");
    }
    else if (a == "--study-max-vertices") o.study_max_vertices = std::atoi(next().c_str());
    else if (a == "--no-markdown") o.markdown = false;
    else if (a == "--child-case") o.child_case = std::atoi(next().c_str());
    else if (a == "--child-out") o.child_out = next();
    else if (a == "--child-part") o.child_part = next();
    else return false;
    return true;
  });
  return o;
}

// ---------------------------------------------------------------------------------------------
// CHOLMOD with a chosen ordering, for the floor study (Eigen's wrapper exposes cholmod_common).

const char* ordering_name(int o) {
  switch (o) {
    case CHOLMOD_NATURAL: return "natural";
    case CHOLMOD_GIVEN: return "given";
    case CHOLMOD_AMD: return "amd";
    case CHOLMOD_METIS: return "metis";
    case CHOLMOD_NESDIS: return "nesdis";
    case CHOLMOD_COLAMD: return "colamd";
    case CHOLMOD_POSTORDERED: return "postordered";
    default: return "?";
  }
}

struct FactorTimes {
  double analyze = 0, factorize = 0, solve = 0;
  double lnz = 0, flops = 0;
  std::string ordering;
  double rel_residual = 0;
  double total() const { return analyze + factorize + solve; }
  json to_json() const {
    return {{"analyze", analyze}, {"factorize", factorize}, {"solve", solve}, {"total", total()},
            {"lnz", lnz}, {"flops", flops}, {"ordering", ordering}, {"rel_residual", rel_residual}};
  }
};

/// ordering: -1 = CHOLMOD default (AMD, METIS tried when AMD fill is high), else CHOLMOD_AMD / METIS / NESDIS.
template <class Scalar>
FactorTimes cholmod_run(const Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>& A,
                        const Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& B, int ordering,
                        Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>* X_out = nullptr) {
  using SM = Eigen::SparseMatrix<Scalar, Eigen::ColMajor, int>;
  FactorTimes ft;
  Eigen::CholmodSupernodalLLT<SM, Eigen::Lower> llt;
  cholmod_common& cm = llt.cholmod();
  if (ordering >= 0) {
    cm.nmethods = 1;
    cm.method[0].ordering = ordering;
    cm.postorder = 1;
  }
  auto t0 = Clock::now();
  llt.analyzePattern(A);
  ft.analyze = since(t0);
  const int sel = cm.selected >= 0 && cm.selected <= CHOLMOD_MAXMETHODS ? cm.selected : 0;
  ft.ordering = ordering_name(cm.method[sel].ordering);
  ft.lnz = cm.lnz;
  ft.flops = cm.fl;
  t0 = Clock::now();
  llt.factorize(A);
  ft.factorize = since(t0);
  if (llt.info() != Eigen::Success) throw orb::SolverError("study: CHOLMOD factorization failed");
  t0 = Clock::now();
  Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> X = llt.solve(B);
  ft.solve = since(t0);
  ft.rel_residual = (A.template selfadjointView<Eigen::Lower>() * X - B).norm() / std::max(1e-300, B.norm());
  if (X_out) *X_out = std::move(X);
  return ft;
}

// ---------------------------------------------------------------------------------------------
// Floor: plain Laplacian with the last vertex pinned (its row/column removed).

orb::SpMat floor_laplacian(const orb::TriMesh& m, const orb::FaceWeights& W) {
  const int n = m.num_vertices() - 1;  // vertex n is pinned
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<size_t>(m.num_faces()) * 12);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int s = 0; s < 3; ++s) {
      const int a = m.F(f, s), b = m.F(f, (s + 1) % 3);
      const double wab = W(f, 2 * s), wba = W(f, 2 * s + 1);
      if (a < n) { trip.emplace_back(a, a, wab); if (b < n) trip.emplace_back(a, b, -wab); }
      if (b < n) { trip.emplace_back(b, b, wba); if (a < n) trip.emplace_back(b, a, -wba); }
    }
  orb::SpMat L(n, n);
  L.setFromTriplets(trip.begin(), trip.end());
  L.makeCompressed();
  return L;
}

// ---------------------------------------------------------------------------------------------
// Solver study: the library's glued system, assembled again through its public parts (frames,
// glued assembly: real, split and complex forms) and factored by CHOLMOD with several orderings
// (Eigen's wrapper, to read fill and flops back), next to the library's solver strategy and the
// floor. The solutions are checked against the library's UVs.

struct Study {
  bool applicable = false;
  std::string why_not;
  json out = json::object();
};

Study run_study(const orb::TriMesh& mesh, const orb::OrbifoldSolver& solver, const orb::EmbedResult& res,
                const orb::EmbedOptions& eo, const orb::SpMat& floorL, const Eigen::MatrixXd& floorB) {
  Study st;
  const orb::OrbifoldCut& oc = solver.cut();
  if (!orb::is_symmetric(eo.weights)) { st.why_not = "non-symmetric weights"; return st; }
  orb::EdgeTopology topo(mesh);
  orb::WeightStats ws;
  const orb::FaceWeights W = orb::compute_face_weights(mesh, topo, eo.weights, eo.negative_weights, &ws);
  if (ws.fell_back_to_mvc) { st.why_not = "weights fell back to mvc"; return st; }
  st.applicable = true;
  json& J = st.out;

  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  auto t0 = Clock::now();
  const orb::ConstraintFrames fr = orb::orbifold_frames(oc, mesh.num_vertices(), I);
  const orb::CopyMaps copies = orb::orbifold_copy_maps(oc, fr, I);
  const std::vector<int> corners = orb::cut_corner_copies(oc.cut, mesh);
  J["frames"] = since(t0);
  J["unknowns"] = fr.n;
  const orb::GluedEquations eq{topo, W, corners};
  using Form = orb::LinearSystem::Form;
  t0 = Clock::now();
  const orb::LinearSystem whole = orb::assemble_glued_matrix(eq, fr, copies, Form::Whole);
  J["assemble_whole"] = since(t0);
  J["nnz_whole"] = static_cast<double>(whole.K.nonZeros());
  const bool can_complex = orb::choose_glued_form(fr, copies, true, true) == Form::Complex;
  const bool can_split = orb::choose_glued_form(fr, copies, true, false) == Form::Split;
  orb::LinearSystem cplx, split;
  if (can_complex) {
    t0 = Clock::now();
    cplx = orb::assemble_glued_matrix(eq, fr, copies, Form::Complex);
    J["assemble_complex"] = since(t0);
  }
  if (can_split) {
    t0 = Clock::now();
    split = orb::assemble_glued_matrix(eq, fr, copies, Form::Split);
    J["assemble_split"] = since(t0);
  }
  t0 = Clock::now();
  const Eigen::VectorXd rhs = orb::assemble_glued_rhs(eq, fr, copies);
  J["assemble_rhs"] = since(t0);

  auto uv_error = [&](const Eigen::VectorXd& z) {
    // library uv before its shape map: uv_raw = uv * shape_map^{-T}
    const Eigen::Matrix2d Si = res.shape_map.transpose().inverse();
    const orb::RowMat2d uv = orb::reconstruct_copies(fr, copies, z);
    double err = 0, scale = 0;
    for (int c = 0; c < uv.rows(); ++c) {
      const Eigen::Vector2d lib = (Eigen::RowVector2d(res.uv.row(c)) * Si).transpose();
      err = std::max(err, (Eigen::Vector2d(uv.row(c)) - lib).norm());
      scale = std::max(scale, lib.norm());
    }
    return err / std::max(scale, 1e-300);
  };

  json fac = json::object();
  const Eigen::MatrixXd B = rhs;
  Eigen::MatrixXd X;
  fac["whole/default"] = cholmod_run<double>(whole.K, B, -1, &X).to_json();
  J["uv_error_whole"] = uv_error(X.col(0));
  fac["whole/amd"] = cholmod_run<double>(whole.K, B, CHOLMOD_AMD).to_json();
  fac["whole/metis"] = cholmod_run<double>(whole.K, B, CHOLMOD_METIS).to_json();
  if (can_complex) {
    const int m = static_cast<int>(cplx.H.rows());
    Eigen::MatrixXcd bc(m, 1), Xc;
    for (int i = 0; i < m; ++i) bc(i) = std::complex<double>(rhs(2 * i), rhs(2 * i + 1));
    fac["complex/default"] = cholmod_run<std::complex<double>>(cplx.H, bc, -1, &Xc).to_json();
    Eigen::VectorXd z(fr.n);
    for (int i = 0; i < m; ++i) { z(2 * i) = Xc(i).real(); z(2 * i + 1) = Xc(i).imag(); }
    J["uv_error_complex"] = uv_error(z);
    fac["complex/metis"] = cholmod_run<std::complex<double>>(cplx.H, bc, CHOLMOD_METIS).to_json();
  }
  // The library's solver strategy on each form (CHOLMOD), as the pipeline runs it.
  json strat = json::object();
  auto strategy = [&](const char* name, orb::LinearSystem sys) {
    orb::LinearSystemSolverOptions so;
    so.kind = orb::LinearSolver::Cholmod;
    so.ordering = eo.ordering;
    double ta = 0, tf = 0;
    orb::LinearSystemSolver ls;
    ls.setup(std::move(sys), so, &ta, &tf);
    const auto t1 = Clock::now();
    const Eigen::VectorXd z = ls.solve(rhs);
    const double ts = since(t1);
    strat[name] = {{"analyze", ta}, {"factorize", tf}, {"solve", ts}, {"total", ta + tf + ts},
                   {"uv_error", uv_error(z)}, {"path", ls.description()}};
  };
  strategy("whole", whole);
  if (can_complex) strategy("complex", std::move(cplx));
  if (can_split) strategy("split", std::move(split));
  J["strategy"] = strat;
  fac["floor/default"] = cholmod_run<double>(floorL, floorB, -1).to_json();
  fac["floor/amd"] = cholmod_run<double>(floorL, floorB, CHOLMOD_AMD).to_json();
  fac["floor/metis"] = cholmod_run<double>(floorL, floorB, CHOLMOD_METIS).to_json();
  J["factor"] = fac;
  return st;
}

// ---------------------------------------------------------------------------------------------
// Child: one case.


/// A shape map that commutes with the group's point group, to exercise solve_with_shape.
Eigen::Matrix2d resolve_shape(const orb::WallpaperGroup& g) {
  Eigen::Matrix2d D;
  if (g.shape_fix == orb::ShapeFix::Affine) D << 1.5, 0.3, 0.2, 0.8;       // o, 2222: any invertible map
  else if (g.shape_fix == orb::ShapeFix::Diagonal) D << 1.5, 0, 0, 0.75;  // rectangular groups
  else D = 2.0 * Eigen::Matrix2d::Identity();                              // everything commutes with 2I
  return D;
}

json run_child(const Options& o, const MeshCase& mc, const std::string& tmpdir) {
  json out;
  out["label"] = mc.label();
  out["rss_start_kb"] = orb::process_status_kb("VmRSS");
  const orb::WallpaperGroup& group = orb::find_group(o.group);

  auto t0 = Clock::now();
  orb::TriMesh mesh = mc.file.empty() ? orb::make_icosphere_near(mc.target, o.noise, o.seed) : orb::read_mesh(mc.file);
  const double t_load = since(t0);
  out["vertices"] = mesh.num_vertices();
  out["faces"] = mesh.num_faces();
  out["source"] = mc.file.empty() ? "generated" : mc.file;

  std::vector<int> marks = mc.cones;
  double t_marks = 0;
  if (marks.empty()) {
    t0 = Clock::now();
    marks = orb::suggest_marks(mesh, group);
    t_marks = since(t0);
    out["marks_source"] = "suggest_marks";
  } else {
    out["marks_source"] = "given";
  }
  out["marks"] = marks;
  // Cones in the order the group's cut path visits them (for the CGAL peer).
  std::vector<int> path_marks;
  for (const auto& role : group.cut.path) {
    const orb::Role& r = group.role(role);
    if (r.mark_index >= 0) path_marks.push_back(marks[r.mark_index]);
  }
  out["path_marks"] = path_marks;

  orb::EmbedOptions eo;
  eo.weights = o.weights;
  eo.solver = o.solver;

  json best;
  double best_total = std::numeric_limits<double>::infinity();
  json resolve_best;
  const std::string obj_path = tmpdir + "/embedding.obj";
  for (int rep = 0; rep < o.repeat; ++rep) {
    const double cpu0 = process_cpu();
    t0 = Clock::now();
    if (rep == 0) out["rss_before_setup_kb"] = orb::process_status_kb("VmRSS");
    auto solver = std::make_unique<orb::OrbifoldSolver>(mesh, group, marks, eo);
    const double wall_setup = since(t0);
    if (rep == 0) out["peak_after_setup_kb"] = orb::process_status_kb("VmHWM");
    t0 = Clock::now();
    orb::EmbedResult r = solver->solve();
    const double wall_solve = since(t0);
    const double cpu_embed = process_cpu() - cpu0;
    t0 = Clock::now();
    const orb::TriMesh& emesh = r.mesh(mesh);  // the refined mesh if the solver added vertices
    {
      orb::TriMesh cut;
      cut.V.resize(r.cut.cut.num_vertices(), 3);
      for (int c = 0; c < r.cut.cut.num_vertices(); ++c) cut.V.row(c) = emesh.V.row(r.cut.cut.orig[c]);
      cut.F = r.cut.cut.F;
      orb::write_obj(obj_path, cut, &r.uv, &r.cut.cut.F);
    }
    const double t_write = since(t0);
    struct stat sb {};
    const double obj_bytes = stat(obj_path.c_str(), &sb) == 0 ? static_cast<double>(sb.st_size) : -1;
    std::remove(obj_path.c_str());
    if (rep == 0) {
      // Peak of the whole pipeline: generate/load, marks, setup, solve, result, write.
      out["peak_rss_kb"] = orb::process_status_kb("VmHWM");
      out["obj_bytes"] = obj_bytes;
      if (o.cgal != "off") {
        // The cut edges, for the CGAL peer's fallback when its own shortest paths overlap.
        const orb::EdgeTopology topo(emesh);
        std::ostringstream ss;
        for (int e = 0; e < topo.num_edges(); ++e)
          if (r.cut.is_cut_edge[e]) ss << topo.edge_v[e][0] << ' ' << topo.edge_v[e][1] << '\n';
        const std::string seams_path = tmpdir + "/seams.txt";
        orb::write_text_file_atomic(seams_path, ss.str());
        out["seams_file"] = seams_path;
      }
    }
    // Re-solve with a commuting shape map: reuses the factorization.
    const Eigen::Matrix2d D = resolve_shape(group);
    t0 = Clock::now();
    orb::EmbedResult r2 = solver->solve_with_shape(D);
    const double wall_resolve = since(t0);

    const double total = r.times.total;
    if (total < best_total) {
      best_total = total;
      best = r.times.to_json();
      best["load"] = t_load;
      best["marks"] = t_marks;
      best["write"] = t_write;
      best["wall_setup"] = wall_setup;
      best["wall_solve"] = wall_solve;
      best["cpu"] = cpu_embed;
      // time inside the calls that no StageTimes field covers (copies of the cut, tile mapping)
      best["untimed"] = wall_setup + wall_solve - total;
      best["end_to_end"] = t_load + t_marks + wall_setup + wall_solve + t_write;
      resolve_best = {{"wall", wall_resolve},
                      {"solve", r2.times.solve},
                      {"measure", r2.times.measure},
                      {"fraction", wall_resolve / total},
                      {"solve_fraction", r2.times.solve / total},
                      {"status", orb::to_string(r2.status)},
                      {"D", {D(0, 0), D(0, 1), D(1, 0), D(1, 1)}}};
      out["status"] = orb::to_string(r.status);
      out["message"] = r.message;
      out["solver"] = r.solver;
      out["solver_iterations"] = r.solver_iterations;
      out["solver_residual"] = r.solver_residual;
      out["unknowns"] = r.unknowns;
      out["cut_vertices"] = r.cut.cut.num_vertices();
      out["flipped_faces"] = r.flipped_faces;
      out["residual_harmonic"] = r.residuals.harmonic;
      out["residual_twin"] = r.residuals.twin;
      out["distortion_mean"] = r.distortion_mean;
      out["result"] = r.to_json();  // the library's own record of the run (summary.json format)
    }
    if (rep + 1 == o.repeat && o.study && mesh.num_vertices() > o.study_max_vertices) {
      out["study"] = json{{"skipped", "more than --study-max-vertices"}};
    } else if (rep + 1 == o.repeat && o.study) {
      // The study needs the solver's cut and result; the floor matrix is rebuilt below as well.
      orb::EdgeTopology topo(mesh);
      const orb::FaceWeights Wf = orb::compute_face_weights(
          mesh, topo, orb::is_symmetric(o.weights) ? o.weights : orb::WeightType::Cotan, eo.negative_weights);
      const orb::SpMat L = floor_laplacian(mesh, Wf);
      Eigen::MatrixXd B(L.rows(), 2);
      for (int i = 0; i < L.rows(); ++i) { B(i, 0) = mesh.V(i, 0); B(i, 1) = mesh.V(i, 1); }
      B = (L * B).eval();
      try {
        if (r.added_vertices > 0) throw orb::InputError("the solver refined the mesh");
        Study st = run_study(mesh, *solver, r, eo, L, B);
        out["study"] = st.applicable ? st.out : json{{"skipped", st.why_not}};
      } catch (const std::exception& e) {
        out["study"] = json{{"error", e.what()}};
      }
    }
  }
  out["stages"] = best;
  out["resolve"] = resolve_best;
  return out;
}

/// The floor, in its own process on the same mesh (so that its peak memory is its own).
json run_floor_child(const Options& o, const MeshCase& mc) {
  json out;
  out["rss_start_kb"] = orb::process_status_kb("VmRSS");
  orb::TriMesh mesh = mc.file.empty() ? orb::make_icosphere_near(mc.target, o.noise, o.seed) : orb::read_mesh(mc.file);
  out["rss_mesh_kb"] = orb::process_status_kb("VmRSS");
  const orb::WeightType fw = orb::is_symmetric(o.weights) ? o.weights : orb::WeightType::Cotan;
  json floor_best;
  double floor_best_total = std::numeric_limits<double>::infinity();
  for (int rep = 0; rep < o.repeat; ++rep) {
    auto t0 = Clock::now();
    orb::EdgeTopology topo(mesh);
    const orb::FaceWeights W = orb::compute_face_weights(mesh, topo, fw, orb::NegativeWeightPolicy::Floor);
    const double t_w = since(t0);
    t0 = Clock::now();
    const orb::SpMat L = floor_laplacian(mesh, W);
    const double t_asm = since(t0);
    // Two right-hand sides: L applied to the x and y coordinates (known solution).
    Eigen::MatrixXd Xtrue(L.rows(), 2);
    for (int i = 0; i < L.rows(); ++i) { Xtrue(i, 0) = mesh.V(i, 0); Xtrue(i, 1) = mesh.V(i, 1); }
    const Eigen::MatrixXd B = L * Xtrue;
    orb::SparseSolve ss(orb::LinearSolver::Cholmod, true);
    const double cpu0 = process_cpu();
    t0 = Clock::now();
    ss.analyze(L);
    const double t_an = since(t0);
    t0 = Clock::now();
    ss.factorize(L);
    const double t_fa = since(t0);
    t0 = Clock::now();
    const Eigen::MatrixXd X = ss.solve(B);
    const double t_so = since(t0);
    const double cpu = process_cpu() - cpu0;
    const double tot = t_an + t_fa + t_so;
    if (tot < floor_best_total) {
      floor_best_total = tot;
      floor_best = {{"weights", t_w},  {"assemble", t_asm}, {"analyze", t_an}, {"factorize", t_fa},
                    {"solve", t_so},   {"total", tot},      {"n", L.rows()},   {"nnz", static_cast<double>(L.nonZeros())},
                    {"rel_error", (X - Xtrue).norm() / Xtrue.norm()}, {"solver", ss.description()},
                    {"weight_type", orb::to_string(fw)}, {"cpu", cpu}};
    }
  }
  floor_best["peak_rss_kb"] = orb::process_status_kb("VmHWM");
  floor_best["rss_start_kb"] = out["rss_start_kb"];
  floor_best["rss_mesh_kb"] = out["rss_mesh_kb"];
  return floor_best;
}

// ---------------------------------------------------------------------------------------------
// Parent: spawn children, collect, print.

std::string self_exe() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return "";
  buf[n] = 0;
  return buf;
}

/// Runs argv as a child process; returns its exit status, fills max RSS (kB) and wall time.
int spawn(const std::vector<std::string>& args, long* maxrss_kb, double* wall) {
  std::vector<char*> cargv;
  for (const auto& a : args) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  const auto t0 = Clock::now();
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    execv(cargv[0], cargv.data());
    std::fprintf(stderr, "orbifold_bench: cannot exec %s: %s\n", cargv[0], std::strerror(errno));
    _exit(127);
  }
  int status = 0;
  struct rusage ru {};
  if (wait4(pid, &status, 0, &ru) < 0) return -1;
  if (wall) *wall = since(t0);
  if (maxrss_kb) *maxrss_kb = ru.ru_maxrss;
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string fmt(double v, int prec = 3) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  if (v != 0 && std::abs(v) < 0.001) std::snprintf(b, sizeof b, "%.1e", v);
  else std::snprintf(b, sizeof b, "%.*f", prec, v);
  return b;
}
const json& sub(const json& j, const char* k) {
  static const json null_json;
  return j.is_object() && j.contains(k) ? j.at(k) : null_json;
}
double num(const json& j, const char* k, double dflt = std::numeric_limits<double>::quiet_NaN()) {
  if (!j.is_object() || !j.contains(k) || !j[k].is_number()) return dflt;
  return j[k].get<double>();
}

void print_header(const std::vector<std::string>& cells) {
  orb::bench::print_row(cells);
  std::string s = "|";
  for (size_t i = 0; i < cells.size(); ++i) s += i == 0 ? "---|" : "---:|";
  std::printf("%s\n", s.c_str());
}

void print_tables(const json& cases) {
  std::printf("\n### Stages (seconds; fastest of --repeat runs)\n\n");
  print_header({"case", "V", "unknowns", "load", "marks", "validate", "cut", "weights", "assemble", "analyze",
                "factorize", "solve", "shape_fix", "measure", "untimed", "write", "total", "end-to-end"});
  for (const auto& c : cases) {
    if (!c.contains("stages")) { orb::bench::print_row({c.value("label", "?"), "failed: " + c.value("error", std::string("?"))}); continue; }
    const json& s = sub(c, "stages");
    orb::bench::print_row({c.value("label", "?"), std::to_string(c.value("vertices", 0)), std::to_string(c.value("unknowns", 0)),
               fmt(num(s, "load")), fmt(num(s, "marks")), fmt(num(s, "validate")), fmt(num(s, "cut")),
               fmt(num(s, "weights")), fmt(num(s, "assemble")), fmt(num(s, "analyze")), fmt(num(s, "factorize")),
               fmt(num(s, "solve")), fmt(num(s, "shape_fix")), fmt(num(s, "measure")), fmt(num(s, "untimed")),
               fmt(num(s, "write")), fmt(num(s, "total")), fmt(num(s, "end_to_end"))});
  }
  std::printf("\n### Floor, ratios, memory, re-solve\n\n");
  std::printf("floor = CHOLMOD supernodal analyze+factorize+solve (2 RHS) of the plain cotan Laplacian "
              "(n-1 unknowns); total = embedding stages validate..measure (no load/marks/write); "
              "cpu/floor cpu = process CPU seconds of OrbifoldSolver setup+solve over those of the floor's "
              "analyze+factorize+solve\n\n");
  print_header({"case", "V", "floor", "floor a/f/s", "total/floor", "(a+f+s)/floor", "cpu/floor cpu", "solver",
                "status", "peak MB", "B/vertex", "floor peak MB", "re-solve frac", "CGAL s", "ours/CGAL"});
  for (const auto& c : cases) {
    if (!c.contains("stages")) continue;
    const json& s = sub(c, "stages");
    const json& f = sub(c, "floor");
    const double V = c.value("vertices", 0);
    const double floor_t = num(f, "total");
    const double afs = num(s, "analyze") + num(s, "factorize") + num(s, "solve");
    const double peak_kb = num(c, "peak_rss_kb"), start_kb = num(c, "rss_start_kb", 0);
    std::string cg = "-", ratio = "-";
    if (c.contains("cgal") && c["cgal"].is_object() && c["cgal"].contains("total")) {
      cg = fmt(num(c["cgal"], "total"));
      ratio = fmt(num(s, "total") / num(c["cgal"], "total"));
    } else if (c.contains("cgal") && c["cgal"].is_object() && c["cgal"].contains("skipped")) {
      cg = "skip";
    } else if (c.contains("cgal") && c["cgal"].is_object() && c["cgal"].contains("error")) {
      cg = "failed";
    }
    orb::bench::print_row({c.value("label", "?"), fmt(V, 0), fmt(floor_t),
               fmt(num(f, "analyze")) + "/" + fmt(num(f, "factorize")) + "/" + fmt(num(f, "solve")),
               fmt(num(s, "total") / floor_t, 2), fmt(afs / floor_t, 2), fmt(num(s, "cpu") / num(f, "cpu"), 2),
               c.value("solver", "?") +
                   (c.value("solver_iterations", 0) > 0
                        ? " [" + std::to_string(c.value("solver_iterations", 0)) + " it, residual " +
                              fmt(c.value("solver_residual", 0.0), 1) + "]"
                        : std::string()),
               c.value("status", "?"), fmt(peak_kb / 1024, 1), fmt((peak_kb - start_kb) * 1024 / V, 0),
               fmt(num(f, "peak_rss_kb") / 1024, 1), fmt(num(sub(c, "resolve"), "fraction"), 3), cg, ratio});
  }
  bool any_study = false;
  for (const auto& c : cases) any_study |= c.contains("study") && c["study"].contains("factor");
  if (any_study) {
    std::printf("\n### Solver study (CHOLMOD supernodal via Eigen; seconds analyze / factorize / solve, "
                "factor nnz in millions)\n\n");
    std::printf("whole = the real n x n glued system (the library's assembly, form Whole); complex = the n/2 x n/2 "
                "Hermitian form (rotation groups); floor = plain Laplacian\n\n");
    print_header({"case", "variant", "ordering", "analyze", "factorize", "solve", "a+f+s", "nnz(L) M", "GFlop",
                  "vs floor"});
    for (const auto& c : cases) {
      if (!c.contains("study") || !c["study"].contains("factor")) continue;
      const json& fa = c["study"]["factor"];
      const double fl = num(fa["floor/default"], "total");
      for (auto it = fa.begin(); it != fa.end(); ++it) {
        const json& v = it.value();
        orb::bench::print_row({c.value("label", "?"), it.key(), v.value("ordering", "?"), fmt(num(v, "analyze")),
                   fmt(num(v, "factorize")), fmt(num(v, "solve")), fmt(num(v, "total")), fmt(num(v, "lnz") / 1e6, 2),
                   fmt(num(v, "flops") / 1e9, 2), fmt(num(v, "total") / fl, 2)});
      }
      const json& st = c["study"];
      std::printf("\n%s: assembly whole %s s%s%s; uv error vs library %s%s\n",
                  c.value("label", "?").c_str(), fmt(num(st, "assemble_whole")).c_str(),
                  st.contains("assemble_complex") ? (", complex " + fmt(num(st, "assemble_complex")) + " s").c_str() : "",
                  st.contains("assemble_split") ? (", split " + fmt(num(st, "assemble_split")) + " s").c_str() : "",
                  fmt(num(st, "uv_error_whole")).c_str(),
                  st.contains("uv_error_complex") ? (", complex " + fmt(num(st, "uv_error_complex"))).c_str() : "");
      if (st.contains("strategy"))
        for (auto it = st["strategy"].begin(); it != st["strategy"].end(); ++it)
          std::printf("  library strategy, form %s: a+f+s %s s, uv error %s (%s)\n", it.key().c_str(),
                      fmt(num(it.value(), "total")).c_str(), fmt(num(it.value(), "uv_error")).c_str(),
                      it.value().value("path", "?").c_str());
      std::printf("\n");
    }
  }
  bool any_cgal = false;
  for (const auto& c : cases) any_cgal |= c.contains("cgal") && c["cgal"].is_object() && c["cgal"].contains("total");
  if (any_cgal) {
    std::printf("\n### CGAL peer (Orbifold_Tutte_parameterizer_3; seconds)\n\n");
    print_header({"case", "type", "solver", "convert", "seams", "seam mesh+cones", "assemble", "solve (finalize+LU)",
                  "uv out", "total", "flipped", "peak MB", "ours total", "ours/CGAL", "CGAL/ours", "seam source"});
    for (const auto& c : cases) {
      if (!c.contains("cgal") || !c["cgal"].contains("total")) continue;
      const json& g = c["cgal"];
      orb::bench::print_row({c.value("label", "?"), g.value("type", "?"), g.value("solver_option", "?"), fmt(num(g, "convert")),
                 fmt(num(g, "seams")), fmt(num(g, "seam_mesh")), fmt(num(g, "assemble")), fmt(num(g, "solve")),
                 fmt(num(g, "uv_out")), fmt(num(g, "total")), fmt(num(g, "flipped_faces"), 0),
                 fmt(num(g, "peak_rss_kb") / 1024, 1), fmt(num(sub(c, "stages"), "total")),
                 fmt(num(sub(c, "stages"), "total") / num(g, "total")),
                 fmt(num(g, "total") / num(sub(c, "stages"), "total"), 1), g.value("seam_source", "?")});
    }
    for (const auto& c : cases)
      if (c.contains("cgal") && c["cgal"].contains("error"))
        std::printf("\n%s: CGAL peer failed: %s\n", c.value("label", "?").c_str(), c["cgal"]["error"].get<std::string>().c_str());
  }
  std::fflush(stdout);
}

std::string iso_time() {
  std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%S%z", std::localtime(&t));
  return b;
}

int parent_main(const Options& o, int argc, char** argv) {
  const std::string exe = self_exe();
  if (exe.empty()) { std::fprintf(stderr, "orbifold_bench: cannot find /proc/self/exe\n"); return 1; }
  const orb::WallpaperGroup& group = orb::find_group(o.group);
  std::string cgal_exe;
  if (o.cgal != "off") {
    cgal_exe = o.cgal == "auto" ? exe.substr(0, exe.find_last_of('/') + 1) + "orbifold_cgal_peer" : o.cgal;
    if (access(cgal_exe.c_str(), X_OK) != 0) {
      if (o.cgal != "auto") std::fprintf(stderr, "orbifold_bench: CGAL peer '%s' not executable\n", cgal_exe.c_str());
      cgal_exe.clear();
    }
    if (!cgal_exe.empty() && orb::bench::cgal_type_for(group.conway).empty()) cgal_exe.clear();
  }
  const std::string tmpdir = orb::bench::make_tmpdir("orbifold_bench");
  json meta = {{"date", iso_time()},
               {"git", orb::git_revision()},
               {"version", orb::version_string()},
               {"group", group.conway},
               {"weights", orb::to_string(o.weights)},
               {"solver_option", orb::to_string(o.solver)},
               {"repeat", o.repeat},
               {"noise", o.noise},
               {"seed", o.seed},
               {"hardware_threads", static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN))},
               {"glibc_tunables", std::getenv("GLIBC_TUNABLES") ? std::getenv("GLIBC_TUNABLES") : ""}};
  {
    std::ifstream la("/proc/loadavg");
    std::string l;
    std::getline(la, l);
    meta["loadavg_start"] = l;
    const char* ob = std::getenv("OPENBLAS_NUM_THREADS");
    meta["OPENBLAS_NUM_THREADS"] = ob ? ob : "";
  }
  json cases = json::array();
  for (size_t k = 0; k < o.cases.size(); ++k) {
    const MeshCase& mc = o.cases[k];
    std::fprintf(stderr, "orbifold_bench: [%zu/%zu] %s ...\n", k + 1, o.cases.size(), mc.label().c_str());
    const std::string out_path = tmpdir + "/case" + std::to_string(k) + ".json";
    std::vector<std::string> args = {exe};
    for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
    args.insert(args.end(), {"--child-case", std::to_string(k), "--child-out", out_path});
    long maxrss = 0;
    double wall = 0;
    const int rc = spawn(args, &maxrss, &wall);
    json c = orb::bench::read_json_file(out_path);
    std::remove(out_path.c_str());
    if (rc != 0 || !c.is_object()) {
      json f = {{"label", mc.label()}, {"error", "child exited with status " + std::to_string(rc)}};
      if (c.is_object() && c.contains("error")) f["error"] = c["error"];
      cases.push_back(f);
      std::fprintf(stderr, "orbifold_bench: %s failed (%s)\n", mc.label().c_str(), f["error"].get<std::string>().c_str());
      continue;
    }
    c["child_maxrss_kb"] = maxrss;
    c["child_wall"] = wall;
    {
      std::vector<std::string> fa = {exe};
      for (int i = 1; i < argc; ++i) fa.push_back(argv[i]);
      fa.insert(fa.end(), {"--child-case", std::to_string(k), "--child-out", out_path, "--child-part", "floor"});
      long frss = 0;
      const int frc = spawn(fa, &frss, nullptr);
      json f = orb::bench::read_json_file(out_path);
      std::remove(out_path.c_str());
      if (frc != 0 || !f.is_object() || f.contains("error"))
        c["floor"] = {{"error", f.is_object() && f.contains("error") ? f["error"] : json("floor child failed")}};
      else c["floor"] = f;
      c["floor"]["child_maxrss_kb"] = frss;
    }
    if (!cgal_exe.empty()) {
      const int V = c.value("vertices", 0);
      if (V > o.cgal_max_vertices) {
        c["cgal"] = {{"skipped", "more than --cgal-max-vertices " + std::to_string(o.cgal_max_vertices)}};
      } else {
        const std::string cg_out = tmpdir + "/cgal" + std::to_string(k) + ".json";
        std::string cones;
        for (int v : c["path_marks"]) cones += (cones.empty() ? "" : ",") + std::to_string(v);
        std::vector<std::string> a = {cgal_exe, "--type", orb::bench::cgal_type_for(group.conway), "--cones", cones,
                                      "--solver", o.cgal_solver, "--out", cg_out};
        if (c.contains("seams_file")) a.insert(a.end(), {"--seams", c["seams_file"].get<std::string>()});
        if (mc.file.empty()) {
          char nb[32];
          std::snprintf(nb, sizeof nb, "%.17g", o.noise);
          a.insert(a.end(), {"--size", std::to_string(mc.target), "--noise", nb, "--seed", std::to_string(o.seed)});
        } else {
          a.insert(a.end(), {"--mesh", mc.file});
        }
        std::fprintf(stderr, "orbifold_bench: [%zu/%zu] %s: CGAL peer ...\n", k + 1, o.cases.size(), mc.label().c_str());
        const int crc = spawn(a, nullptr, nullptr);
        json g = orb::bench::read_json_file(cg_out);
        std::remove(cg_out.c_str());
        if (crc == 0 && g.is_object()) c["cgal"] = g;
        else c["cgal"] = {{"error", g.is_object() && g.contains("error") ? g["error"].get<std::string>()
                                                                          : "peer exited with status " + std::to_string(crc)}};
      }
    }
    if (c.contains("seams_file")) {
      std::remove(c["seams_file"].get<std::string>().c_str());
      c.erase("seams_file");
    }
    cases.push_back(c);
  }
  rmdir(tmpdir.c_str());
  json all = {{"meta", meta}, {"cases", cases}};
  if (o.markdown) {
    std::printf("## orbifold_bench: group %s, %s weights, %s (git %s, %s)\n", group.conway.c_str(),
                orb::to_string(o.weights), orb::to_string(o.solver), orb::git_revision().c_str(),
                meta["date"].get<std::string>().c_str());
    std::printf("\nallocator: GLIBC_TUNABLES=%s (set by orb::tune_allocator for every process of the run, the "
                "floor and the CGAL peer included)\n",
                meta["glibc_tunables"].get<std::string>().empty() ? "(unset)" : meta["glibc_tunables"].get<std::string>().c_str());
    print_tables(cases);
  }
  if (!o.json_out.empty()) {
    orb::write_text_file_atomic(o.json_out, all.dump(2) + "\n");
    std::fprintf(stderr, "orbifold_bench: wrote %s\n", o.json_out.c_str());
  }
  bool ok = true;
  for (const auto& c : cases) ok &= !c.contains("error");
  return ok ? 0 : 1;
}

int child_main(const Options& o) {
  json out;
  int rc = 0;
  const std::string tmpdir = o.child_out.substr(0, o.child_out.find_last_of('/'));
  try {
    if (o.child_case < 0 || o.child_case >= static_cast<int>(o.cases.size())) throw orb::InputError("bad case index");
    const MeshCase& mc = o.cases[o.child_case];
    if (o.child_part == "floor") out = run_floor_child(o, mc);
    else out = run_child(o, mc, tmpdir.empty() ? "." : tmpdir);
  } catch (const std::exception& e) {
    out = {{"error", e.what()}};
    rc = 3;
  }
  try {
    orb::write_text_file_atomic(o.child_out, out.dump() + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orbifold_bench child: %s\n", e.what());
    return 4;
  }
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  orb::tune_allocator(argv);  // re-executes once with allocator tunables (process_tuning.h)
  try {
    const Options o = parse_args(argc, argv);
    if (o.child_case >= 0) return child_main(o);
    return parent_main(o, argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "orbifold_bench: %s\n", e.what());
    return 2;
  }
}
