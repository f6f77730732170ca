// Newton's method with Armijo backtracking for the CETM energy.
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include "orbifold/analysis/cetm_minimize.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/linear_solver.h"

namespace orb {
namespace {

void check_inputs(const CetmProblem& p, const CetmOptions& o, int gauge) {
  std::string why;
  if (!o.valid(&why)) throw InputError("CETM options: " + why);
  if (gauge < 0 || gauge >= p.num_vertices())
    throw InputError("CETM: gauge vertex " + std::to_string(gauge) + " is not a vertex");
}

double max_abs(const Eigen::VectorXd& g) { return g.size() ? g.cwiseAbs().maxCoeff() : 0.0; }

/// H without the gauge row and column (free index = vertex index, minus one past the gauge).
SpMat drop_gauge(const SpMat& H, int gauge) {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(H.nonZeros());
  for (int c = 0; c < H.outerSize(); ++c)
    for (SpMat::InnerIterator it(H, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (r == gauge || c == gauge) continue;
      t.emplace_back(r - (r > gauge), c - (c > gauge), it.value());
    }
  SpMat R(H.rows() - 1, H.cols() - 1);
  R.setFromTriplets(t.begin(), t.end());
  return R;
}

}  // namespace

CetmMinimization cetm_newton(const CetmProblem& p, const CetmOptions& o, int gauge) {
  check_inputs(p, o, gauge);
  const auto t0 = std::chrono::steady_clock::now();
  const int nv = p.num_vertices();
  CetmMinimization r;
  r.u = Eigen::VectorXd::Zero(nv);
  LinearSystemSolverOptions lo = linear_solver_options_of(o, true);
  CetmEvaluation ev = cetm_evaluate(p, r.u, true);
  // One solver for every step: the Hessian's pattern (the edges) does not change, so after the
  // first step only the numeric factorization runs (o.reuse_symbolic).
  LinearSystemSolver solver;
  bool set_up = false;
  r.max_angle_error = max_abs(ev.gradient);
  r.error_history.push_back(r.max_angle_error);
  while (r.max_angle_error > o.angle_tolerance) {
    if (r.iterations >= o.max_iterations) {
      r.message = "no convergence in " + std::to_string(o.max_iterations) + " Newton steps";
      break;
    }
    Eigen::VectorXd gf(nv - 1);
    for (int v = 0, k = 0; v < nv; ++v)
      if (v != gauge) gf[k++] = ev.gradient[v];
    // The Hessian is positive semidefinite; faces past the triangle inequality contribute nothing,
    // which can leave it singular. Then H + delta I (delta relative to the mean diagonal, raised
    // 100-fold per failure): still a descent direction, counted in `regularized`.
    const SpMat Hf = drop_gauge(ev.hessian, gauge);
    Eigen::VectorXd df;
    for (double delta = 0;;) {
      try {
        SpMat K = Hf;
        if (delta > 0) {
          SpMat I(K.rows(), K.cols());
          I.setIdentity();
          K += (delta * Hf.diagonal().cwiseAbs().mean()) * I;
        }
        if (set_up && o.reuse_symbolic) {
          r.symbolic_reused += solver.refactor(std::move(K), lo, &r.factor_seconds, &r.factor_seconds);
        } else {
          solver.setup(std::move(K), lo, &r.factor_seconds, &r.factor_seconds);
        }
        set_up = true;
        df = solver.solve(-gf);
        r.solver = solver.description();
        break;
      } catch (const SolverError& e) {
        delta = delta == 0 ? 1e-10 : delta * 100;
        if (delta > 1e-2) throw SolverError(std::string("CETM Newton: ") + e.what());
        ++r.regularized;
      }
    }
    Eigen::VectorXd d = Eigen::VectorXd::Zero(nv);
    for (int v = 0, k = 0; v < nv; ++v)
      if (v != gauge) d[v] = df[k++];
    const double slope = ev.gradient.dot(d);
    if (!(slope < 0) || !d.allFinite()) {
      std::ostringstream s;
      s << "the Newton step is not a descent direction (slope " << slope << ")";
      r.message = s.str();
      break;
    }
    // Armijo backtracking; a change within the energy's rounding error counts as a decrease
    // (near the minimum E is flat to machine precision while the gradient still shrinks).
    const double noise = 64 * std::numeric_limits<double>::epsilon() * ev.energy_scale;
    double t = 1;
    bool accepted = false;
    Eigen::VectorXd un;
    for (int h = 0; h <= o.max_halvings; ++h, t *= 0.5) {
      un = r.u + t * d;
      const double en = cetm_evaluate(p, un, false).energy;
      if (std::isfinite(en) && en <= ev.energy + o.armijo * t * slope + noise) {
        accepted = true;
        break;
      }
      ++r.halvings;
    }
    if (!accepted) {
      r.message = "the line search found no decrease in " + std::to_string(o.max_halvings) + " halvings";
      break;
    }
    r.u = un;
    ++r.iterations;
    ev = cetm_evaluate(p, r.u, true);
    r.max_angle_error = max_abs(ev.gradient);
    r.error_history.push_back(r.max_angle_error);
  }
  r.converged = r.max_angle_error <= o.angle_tolerance;
  r.energy = ev.energy;
  r.violated = ev.violated;
  if (r.solver.empty()) r.solver = "none (converged at the start)";
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

CetmMinimization cetm_minimize(const CetmProblem& p, const CetmOptions& o, int gauge) {
  return o.minimizer == CetmMinimizer::Ceres ? cetm_ceres(p, o, gauge) : cetm_newton(p, o, gauge);
}

}  // namespace orb
