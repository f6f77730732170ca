#include "orbifold/core/linear_solver.h"
#include <Eigen/CholmodSupport>
#include "orbifold/core/fork_safety.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include "orbifold/core/errors.h"

namespace orb {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr NameEntry<LinearSystem::Form> kFormNames[] = {{LinearSystem::Form::Whole, "whole"},
                                                         {LinearSystem::Form::Split, "split"},
                                                         {LinearSystem::Form::Complex, "complex"}};
}  // namespace

ORB_DEFINE_NAME_TABLE(LinearSystem::Form, "system form", kFormNames, all_system_forms)

LinearSystem::LinearSystem(LinearSystem&& o) { *this = std::move(o); }

LinearSystem& LinearSystem::operator=(LinearSystem&& o) {
  if (this == &o) return *this;
  form = o.form;
  identical = o.identical;
  take_matrix(K, o.K);
  take_matrix(Kx, o.Kx);
  take_matrix(Ky, o.Ky);
  take_matrix(H, o.H);
  xs = std::move(o.xs);
  ys = std::move(o.ys);
  o.xs.clear();
  o.ys.clear();
  o.form = Form::Whole;
  o.identical = false;
  return *this;
}

int LinearSystem::size() const {
  return form == Form::Whole ? static_cast<int>(K.rows())
         : form == Form::Split ? static_cast<int>(Kx.rows() + (identical ? 0 : Ky.rows()))
                               : static_cast<int>(H.rows());
}

int LinearSystem::unknowns() const {
  return form == Form::Whole ? static_cast<int>(K.rows())
         : form == Form::Split ? static_cast<int>(xs.size() + ys.size())
                               : 2 * static_cast<int>(H.rows());
}

Eigen::VectorXd LinearSystem::multiply(const Eigen::VectorXd& z) const {
  ORB_ASSERT(z.size() == unknowns(), "multiply: vector length is not the number of unknowns");
  if (form == Form::Whole) return K * z;
  Eigen::VectorXd out(z.size());
  if (form == Form::Complex) {
    const int m = static_cast<int>(H.rows());
    Eigen::VectorXcd u(m);
    for (int i = 0; i < m; ++i) u[i] = {z[2 * i], z[2 * i + 1]};
    const Eigen::VectorXcd hu = H * u;
    for (int i = 0; i < m; ++i) { out[2 * i] = hu[i].real(); out[2 * i + 1] = hu[i].imag(); }
    return out;
  }
  const SpMat& My = identical ? Kx : Ky;
  Eigen::VectorXd zx(xs.size()), zy(ys.size());
  for (size_t i = 0; i < xs.size(); ++i) zx[i] = z[xs[i]];
  for (size_t i = 0; i < ys.size(); ++i) zy[i] = z[ys[i]];
  const Eigen::VectorXd ox = Kx * zx, oy = My * zy;
  for (size_t i = 0; i < xs.size(); ++i) out[xs[i]] = ox[i];
  for (size_t i = 0; i < ys.size(); ++i) out[ys[i]] = oy[i];
  return out;
}

bool LinearSystemSolverOptions::valid(std::string* why) const {
  auto fail = [&](const std::string& m) { if (why) *why = m; return false; };
  if (!(cg_tolerance > 0) || cg_tolerance >= 1) return fail("cg_tolerance must be in (0, 1)");
  if (!amg.valid(why)) return false;
  if (amg_min_unknowns < 0) return fail("amg_min_unknowns must be >= 0 (0 = never use AMG automatically)");
  if (!(memory_budget_mb >= 0) || !std::isfinite(memory_budget_mb)) return fail("memory_budget_mb must be >= 0 (0 = no limit)");
  if (!symmetric && needs_symmetric(kind))
    return fail(std::string("solver '") + to_string(kind) + "' needs a symmetric system");
  return true;
}

