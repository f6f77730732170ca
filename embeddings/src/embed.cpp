#include "orbifold/embeddings/embed.h"
#include <Eigen/CholmodSupport>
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

namespace orb {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
struct StatusName { EmbedStatus s; const char* name; };
const StatusName kStatusNames[] = {{EmbedStatus::Ok, "ok"},
                                   {EmbedStatus::InaccurateSolve, "inaccurate-solve"},
                                   {EmbedStatus::FlippedFaces, "flipped-faces"}};
}  // namespace

const char* to_string(EmbedStatus s) {
  for (const auto& e : kStatusNames) if (e.s == s) return e.name;
  ORB_ASSERT(false, "status missing from table");
}
const std::vector<EmbedStatus>& all_embed_statuses() {
  static const std::vector<EmbedStatus> v = {EmbedStatus::Ok, EmbedStatus::InaccurateSolve, EmbedStatus::FlippedFaces};
  return v;
}

bool EmbedOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (!(max_residual > 0) || !std::isfinite(max_residual)) return fail("max_residual must be a positive number");
  if (!(cg_tolerance > 0) || cg_tolerance >= 1) return fail("cg_tolerance must be in (0, 1)");
  if (!amg.valid(why)) return false;
  if (amg_min_unknowns < 0) return fail("amg_min_unknowns must be >= 0 (0 = never use AMG automatically)");
  if (!(memory_budget_mb >= 0) || !std::isfinite(memory_budget_mb)) return fail("memory_budget_mb must be >= 0 (0 = no limit)");
  if (!tile_shape.allFinite() || !(tile_shape.determinant() > 1e-12))
    return fail("tile_shape must be a finite 2x2 map with positive determinant");
  if (weights == WeightType::MeanValue &&
      needs_symmetric(solver))
    return fail(std::string("mean-value weights give a non-symmetric system; solver '") + to_string(solver) +
                "' needs a symmetric one (use umfpack, eigen-lu or auto)");
  return true;
}