/// The strategy behind LinearSystemSolver: CHOLMOD (real or complex), another direct solver, or CG with the
/// smoothed-aggregation AMG (real or complex). Auto: AMG-CG for symmetric systems of at least
/// `amg_min` unknowns, CHOLMOD below; a non-converging AMG-CG falls back to CHOLMOD.
struct LinearSystemSolver::Impl {
  struct Config {
    LinearSolver kind = LinearSolver::Auto;
    bool symmetric = true;
    double cg_tol = 1e-12;
    double budget_bytes = 0;
    Ordering ordering = Ordering::Auto;
    int amg_min = 0;
    AmgOptions amg;
  };

  void setup(LinearSystem sys, const Config& cfg, double* t_analyze, double* t_factor) {
    sys_ = std::move(sys);
    n_ = sys_.unknowns();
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
    if (sys_.form == LinearSystem::Form::Complex && kind_ != LinearSolver::AmgCG && kind_ != LinearSolver::Cholmod)
      throw InputError(std::string("internal: complex form with solver ") + to_string(kind_));
    try {
      build(t_analyze, t_factor);
    } catch (const SolverError&) {
      if (!auto_amg_) throw;
      fall_back(t_analyze, t_factor, "the AMG setup failed");
    }
  }

  /// Re-factors whole_ on its analysis when K has the analyzed pattern (see the header).
  bool refactor_same_pattern(SpMat& K, double* t_factor) {
    const bool direct = kind_ == LinearSolver::Cholmod || kind_ == LinearSolver::EigenLDLT ||
                        kind_ == LinearSolver::UmfpackLU || kind_ == LinearSolver::EigenLU;
    if (sys_.form != LinearSystem::Form::Whole || !whole_ || !direct || auto_amg_ || !K.isCompressed() ||
        K.rows() != pattern_rows_ || K.cols() != pattern_rows_ ||
        K.nonZeros() != static_cast<Eigen::Index>(pattern_inner_.size()) ||
        !std::equal(pattern_outer_.begin(), pattern_outer_.end(), K.outerIndexPtr()) ||
        !std::equal(pattern_inner_.begin(), pattern_inner_.end(), K.innerIndexPtr()))
      return false;
    // The solvers other than CHOLMOD point at the matrix: it stays in sys_ (CHOLMOD copies it).
    take_matrix(sys_.K, K);
    const auto t0 = Clock::now();
    whole_->factorize(sys_.K);
    *t_factor += seconds_since(t0);
    if (kind_ == LinearSolver::Cholmod) release_matrix(sys_.K);
    return true;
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
  /// The matrices a fall-back needs stay (sys_, or the hierarchy's fine copy); the rest goes.
  void release_factorization() {
    released_description_ = description();
    released_ = true;
    if (zamg_) {
      zamg_->release_levels();
      return;
    }
    whole_.reset();
    sx_.reset();
    sy_.reset();
    zchol_.reset();
  }
  /// Switch auto's AMG-CG to CHOLMOD (factors now); why goes into description().
  void use_direct(double* t_analyze, double* t_factor, const std::string& why) { fall_back(t_analyze, t_factor, why); }
  double predicted_bytes() const { return predicted_bytes_; }
  int iterations() const { return iterations_; }
  double residual() const { return residual_; }

  std::string description() const {
    if (released_) return released_description_;
    std::string d;
    if (sys_.form == LinearSystem::Form::Complex) {
      d = zamg_ ? "conjugate gradient, " + zamg_->description() + " preconditioner" : "CHOLMOD supernodal Cholesky";
      d += ", complex Hermitian (rotation group: u = x + iy)";
    } else {
      const SparseSolve* s = sys_.form == LinearSystem::Form::Split ? sx_.get() : whole_.get();
      d = zamg_ ? "conjugate gradient, " + zamg_->description() + " preconditioner, x + iy as one right-hand side"
          : s   ? s->description()
                : "none (no unknowns)";
      if (sys_.form == LinearSystem::Form::Split)
        d += sys_.identical ? ", x/y decoupled, one factor for both coordinates" : ", x/y decoupled, two factors";
    }
    if (fallback_) d += " (auto: " + fallback_why_ + "; fell back to CHOLMOD)";
    return d;
  }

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
    released_ = false;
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
      case LinearSystem::Form::Whole:
        run(whole_, sys_.K);
        // The pattern analyzed, for refactor() (only a compressed matrix's arrays are compared).
        pattern_rows_ = sys_.K.isCompressed() ? sys_.K.rows() : -1;
        pattern_outer_.assign(sys_.K.outerIndexPtr(), sys_.K.outerIndexPtr() + (sys_.K.isCompressed() ? sys_.K.outerSize() + 1 : 0));
        pattern_inner_.assign(sys_.K.innerIndexPtr(), sys_.K.innerIndexPtr() + (sys_.K.isCompressed() ? sys_.K.nonZeros() : 0));
        break;
      case LinearSystem::Form::Split:
        if (sys_.identical && kind_ == LinearSolver::AmgCG) {
          // One hierarchy, and x + iy as one complex right-hand side: CG then solves both
          // coordinates in the same iterations, reading the (real) matrix once per iteration.
          // The complex hierarchy straight from the real matrix (no complex copy); Kx is freed
          // once the hierarchy has its own (a fall-back rebuilds it: fine_matrix).
          check_budget(2.5 * static_cast<double>(sys_.Kx.nonZeros()) * (sizeof(double) + sizeof(int)) +
                       16.0 * sys_.Kx.rows() * sizeof(std::complex<double>));
          zamg_ = std::make_unique<AmgSolver<std::complex<double>>>(cfg_.amg);
          const auto t0 = Clock::now();
          zamg_->setup_real(std::move(sys_.Kx));
          *t_factor += seconds_since(t0);
          break;
        }
        run(sx_, sys_.Kx);
        if (!sys_.identical) run(sy_, sys_.Ky);
        break;
      case LinearSystem::Form::Complex: {
        const ZMat& H = sys_.H;
        if (kind_ == LinearSolver::AmgCG) {
          check_budget(2.5 * static_cast<double>(H.nonZeros()) * (sizeof(std::complex<double>) + sizeof(int)) +
                       16.0 * H.rows() * sizeof(std::complex<double>));
          zamg_ = std::make_unique<AmgSolver<std::complex<double>>>(cfg_.amg);
          const auto t0 = Clock::now();
          zamg_->setup(std::move(sys_.H));  // H is freed once the hierarchy has its own copy
          *t_factor += seconds_since(t0);
          break;
        }
        auto t0 = Clock::now();
        note_openmp_may_have_started();  // CHOLMOD's supernodal numeric runs OpenMP regions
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
    // the matrix, so it stays. Auto's complex AMG (zamg_) rebuilds it exactly for a fall-back
    // (fine_matrix); auto's other AMG paths keep it.
    if ((kind_ == LinearSolver::Cholmod || kind_ == LinearSolver::AmgCG) && (!auto_amg_ || zamg_)) {
      release_matrix(sys_.K);
      release_matrix(sys_.Kx);
      release_matrix(sys_.Ky);
      release_matrix(sys_.H);
    }
  }

  void fall_back(double* t_analyze, double* t_factor, const std::string& why) {
    ORB_ASSERT(auto_amg_, "fall-back only from auto");
    fallback_ = true;
    fallback_why_ = why;
    kind_ = LinearSolver::Cholmod;
    auto_amg_ = false;
    if (sys_.K.rows() + sys_.Kx.rows() + sys_.H.rows() == 0 && zamg_) {
      // The hierarchy's exact copy: H for the complex form, the real Kx for the split one.
      if (sys_.form == LinearSystem::Form::Complex) take_matrix(sys_.H, zamg_->fine_matrix());
      else take_matrix(sys_.Kx, SpMat(zamg_->fine_matrix().real()));
      zamg_.reset();
    }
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
    if (sys_.form == LinearSystem::Form::Complex) {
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
    if (sys_.form == LinearSystem::Form::Whole) {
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

  using ZMat = ZSpMat;
  using ZChol = Eigen::CholmodSupernodalLLT<ZMat, Eigen::Lower>;
  LinearSystem sys_;
  int n_ = 0;
  Config cfg_;
  LinearSolver kind_ = LinearSolver::Cholmod;
  bool auto_amg_ = false, fallback_ = false;
  std::string fallback_why_;
  double predicted_bytes_ = 0;
  int iterations_ = 0;
  double residual_ = 0;
  std::unique_ptr<ZChol> zchol_;
  std::unique_ptr<AmgSolver<std::complex<double>>> zamg_;
  bool released_ = false;  // release_factorization(): no solve until a new build()
  std::string released_description_;
  std::unique_ptr<SparseSolve> whole_, sx_, sy_;
  Eigen::Index pattern_rows_ = -1;              // Whole: the analyzed pattern (refactor)
  std::vector<int> pattern_outer_, pattern_inner_;
};


LinearSystemSolver::LinearSystemSolver() : impl_(new Impl) {}
LinearSystemSolver::~LinearSystemSolver() = default;
LinearSystemSolver::LinearSystemSolver(LinearSystemSolver&&) noexcept = default;
LinearSystemSolver& LinearSystemSolver::operator=(LinearSystemSolver&&) noexcept = default;

void LinearSystemSolver::setup(LinearSystem system, const LinearSystemSolverOptions& o, double* t_analyze,
                               double* t_factor) {
  std::string why;
  if (!o.valid(&why)) throw InputError("invalid linear solver options: " + why);
  Impl::Config c;
  c.kind = o.kind;
  c.symmetric = o.symmetric;
  c.cg_tol = o.cg_tolerance;
  c.budget_bytes = o.memory_budget_mb * 1048576.0;
  c.ordering = o.ordering;
  c.amg_min = o.amg_min_unknowns;
  c.amg = o.amg;
  double ta = 0, tf = 0;
  impl_->setup(std::move(system), c, &ta, &tf);
  if (t_analyze) *t_analyze += ta;
  if (t_factor) *t_factor += tf;
}

void LinearSystemSolver::setup(SpMat K, const LinearSystemSolverOptions& o, double* t_analyze, double* t_factor) {
  LinearSystem s;
  s.form = LinearSystem::Form::Whole;
  take_matrix(s.K, K);
  setup(std::move(s), o, t_analyze, t_factor);
}

bool LinearSystemSolver::refactor(SpMat K, const LinearSystemSolverOptions& o, double* t_analyze, double* t_factor) {
  double tf = 0;
  if (impl_->refactor_same_pattern(K, &tf)) {
    if (t_factor) *t_factor += tf;
    return true;
  }
  setup(std::move(K), o, t_analyze, t_factor);
  return false;
}

Eigen::VectorXd LinearSystemSolver::solve(const Eigen::VectorXd& rhs, const Eigen::VectorXd* guess) {
  if (rhs.size() != impl_->n_)
    throw InputError("linear solve: right-hand side has " + std::to_string(rhs.size()) + " entries, the system " +
                     std::to_string(impl_->n_) + " unknowns");
  if (impl_->n_ == 0) return Eigen::VectorXd();
  if (impl_->released_)
    throw InputError("linear solve: the factorization was released (release_factorization); set up again");
  return impl_->solve(rhs, guess);
}
void LinearSystemSolver::release_factorization() { impl_->release_factorization(); }
bool LinearSystemSolver::can_fall_back() const { return impl_->can_fall_back(); }
void LinearSystemSolver::use_direct(double* t_analyze, double* t_factor, const std::string& why) {
  double ta = 0, tf = 0;
  impl_->use_direct(&ta, &tf, why);
  if (t_analyze) *t_analyze += ta;
  if (t_factor) *t_factor += tf;
}
double LinearSystemSolver::predicted_bytes() const { return impl_->predicted_bytes(); }
int LinearSystemSolver::iterations() const { return impl_->iterations(); }
double LinearSystemSolver::residual() const { return impl_->residual(); }
int LinearSystemSolver::unknowns() const { return impl_->n_; }
std::string LinearSystemSolver::description() const { return impl_->description(); }

}  // namespace orb