MeshReport check_topology(const TriMesh& mesh, const WallpaperGroup& group) {
  MeshReport r = make_report(mesh);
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

namespace {

/// The assembled system in one of three forms, chosen from the frames (not the matrix):
/// Whole: the real n x n system; Split: every unknown moves along x or along y and no copy map
/// mixes them (diagonal linear parts), so an x system and a y system (one matrix for both when
/// equal: o, 2222); Complex: every unknown is a free (x, y) pair and every copy map is a rotation,
/// so the real system is an n/2 x n/2 Hermitian one in u = x + iy. Results agree (tested).
struct System {
  enum class Form { Whole, Split, Complex };
  Form form = Form::Whole;
  SpMat K;                       // Whole
  SpMat Kx, Ky;                  // Split (Ky empty when identical)
  bool identical = false;
  std::vector<int> xs, ys;       // Split: unknown ids of the x and y systems
  Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int> H;  // Complex
  int size() const {
    return form == Form::Whole ? static_cast<int>(K.rows())
           : form == Form::Split ? static_cast<int>(Kx.rows() + (identical ? 0 : Ky.rows()))
                                 : static_cast<int>(H.rows());
  }
};

/// The solver of one System: CHOLMOD (real or complex), another direct solver, or CG with the
/// smoothed-aggregation AMG (real or complex). Auto: AMG-CG for symmetric systems of at least
/// `amg_min` unknowns, CHOLMOD below; a non-converging AMG-CG falls back to CHOLMOD.
class Factorization {
public:
  struct Config {
    LinearSolver kind = LinearSolver::Auto;
    bool symmetric = true;
    double cg_tol = 1e-12;
    double budget_bytes = 0;
    Ordering ordering = Ordering::Auto;
    int amg_min = 0;
    AmgOptions amg;
  };

  void setup(System sys, const Config& cfg, double* t_analyze, double* t_factor) {
    sys_ = std::move(sys);
    cfg_ = cfg;
    fallback_ = false;
    *t_analyze = *t_factor = 0;
    if (sys_.size() == 0) return;
    kind_ = cfg.kind;
    if (kind_ == LinearSolver::Auto)
      kind_ = !cfg.symmetric ? LinearSolver::UmfpackLU
              : (cfg.amg_min > 0 && sys_.size() >= cfg.amg_min) ? LinearSolver::AmgCG
                                                                 : LinearSolver::Cholmod;
    auto_amg_ = cfg.kind == LinearSolver::Auto && kind_ == LinearSolver::AmgCG;
    if (sys_.form == System::Form::Complex && kind_ != LinearSolver::AmgCG && kind_ != LinearSolver::Cholmod)
      throw InputError(std::string("internal: complex form with solver ") + to_string(kind_));
    try {
      build(t_analyze, t_factor);
    } catch (const SolverError&) {
      if (!auto_amg_) throw;
      fall_back(t_analyze, t_factor, "the AMG setup failed");
    }
  }

  /// guess: a starting point for the iterative paths (ignored by the direct ones), or null.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs, const Eigen::VectorXd* guess = nullptr) {
    try {
      return solve_once(rhs, guess);
    } catch (const SolverError&) {
      if (!auto_amg_ || fallback_) throw;
      double ta = 0, tf = 0;
      fall_back(&ta, &tf, "AMG-CG did not converge");
      return solve_once(rhs, guess);
    }
  }

  /// Auto chose AMG-CG and has not fallen back yet: the caller may still ask for CHOLMOD.
  bool can_fall_back() const { return auto_amg_ && !fallback_; }
  /// Switch auto's AMG-CG to CHOLMOD (factors now); why goes into description().
  void use_direct(double* t_analyze, double* t_factor, const std::string& why) { fall_back(t_analyze, t_factor, why); }
  double predicted_bytes() const { return predicted_bytes_; }
  int iterations() const { return iterations_; }
  double residual() const { return residual_; }

  std::string description() const {
    std::string d;
    if (sys_.form == System::Form::Complex) {
      d = zamg_ ? "conjugate gradient, " + zamg_->description() + " preconditioner" : "CHOLMOD supernodal Cholesky";
      d += ", complex Hermitian (rotation group: u = x + iy)";
    } else {
      const SparseSolve* s = sys_.form == System::Form::Split ? sx_.get() : whole_.get();
      d = zamg_ ? "conjugate gradient, " + zamg_->description() + " preconditioner, x + iy as one right-hand side"
          : s   ? s->description()
                : "none (no unknowns)";
      if (sys_.form == System::Form::Split)
        d += sys_.identical ? ", x/y decoupled, one factor for both coordinates" : ", x/y decoupled, two factors";
    }
    if (fallback_) d += " (auto: " + fallback_why_ + "; fell back to CHOLMOD)";
    return d;
  }

private:
  void check_budget(double more) {
    predicted_bytes_ += more;
    if (cfg_.budget_bytes > 0 && predicted_bytes_ > cfg_.budget_bytes) {
      std::ostringstream m;
      m.precision(4);
      m << "the factorization would need about " << predicted_bytes_ / 1048576.0 << " MB, over the memory budget of "
        << cfg_.budget_bytes / 1048576.0 << " MB (raise memory_budget_mb, or use the iterative solver 'amg')";
      throw SolverError(m.str());
    }
  }

  void build(double* t_analyze, double* t_factor) {
    predicted_bytes_ = 0;
    zamg_.reset();
    zchol_.reset();
    whole_.reset();
    sx_.reset();
    sy_.reset();
    auto run = [&](std::unique_ptr<SparseSolve>& s, const SpMat& A) {
      s = std::make_unique<SparseSolve>(kind_, cfg_.symmetric, cfg_.cg_tol);
      s->set_amg_options(cfg_.amg);
      auto t0 = Clock::now();
      s->set_ordering(cfg_.ordering);
      s->analyze(A);
      *t_analyze += seconds_since(t0);
      check_budget(s->predicted_factor_bytes());
      t0 = Clock::now();
      s->factorize(A);
      *t_factor += seconds_since(t0);
    };
    switch (sys_.form) {
      case System::Form::Whole: run(whole_, sys_.K); break;
      case System::Form::Split:
        if (sys_.identical && kind_ == LinearSolver::AmgCG) {
          // One hierarchy, and x + iy as one complex right-hand side: CG then solves both
          // coordinates in the same iterations, reading the (real) matrix once per iteration.
          const ZMat H = sys_.Kx.cast<std::complex<double>>();
          check_budget(2.5 * static_cast<double>(H.nonZeros()) * (sizeof(double) + sizeof(int)) +
                       16.0 * H.rows() * sizeof(std::complex<double>));
          zamg_ = std::make_unique<AmgSolver<std::complex<double>>>(cfg_.amg);
          const auto t0 = Clock::now();
          zamg_->setup(H);
          *t_factor += seconds_since(t0);
          break;
        }
        run(sx_, sys_.Kx);
        if (!sys_.identical) run(sy_, sys_.Ky);
        break;
      case System::Form::Complex: {
        const ZMat& H = sys_.H;
        if (kind_ == LinearSolver::AmgCG) {
          check_budget(2.5 * static_cast<double>(H.nonZeros()) * (sizeof(std::complex<double>) + sizeof(int)) +
                       16.0 * H.rows() * sizeof(std::complex<double>));
          zamg_ = std::make_unique<AmgSolver<std::complex<double>>>(cfg_.amg);
          const auto t0 = Clock::now();
          zamg_->setup(H);
          *t_factor += seconds_since(t0);
          break;
        }
        auto t0 = Clock::now();
        zchol_ = std::make_unique<ZChol>();
        zchol_->cholmod().print = 0;
        configure_cholmod_ordering(&zchol_->cholmod(), cfg_.ordering, H.rows());
        zchol_->analyzePattern(H);
        *t_analyze += seconds_since(t0);
        // Complex supernodal factor: about lnz complex values plus their row indices.
        check_budget(std::max(0.0, static_cast<double>(zchol_->cholmod().lnz)) * (sizeof(std::complex<double>) + sizeof(int)));
        t0 = Clock::now();
        zchol_->factorize(H);
        *t_factor += seconds_since(t0);
        if (zchol_->info() != Eigen::Success)
          throw SolverError("CHOLMOD complex Cholesky failed to factor the " + std::to_string(H.rows()) + "x" +
                            std::to_string(H.rows()) + " Hermitian system (not positive definite)");
        break;
      }
    }
    // CHOLMOD's factor and the AMG hierarchy keep their own copies; the other solvers point at
    // the matrix, so it stays; auto's AMG keeps it for a possible fall-back.
    if ((kind_ == LinearSolver::Cholmod || kind_ == LinearSolver::AmgCG) && !auto_amg_) {
      sys_.K = SpMat();
      sys_.Kx = SpMat();
      sys_.Ky = SpMat();
      sys_.H = ZMat();
    }
  }

  void fall_back(double* t_analyze, double* t_factor, const std::string& why) {
    ORB_ASSERT(auto_amg_, "fall-back only from auto");
    fallback_ = true;
    fallback_why_ = why;
    kind_ = LinearSolver::Cholmod;
    auto_amg_ = false;
    ORB_ASSERT(sys_.K.rows() + sys_.Kx.rows() + sys_.H.rows() > 0, "auto keeps the matrix for the fall-back");
    build(t_analyze, t_factor);
  }

  void report(const CgReport& r) {
    iterations_ = std::max(iterations_, r.iterations);
    residual_ = std::max(residual_, r.relative_residual);
    if (!r.converged) {
      std::ostringstream m;
      m << description() << ": no convergence (relative residual " << r.relative_residual << " after "
        << r.iterations << " iterations, target " << cfg_.cg_tol << ")";
      throw SolverError(m.str());
    }
  }

  Eigen::VectorXd solve_once(const Eigen::VectorXd& rhs, const Eigen::VectorXd* guess) {
    iterations_ = 0;
    residual_ = 0;
    if (sys_.form == System::Form::Complex) {
      const int m = static_cast<int>(rhs.size()) / 2;
      Eigen::VectorXcd b(m);
      for (int i = 0; i < m; ++i) b[i] = {rhs[2 * i], rhs[2 * i + 1]};
      Eigen::VectorXcd x;
      if (zamg_) {
        Eigen::MatrixXcd X, X0;
        if (guess) {
          X0.resize(m, 1);
          for (int i = 0; i < m; ++i) X0(i, 0) = {(*guess)[2 * i], (*guess)[2 * i + 1]};
        }
        CgOptions o;
        o.tolerance = cfg_.cg_tol;
        report(zamg_->solve(b, X, o, guess ? &X0 : nullptr));
        x = X.col(0);
      } else {
        x = zchol_->solve(b);
        if (zchol_->info() != Eigen::Success || !x.allFinite()) throw SolverError("CHOLMOD complex solve failed");
      }
      Eigen::VectorXd z(rhs.size());
      for (int i = 0; i < m; ++i) { z[2 * i] = x[i].real(); z[2 * i + 1] = x[i].imag(); }
      return z;
    }
    auto note = [&](const SparseSolve& s) {
      iterations_ = std::max(iterations_, s.last_iterations());
      residual_ = std::max(residual_, s.last_relative_residual());
    };
    if (sys_.form == System::Form::Whole) {
      const Eigen::MatrixXd G = guess ? Eigen::MatrixXd(*guess) : Eigen::MatrixXd();
      Eigen::VectorXd z = whole_->solve(rhs, guess ? &G : nullptr);
      note(*whole_);
      return z;
    }
    Eigen::VectorXd z(rhs.size());
    const int nx = static_cast<int>(sys_.xs.size()), ny = static_cast<int>(sys_.ys.size());
    if (sys_.identical && zamg_) {
      Eigen::VectorXcd b(nx);
      for (int i = 0; i < nx; ++i) b[i] = {rhs[sys_.xs[i]], rhs[sys_.ys[i]]};
      Eigen::MatrixXcd X, X0;
      if (guess) {
        X0.resize(nx, 1);
        for (int i = 0; i < nx; ++i) X0(i, 0) = {(*guess)[sys_.xs[i]], (*guess)[sys_.ys[i]]};
      }
      CgOptions o;
      o.tolerance = cfg_.cg_tol;
      report(zamg_->solve(b, X, o, guess ? &X0 : nullptr));
      for (int i = 0; i < nx; ++i) { z[sys_.xs[i]] = X(i, 0).real(); z[sys_.ys[i]] = X(i, 0).imag(); }
      return z;
    }
    if (sys_.identical) {
      Eigen::MatrixXd B(nx, 2);
      for (int i = 0; i < nx; ++i) { B(i, 0) = rhs[sys_.xs[i]]; B(i, 1) = rhs[sys_.ys[i]]; }
      const Eigen::MatrixXd X = sx_->solve(B);
      note(*sx_);
      for (int i = 0; i < nx; ++i) { z[sys_.xs[i]] = X(i, 0); z[sys_.ys[i]] = X(i, 1); }
      return z;
    }
    Eigen::VectorXd bx(nx), by(ny);
    for (int i = 0; i < nx; ++i) bx[i] = rhs[sys_.xs[i]];
    for (int i = 0; i < ny; ++i) by[i] = rhs[sys_.ys[i]];
    Eigen::VectorXd zx, zy;
    Eigen::MatrixXd gx, gy;
    if (guess) {
      gx.resize(nx, 1);
      gy.resize(ny, 1);
      for (int i = 0; i < nx; ++i) gx(i, 0) = (*guess)[sys_.xs[i]];
      for (int i = 0; i < ny; ++i) gy(i, 0) = (*guess)[sys_.ys[i]];
    }
    if (nx) { zx = sx_->solve(bx, guess ? &gx : nullptr); note(*sx_); }
    if (ny) { zy = sy_->solve(by, guess ? &gy : nullptr); note(*sy_); }
    for (int i = 0; i < nx; ++i) z[sys_.xs[i]] = zx[i];
    for (int i = 0; i < ny; ++i) z[sys_.ys[i]] = zy[i];
    return z;
  }

  using ZMat = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;
  using ZChol = Eigen::CholmodSupernodalLLT<ZMat, Eigen::Lower>;
  System sys_;
  Config cfg_;
  LinearSolver kind_ = LinearSolver::Cholmod;
  bool auto_amg_ = false, fallback_ = false;
  std::string fallback_why_;
  double predicted_bytes_ = 0;
  int iterations_ = 0;
  double residual_ = 0;
  std::unique_ptr<ZChol> zchol_;
  std::unique_ptr<AmgSolver<std::complex<double>>> zamg_;
  std::unique_ptr<SparseSolve> whole_, sx_, sy_;
};

}  // namespace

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
  // Frames: per mesh vertex, u_ref = P z + q with z of size k.
  std::vector<int> k, offset;
  std::vector<Eigen::Matrix2d> P;
  std::vector<Eigen::Vector2d> q;
  int n = 0;
  System sys;
  // The last solve's reference positions and shape (warm start of the next solve).
  std::vector<Eigen::Vector2d> last_uref;
  Eigen::Matrix2d last_D = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d frames_D = Eigen::Matrix2d::Constant(std::numeric_limits<double>::quiet_NaN());  // shape the frames were built for
  Factorization solver;
  std::vector<int> axis;  // per unknown: 0 along x, 1 along y, -1 mixed
  std::vector<int> corner_cut;  // 3*#F: cut vertex of original corner (f,k)

  Impl(const TriMesh& m, const WallpaperGroup& g, const std::vector<int>& marks, const EmbedOptions& o)
      : mesh(m), group(g), opt(o) {
    std::string why;
    if (!opt.valid(&why)) throw InputError("invalid embed options: " + why);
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
    const MeshReport rep = check_topology(mesh, group);
    if (opt.split_boundary_chords && rep.boundary_edges > 0) added_vertices = split_boundary_chords(mesh);
    topo = std::make_unique<EdgeTopology>(mesh);
    setup.validate = seconds_since(t0);
    t0 = Clock::now();
    oc = make_orbifold_cut(mesh, *topo, group, marks, opt.cut_seed);
    setup.cut = seconds_since(t0);
    t0 = Clock::now();
    W = compute_face_weights(mesh, *topo, opt.weights, opt.negative_weights, &wstats);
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
    const int nf = mesh.num_faces();
    corner_cut.resize(3 * nf);
    for (int f = 0; f < nf; ++f)
      for (int c = 0; c < 3; ++c) {
        const int cc = oc.cut.flipped[f] ? (c == 0 ? 0 : 3 - c) : c;
        corner_cut[3 * f + c] = oc.cut.F(f, cc);
        ORB_ASSERT(oc.cut.orig[corner_cut[3 * f + c]] == mesh.F(f, c), "corner map");
      }
    t0 = Clock::now();
    build_frames(Eigen::Matrix2d::Identity());
    assemble_matrix();
    setup.assemble = seconds_since(t0);
    factor();
  }

  void factor() {
    Factorization::Config c;
    c.kind = opt.solver;
    c.symmetric = symmetric;
    c.cg_tol = opt.cg_tolerance;
    c.budget_bytes = opt.memory_budget_mb * 1048576.0;
    c.ordering = opt.ordering;
    c.amg_min = opt.amg_min_unknowns;
    c.amg = opt.amg;
    solver.setup(std::move(sys), c, &setup.analyze, &setup.factorize);
    sys = System();
  }

  /// The tile mapped by D, with conjugated isometries.
  Tile mapped_tile(const Eigen::Matrix2d& D) const {
    Tile t = oc.tile;
    const Eigen::Matrix2d Di = D.inverse();
    for (auto& v : t.vertices) v.pos = D * v.pos;
    for (auto& s : t.sides) s.g = Isometry{D * s.g.A * Di, D * s.g.t};
    return t;
  }
  Isometry conj(const Isometry& g, const Eigen::Matrix2d& D) const {
    return Isometry{D * g.A * D.inverse(), D * g.t};
  }

  void build_frames(const Eigen::Matrix2d& D) {
    frames_D = D;
    const int nv = mesh.num_vertices();
    k.assign(nv, 0);
    offset.assign(nv, -1);
    P.assign(nv, Eigen::Matrix2d::Zero());
    q.assign(nv, Eigen::Vector2d::Zero());
    const Tile t = mapped_tile(D);
    // Pins by mesh vertex.
    std::vector<std::vector<Eigen::Vector2d>> pin_dirs(nv);
    for (const Pin& p : t.pins) {
      auto it = oc.role_vertex.find(p.role);
      ORB_ASSERT(it != oc.role_vertex.end(), "pin role has no vertex");
      for (const auto& d : p.directions) pin_dirs[it->second].push_back(d);
    }
    n = 0;
    for (int v = 0; v < nv; ++v) {
      const int r = oc.reference_copy[v];
      if (r < 0 || oc.kind[v] == VertexKind::Fixed) continue;
      std::vector<Eigen::Vector2d> rows;
      std::vector<double> vals;
      if (oc.kind[v] == VertexKind::Sliding) {
        const MirrorSide& ms = oc.mirrors[oc.mirror_side_of[r]];
        const Eigen::Vector2d p = D * ms.point, d = (D * ms.dir).normalized();
        const Eigen::Vector2d nrm(-d.y(), d.x());
        rows.push_back(nrm);
        vals.push_back(nrm.dot(p));
      }
      if (!pin_dirs[v].empty()) {
        ORB_ASSERT(oc.tile_vertex[r] >= 0, "pinned reference copy is not at a tile vertex");
        const Eigen::Vector2d pos = t.vertices[oc.tile_vertex[r]].pos;
        for (const auto& e : pin_dirs[v]) { rows.push_back(e); vals.push_back(e.dot(pos)); }
      }
      if (rows.empty()) {
        k[v] = 2;
        P[v] = Eigen::Matrix2d::Identity();
      } else if (rows.size() == 1) {
        const Eigen::Vector2d nr = rows[0].normalized();
        k[v] = 1;
        P[v].col(0) = Eigen::Vector2d(-nr.y(), nr.x());
        q[v] = nr * (vals[0] / rows[0].norm());
      } else {
        ORB_ASSERT(rows.size() == 2, "more than two constraints on one vertex");
        Eigen::Matrix2d C;
        C.row(0) = rows[0].transpose();
        C.row(1) = rows[1].transpose();
        ORB_ASSERT(std::abs(C.determinant()) > 1e-12, "parallel constraints on one vertex");
        k[v] = 0;
        q[v] = C.inverse() * Eigen::Vector2d(vals[0], vals[1]);
      }
      if (k[v] > 0) { offset[v] = n; n += k[v]; }
    }
    axis.assign(n, -1);
    for (int v = 0; v < nv; ++v)
      for (int i = 0; i < k[v]; ++i) {
        const Eigen::Vector2d d = P[v].col(i);
        axis[offset[v] + i] = std::abs(d.y()) < 1e-15 ? 0 : std::abs(d.x()) < 1e-15 ? 1 : -1;
      }
  }

  /// u_c = B_c z + b_c for cut vertex c (B_c is 2 x k).
  void copy_affine(int c, const Eigen::Matrix2d& D, const Tile& t, Eigen::Matrix2d& B, Eigen::Vector2d& b) const {
    const int v = oc.cut.orig[c];
    if (oc.kind[v] == VertexKind::Fixed || k[v] == 0) {
      if (oc.kind[v] == VertexKind::Fixed) {
        ORB_ASSERT(oc.tile_vertex[c] >= 0, "fixed copy not at a tile vertex");
        b = t.vertices[oc.tile_vertex[c]].pos;
      } else {
        const Isometry g = conj(oc.copy_map[c], D);
        b = g(q[v]);
      }
      B.setZero();
      return;
    }
    const Isometry g = conj(oc.copy_map[c], D);
    B = g.A * P[v];
    b = g.A * q[v] + g.t;
  }

  template <class F>
  void for_each_contribution(F&& fn) const {
    for (int f = 0; f < mesh.num_faces(); ++f)
      for (int s = 0; s < 3; ++s) {
        const int a = corner_cut[3 * f + s], b = corner_cut[3 * f + (s + 1) % 3];
        fn(a, b, W(f, 2 * s));
        fn(b, a, W(f, 2 * s + 1));
      }
  }

  /// Linear parts B_c of the copy maps u_c = B_c z + b_c (reference tile), per cut vertex.
  std::vector<Eigen::Matrix2d> copy_linear_parts() const {
    const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
    const Tile t = mapped_tile(I);
    const int nvc = oc.cut.num_vertices();
    std::vector<Eigen::Matrix2d> B(nvc);
    Eigen::Vector2d b;
    for (int c = 0; c < nvc; ++c) copy_affine(c, I, t, B[c], b);
    return B;
  }

  /// Which form the frames allow (see System): Split when every unknown moves along x or y and
  /// every copy map has a diagonal linear part; Complex when every unknown is a free pair and
  /// every copy map is a rotation (and the solver is one with a complex path).
  System::Form choose_form() const {
    if (!opt.decouple || n == 0) return System::Form::Whole;
    bool diagonal = true, rotation = n % 2 == 0;
    for (int a : axis) diagonal = diagonal && a >= 0;
    for (size_t v = 0; v < k.size() && rotation; ++v)
      rotation = k[v] == 0 || (k[v] == 2 && offset[v] % 2 == 0 && (P[v] - Eigen::Matrix2d::Identity()).norm() < 1e-15);
    const double tol = 1e-14;
    for (int c = 0; c < oc.cut.num_vertices() && (diagonal || rotation); ++c) {
      if (k[oc.cut.orig[c]] == 0) continue;
      const Eigen::Matrix2d& A = oc.copy_map[c].A;
      if (std::abs(A(0, 1)) > tol || std::abs(A(1, 0)) > tol) diagonal = false;
      if (std::abs(A(0, 0) - A(1, 1)) > tol || std::abs(A(0, 1) + A(1, 0)) > tol) rotation = false;
    }
    if (diagonal) return System::Form::Split;
    const bool complex_solver = symmetric && (opt.solver == LinearSolver::Auto || opt.solver == LinearSolver::Cholmod ||
                                              opt.solver == LinearSolver::AmgCG);
    if (rotation && complex_solver) return System::Form::Complex;
    return System::Form::Whole;
  }

  /// A scalar system over the vertices with idx[v] >= 0 (one unknown each, idx increasing with v):
  /// column idx[w] holds rows idx[x] for x in {w} and w's neighbours. Each contribution (a, b, w)
  /// adds w coef(a, a) at (va, va) and -w coef(a, b) at (va, vb); coef(a, b) = B_a^T B_b restricted
  /// to the system's component.
  template <class S, class Coef>
  Eigen::SparseMatrix<S, Eigen::ColMajor, int> assemble_scalar(const std::vector<int>& idx, int m, Coef&& coef) const {
    const int nv = mesh.num_vertices();
    std::vector<int> nb_start(nv + 1, 0), nb_vert;
    nb_vert.reserve(static_cast<size_t>(topo->vert_edge.size()) + nv);
    std::vector<int> tmp;
    for (int w = 0; w < nv; ++w) {
      if (idx[w] >= 0) {
        tmp.assign(1, w);
        for (int i = topo->vert_edge_start[w]; i < topo->vert_edge_start[w + 1]; ++i) {
          const int e = topo->vert_edge[i];
          const int x = topo->edge_v[e][0] == w ? topo->edge_v[e][1] : topo->edge_v[e][0];
          if (idx[x] >= 0) tmp.push_back(x);
        }
        std::sort(tmp.begin(), tmp.end());
        nb_vert.insert(nb_vert.end(), tmp.begin(), tmp.end());
      }
      nb_start[w + 1] = static_cast<int>(nb_vert.size());
    }
    Eigen::SparseMatrix<S, Eigen::ColMajor, int> M(m, m);
    M.resizeNonZeros(static_cast<Eigen::Index>(nb_vert.size()));
    int* outer = M.outerIndexPtr();
    int* inner = M.innerIndexPtr();
    S* val = M.valuePtr();
    outer[0] = 0;
    for (int w = 0; w < nv; ++w) {
      if (idx[w] < 0) continue;
      outer[idx[w] + 1] = nb_start[w + 1] - nb_start[w];
      for (int q = nb_start[w]; q < nb_start[w + 1]; ++q) inner[q] = idx[nb_vert[q]];
    }
    for (int c = 0; c < m; ++c) outer[c + 1] += outer[c];
    std::fill(val, val + nb_vert.size(), S(0));
    auto slot = [&](int row_vertex, int col_vertex) {
      const int* b = nb_vert.data() + nb_start[col_vertex];
      const int* e = nb_vert.data() + nb_start[col_vertex + 1];
      const int* it = std::lower_bound(b, e, row_vertex);
      ORB_ASSERT(it != e && *it == row_vertex, "matrix pattern misses a mesh edge");
      return static_cast<int>(it - nb_vert.data());
    };
    for_each_contribution([&](int a, int b, double w) {
      const int va = oc.cut.orig[a], vb = oc.cut.orig[b];
      if (idx[va] < 0) return;
      val[slot(va, va)] += w * coef(a, a);
      if (idx[vb] < 0) return;
      val[slot(va, vb)] -= w * coef(a, b);
    });
    return M;
  }

  void assemble_matrix() {
    const std::vector<Eigen::Matrix2d> B = copy_linear_parts();
    sys = System();
    sys.form = choose_form();
    const int nv = mesh.num_vertices();
    if (sys.form == System::Form::Whole) {
      assemble_whole(B);
      return;
    }
    if (sys.form == System::Form::Complex) {
      std::vector<int> idx(nv, -1);
      for (int v = 0; v < nv; ++v) if (k[v] == 2) idx[v] = offset[v] / 2;
      std::vector<std::complex<double>> z(B.size());
      for (size_t c = 0; c < B.size(); ++c) z[c] = {B[c](0, 0), B[c](1, 0)};
      sys.H = assemble_scalar<std::complex<double>>(idx, n / 2, [&](int a, int b) { return std::conj(z[a]) * z[b]; });
      return;
    }
    // Split: per vertex the frame column along x and along y.
    std::vector<int> col[2] = {std::vector<int>(nv, -1), std::vector<int>(nv, -1)};
    std::vector<int> idx[2] = {col[0], col[1]};
    for (int v = 0; v < nv; ++v)
      for (int i = 0; i < k[v]; ++i) {
        const int ax = axis[offset[v] + i];
        col[ax][v] = i;
        idx[ax][v] = static_cast<int>((ax == 0 ? sys.xs : sys.ys).size());
        (ax == 0 ? sys.xs : sys.ys).push_back(offset[v] + i);
      }
    auto component = [&](int ax) {
      return assemble_scalar<double>(idx[ax], static_cast<int>((ax == 0 ? sys.xs : sys.ys).size()), [&](int a, int b) {
        return B[a].col(col[ax][oc.cut.orig[a]]).dot(B[b].col(col[ax][oc.cut.orig[b]]));
      });
    };
    sys.Kx = component(0);
    // Identical when every vertex has both unknowns and the two matrices agree entry by entry.
    bool both = sys.xs.size() == sys.ys.size();
    for (int v = 0; v < nv && both; ++v) both = (col[0][v] >= 0) == (col[1][v] >= 0);
    sys.Ky = component(1);
    if (both) {
      const double diff = (sys.Kx - sys.Ky).norm(), ref = sys.Kx.norm();
      sys.identical = diff <= 1e-14 * ref;
      if (sys.identical) sys.Ky = SpMat();
    }
  }

  /// The real n x n system (form Whole). B: per cut vertex, the linear part of its copy map.
  void assemble_whole(const std::vector<Eigen::Matrix2d>& B) {
    SpMat& K = sys.K;
    // Direct CSC assembly on the vertex-adjacency pattern (no triplet sort): column (w, j) holds
    // rows (v, i) for v in {w} + neighbours of w with unknowns, in increasing unknown order.
    const int nv = mesh.num_vertices();
    std::vector<int> nb_start(nv + 1, 0), nb_vert, nb_row;
    nb_vert.reserve(static_cast<size_t>(topo->vert_edge.size()) + nv);
    nb_row.reserve(nb_vert.capacity());
    std::vector<int> tmp;
    for (int w = 0; w < nv; ++w) {
      if (k[w] > 0) {
        tmp.assign(1, w);
        for (int i = topo->vert_edge_start[w]; i < topo->vert_edge_start[w + 1]; ++i) {
          const int e = topo->vert_edge[i];
          const int x = topo->edge_v[e][0] == w ? topo->edge_v[e][1] : topo->edge_v[e][0];
          if (k[x] > 0) tmp.push_back(x);
        }
        std::sort(tmp.begin(), tmp.end());
        int rows = 0;
        for (int x : tmp) { nb_vert.push_back(x); nb_row.push_back(rows); rows += k[x]; }
      }
      nb_start[w + 1] = static_cast<int>(nb_vert.size());
    }
    K.resize(n, n);
    K.resizeNonZeros(0);
    std::vector<int> colptr(n + 1, 0);
    for (int w = 0; w < nv; ++w) {
      if (k[w] == 0) continue;
      int rows = 0;
      for (int q = nb_start[w]; q < nb_start[w + 1]; ++q) rows += k[nb_vert[q]];
      for (int j = 0; j < k[w]; ++j) colptr[offset[w] + j + 1] = rows;
    }
    for (int c = 0; c < n; ++c) colptr[c + 1] += colptr[c];
    K.resizeNonZeros(colptr[n]);
    int* outer = K.outerIndexPtr();
    int* inner = K.innerIndexPtr();
    double* val = K.valuePtr();
    for (int c = 0; c <= n; ++c) outer[c] = colptr[c];
    for (int w = 0; w < nv; ++w) {
      if (k[w] == 0) continue;
      for (int j = 0; j < k[w]; ++j) {
        int pos = colptr[offset[w] + j];
        for (int q = nb_start[w]; q < nb_start[w + 1]; ++q)
          for (int i = 0; i < k[nb_vert[q]]; ++i) inner[pos++] = offset[nb_vert[q]] + i;
      }
    }
    std::fill(val, val + colptr[n], 0.0);
    auto slot = [&](int row_vertex, int col_vertex) {
      // Row offset of row_vertex's block within col_vertex's columns.
      const int* b = nb_vert.data() + nb_start[col_vertex];
      const int* e = nb_vert.data() + nb_start[col_vertex + 1];
      const int* it = std::lower_bound(b, e, row_vertex);
      ORB_ASSERT(it != e && *it == row_vertex, "matrix pattern misses a mesh edge");
      return nb_row[it - nb_vert.data()];
    };
    for_each_contribution([&](int a, int b, double w) {
      const int va = oc.cut.orig[a], vb = oc.cut.orig[b];
      if (k[va] == 0) return;
      const Eigen::Matrix2d BaBa = B[a].transpose() * B[a];
      const int s_aa = slot(va, va);
      for (int j = 0; j < k[va]; ++j)
        for (int i = 0; i < k[va]; ++i) val[colptr[offset[va] + j] + s_aa + i] += w * BaBa(i, j);
      if (k[vb] == 0) return;
      const Eigen::Matrix2d BaBb = B[a].transpose() * B[b];
      const int s_ab = slot(va, vb);
      for (int j = 0; j < k[vb]; ++j)
        for (int i = 0; i < k[va]; ++i) val[colptr[offset[vb] + j] + s_ab + i] -= w * BaBb(i, j);
    });
  }

  Eigen::VectorXd assemble_rhs(const Eigen::Matrix2d& D) const {
    const Tile t = mapped_tile(D);
    const int nvc = oc.cut.num_vertices();
    std::vector<Eigen::Matrix2d> B(nvc);
    std::vector<Eigen::Vector2d> bb(nvc);
    for (int c = 0; c < nvc; ++c) copy_affine(c, D, t, B[c], bb[c]);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    for_each_contribution([&](int a, int b, double w) {
      const int va = oc.cut.orig[a];
      if (k[va] == 0) return;
      const Eigen::Vector2d r = w * (B[a].transpose() * (bb[b] - bb[a]));
      for (int i = 0; i < k[va]; ++i) rhs[offset[va] + i] += r[i];
    });
    return rhs;
  }

  RowMat2d reconstruct(const Eigen::VectorXd& z, const Eigen::Matrix2d& D) const {
    const Tile t = mapped_tile(D);
    const int nvc = oc.cut.num_vertices();
    RowMat2d uv(nvc, 2);
    Eigen::Matrix2d B;
    Eigen::Vector2d b;
    for (int c = 0; c < nvc; ++c) {
      copy_affine(c, D, t, B, b);
      const int v = oc.cut.orig[c];
      Eigen::Vector2d u = b;
      for (int i = 0; i < k[v]; ++i) u += B.col(i) * z[offset[v] + i];
      uv.row(c) = u.transpose();
    }
    return uv;
  }

  /// Residuals of every equation family, flips, area, distortion.
  void measure(EmbedResult& r, const Eigen::Matrix2d& D) const {
    const Tile& t = r.tile;
    const RowMat2d& uv = r.uv;
    double diam = 0;
    for (const auto& a : t.vertices)
      for (const auto& b : t.vertices) diam = std::max(diam, (a.pos - b.pos).norm());
    Residuals& res = r.residuals;
    for (const SeamPair& sp : oc.seams) {
      const Isometry g = conj(sp.g, D);
      for (size_t i = 0; i < sp.a.size(); ++i) {
        const Eigen::Vector2d ua = uv.row(sp.a[i]), ub = uv.row(sp.b[i]);
        res.twin = std::max(res.twin, (ub - g(ua)).norm());
      }
    }
    for (int c = 0; c < oc.cut.num_vertices(); ++c)
      if (oc.kind[oc.cut.orig[c]] == VertexKind::Fixed)
        res.fixed = std::max(res.fixed, (Eigen::Vector2d(uv.row(c)) - t.vertices[oc.tile_vertex[c]].pos).norm());
    for (const MirrorSide& ms : oc.mirrors) {
      const Eigen::Vector2d p = D * ms.point, d = (D * ms.dir).normalized();
      const Eigen::Vector2d nrm(-d.y(), d.x());
      for (int c : ms.vertices) res.mirror = std::max(res.mirror, std::abs(nrm.dot(Eigen::Vector2d(uv.row(c)) - p)));
    }
    // Glued harmonic residual: sum over copies of P^T A_c^T (L u)_c, per non-fixed vertex.
    const int nv = mesh.num_vertices();
    std::vector<Eigen::Vector2d> acc(nv, Eigen::Vector2d::Zero());
    std::vector<double> wsum(nv, 0.0);
    std::vector<Eigen::Matrix2d> At(oc.cut.num_vertices());
    for (int c = 0; c < oc.cut.num_vertices(); ++c) At[c] = conj(oc.copy_map[c], D).A.transpose();
    for_each_contribution([&](int a, int b, double w) {
      const int va = oc.cut.orig[a];
      if (k[va] == 0) return;
      acc[va] += w * (At[a] * (Eigen::Vector2d(uv.row(b)) - Eigen::Vector2d(uv.row(a))));
      wsum[va] += std::abs(w);
    });
    for (int v = 0; v < nv; ++v) {
      if (k[v] == 0) continue;
      const Eigen::VectorXd rv = P[v].leftCols(k[v]).transpose() * acc[v];
      res.harmonic = std::max(res.harmonic, rv.norm() / (wsum[v] * diam));
    }
    // Areas and flips.
    const double tile_area = t.area();
    double total = 0;
    const RowMat3i& F = oc.cut.F;
    for (int f = 0; f < F.rows(); ++f) {
      const Eigen::Vector2d a = uv.row(F(f, 0)), b = uv.row(F(f, 1)), c = uv.row(F(f, 2));
      const double ar = 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
      total += ar;
      // Degenerate: the sign of the area is below what double rounding can resolve, either
      // because the triangle is flat or because it collapsed to a point at the precision of the
      // coordinates (harmonic maps shrink protrusions far from the cones exponentially).
      const double eps = std::numeric_limits<double>::epsilon();
      const double tol = 8 * eps * (b - a).norm() * (c - a).norm();
      const double longest = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
      if (std::abs(ar) <= tol || longest <= 1e3 * eps * diam) ++r.degenerate_faces;
      else if (ar < 0) ++r.flipped_faces;
    }
    res.area = std::abs(total - tile_area) / tile_area;
    // Distortion.
    RowMat3i F3(F.rows(), 3);
    for (int f = 0; f < F.rows(); ++f)
      for (int j = 0; j < 3; ++j) F3(f, j) = oc.cut.orig[F(f, j)];
    const Eigen::VectorXd area3 = face_areas(mesh.V, F3);
    r.distortion.resize(F.rows());
    double wsum_a = 0, mean = 0, mx = 0;
    for (int f = 0; f < F.rows(); ++f) {
      const double d = conformal_distortion(face_jacobian(mesh.V, F3, uv, F, f));
      r.distortion[f] = d;
      mx = std::max(mx, d);
      if (std::isfinite(d)) { mean += area3[f] * d; wsum_a += area3[f]; }
    }
    r.distortion_mean = wsum_a > 0 ? mean / wsum_a : 0;
    r.distortion_max = mx;
  }

  /// LSCM-minimizing linear map (affine: any 2x2; diagonal: diag(s1,s2)), normalized to det 1.
  Eigen::Matrix2d shape_fix_map(const RowMat2d& uv, double* before, double* after) const {
    const RowMat3i& F = oc.cut.F;
    RowMat3i F3(F.rows(), 3);
    for (int f = 0; f < F.rows(); ++f)
      for (int j = 0; j < 3; ++j) F3(f, j) = oc.cut.orig[F(f, j)];
    std::vector<Eigen::Matrix2d> J(F.rows());
    for (int f = 0; f < F.rows(); ++f) J[f] = face_jacobian(mesh.V, F3, uv, F, f);
    const Eigen::Matrix4d Q = lscm_quadratic_form(J, face_areas(mesh.V, F3));
    Eigen::Vector4d l;
    if (group.shape_fix == ShapeFix::Affine) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> es(Q);
      l = es.eigenvectors().col(0);
    } else {
      Eigen::Matrix2d Q2;
      Q2 << Q(0, 0), Q(0, 3), Q(3, 0), Q(3, 3);
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(Q2);
      l = Eigen::Vector4d(es.eigenvectors()(0, 0), 0, 0, es.eigenvectors()(1, 0));
    }
    const Eigen::Vector4d id(1, 0, 0, 1);
    const double ev = l.dot(Q * l) / l.squaredNorm();
    const double e0 = id.dot(Q * id) / id.squaredNorm();
    Eigen::Matrix2d L;
    L << l[0], l[1], l[2], l[3];
    if (L.determinant() < 0) {
      // An orientation-reversing minimizer cannot be used; keep the identity.
      if (before) *before = e0;
      if (after) *after = e0;
      return Eigen::Matrix2d::Identity();
    }
    L /= std::sqrt(L.determinant());
    // The LSCM energy is invariant under rotations applied after L, so the minimizer is a whole
    // circle {R L}: take its upper-triangular member with a positive diagonal (QR), which keeps
    // the tile's first axis horizontal and makes the result independent of the eigen solver.
    if (group.shape_fix == ShapeFix::Affine) {
      Eigen::HouseholderQR<Eigen::Matrix2d> qr(L);
      Eigen::Matrix2d U = qr.matrixQR().triangularView<Eigen::Upper>();
      if (U(0, 0) < 0) U.row(0) *= -1;
      if (U(1, 1) < 0) U.row(1) *= -1;
      L = U;
    } else if (L.trace() < 0) {
      L = -L;  // the eigenvector's sign is arbitrary
    }
    if (before) *before = e0;
    if (after) *after = ev;
    return L;
  }

  /// Solve for shape D (warm-started for the iterative paths), reconstruct, shape fix, measure.
  void solve_and_measure(EmbedResult& r, const Eigen::Matrix2d& D, const Eigen::VectorXd& rhs, bool allow_fix,
                         double t_frames) {
    auto t0 = Clock::now();
    // Warm start for the iterative paths: a linear map commuting with the group takes the
    // harmonic map for one tile to the one for the mapped tile, so D D_last^-1 applied to the
    // last reference positions, read in the new frames, is the new solution up to rounding.
    Eigen::VectorXd guess;
    if (!last_uref.empty() && n > 0) {
      const Eigen::Matrix2d M = D * last_D.inverse();
      guess.resize(n);
      for (size_t v = 0; v < k.size(); ++v)
        for (int i = 0; i < k[v]; ++i) guess[offset[v] + i] = P[v].col(i).dot(M * last_uref[v] - q[v]);
    }
    const Eigen::VectorXd z = n > 0 ? solver.solve(rhs, guess.size() ? &guess : nullptr) : Eigen::VectorXd();
    r.solver = solver.description();
    r.solver_iterations = solver.iterations();
    r.solver_residual = solver.residual();
    r.uv = reconstruct(z, D);
    last_D = D;
    last_uref.assign(k.size(), Eigen::Vector2d::Zero());
    for (size_t v = 0; v < k.size(); ++v)
      if (oc.reference_copy[v] >= 0) last_uref[v] = r.uv.row(oc.reference_copy[v]).transpose();
    r.times.solve = t_frames + seconds_since(t0);
    r.shape_map = D;
    if (allow_fix && opt.shape_fix && group.shape_fix != ShapeFix::None) {
      t0 = Clock::now();
      const Eigen::Matrix2d L = shape_fix_map(r.uv, &r.lscm_before, &r.lscm_after);
      r.uv = (r.uv * L.transpose()).eval();
      r.shape_map = L * D;
      r.times.shape_fix = seconds_since(t0);
    }
    r.tile = mapped_tile(r.shape_map);
    r.cut = oc;
    t0 = Clock::now();
    measure(r, r.shape_map);
    r.times.measure = seconds_since(t0);
  }

  EmbedResult run(const Eigen::Matrix2d& D, bool allow_fix) {
    EmbedResult r;
    r.times = setup;
    r.weight_stats = wstats;
    r.weights_symmetrized = symmetrized;
    r.added_vertices = added_vertices;
    if (added_vertices > 0) {
      r.refined_mesh = mesh;
      r.refined_mesh.V = ((mesh.V * unit).rowwise() + center.transpose()).eval();
    }
    r.unknowns = n;
    r.predicted_factor_mb = solver.predicted_bytes() / 1048576.0;
    auto t0 = Clock::now();
    {
      // Frames (line offsets, pins) follow the shape; the matrix depends only on the frame
      // directions, which a shape map commuting with the point group keeps.
      if (D != frames_D) {
        const std::vector<Eigen::Matrix2d> P_before = P;
        const std::vector<int> k_before = k;
        build_frames(D);
        bool same = k == k_before;
        for (size_t v = 0; same && v < P.size(); ++v) same = (P[v] - P_before[v]).norm() < 1e-12;
        if (!same) {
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
    r.times.total = r.times.validate + r.times.cut + r.times.weights + r.times.assemble + r.times.analyze +
                    r.times.factorize + r.times.solve + r.times.shape_fix + r.times.measure;
    const double twin_tol = 1e-9 * std::sqrt(r.tile.area());
    std::ostringstream msg;
    if (r.residuals.harmonic > opt.max_residual || r.residuals.twin > twin_tol || !r.uv.allFinite()) {
      r.status = EmbedStatus::InaccurateSolve;
      msg << "residual too large (harmonic " << r.residuals.harmonic << ", twin " << r.residuals.twin
          << "): the result is not usable";
    } else if (r.flipped_faces + r.degenerate_faces > 0) {
      r.status = EmbedStatus::FlippedFaces;
      msg << r.flipped_faces << " flipped and " << r.degenerate_faces
          << " degenerate faces (flat, or collapsed below double precision far from the cones): not a bijective map"
          << (r.weight_stats.negative_edges > 0 && opt.negative_weights == NegativeWeightPolicy::Keep
                  ? " (negative cotan weights were kept)" : "");
    }
    r.message = msg.str();
    return r;
  }
};

OrbifoldSolver::OrbifoldSolver(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                               const EmbedOptions& options)
    : impl_(new Impl(mesh, group, marks, options)) {}
OrbifoldSolver::~OrbifoldSolver() = default;
OrbifoldSolver::OrbifoldSolver(OrbifoldSolver&&) noexcept = default;
namespace {
void check_shape(const Eigen::Matrix2d& D, const Tile& t, const WallpaperGroup& g) {
  if (!(D.determinant() > 1e-12)) throw InputError("tile shape map must have a positive determinant");
  for (const auto& s : t.sides)
    if ((D * s.g.A - s.g.A * D).norm() > 1e-9 * D.norm())
      throw InputError("tile shape map does not commute with the point group of " + g.conway +
                       " (" + std::to_string(g.moduli) + " moduli; rectangular groups take diag(s1,s2))");
}
}  // namespace

EmbedResult OrbifoldSolver::solve() {
  check_shape(impl_->opt.tile_shape, impl_->oc.tile, impl_->group);
  return impl_->run(impl_->opt.tile_shape, true);
}
EmbedResult OrbifoldSolver::solve_with_shape(const Eigen::Matrix2d& D) {
  check_shape(D, impl_->oc.tile, impl_->group);
  return impl_->run(D, false);
}
const OrbifoldCut& OrbifoldSolver::cut() const { return impl_->oc; }
const StageTimes& OrbifoldSolver::setup_times() const { return impl_->setup; }

EmbedResult embed(const TriMesh& mesh, const WallpaperGroup& group, const std::vector<int>& marks,
                  const EmbedOptions& options) {
  OrbifoldSolver s(mesh, group, marks, options);
  return s.solve();
}

}  // namespace orb
