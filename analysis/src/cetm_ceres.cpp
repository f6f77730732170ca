// Ceres as the alternative CETM minimizer: the energy's gradient Theta(u) - target as a
// nonlinear least-squares problem (its Jacobian is the new metric's cotan Laplacian), solved by
// Levenberg-Marquardt. A zero residual is the energy's minimizer (E is convex).
#include <ceres/ceres.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include "orbifold/analysis/cetm_minimize.h"
#include "orbifold/core/errors.h"

namespace orb {
namespace {

/// Residual Theta_v(u) - target_v over the parameter blocks of v's one-ring (block b = ring[b]).
class AngleSumResidual : public ceres::CostFunction {
public:
  AngleSumResidual(const CetmProblem& p, int v, std::vector<int> faces, std::vector<int> ring)
      : p_(p), v_(v), faces_(std::move(faces)), ring_(std::move(ring)) {
    set_num_residuals(1);
    for (size_t b = 0; b < ring_.size(); ++b) mutable_parameter_block_sizes()->push_back(1);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    double theta = 0;
    if (jacobians)
      for (size_t b = 0; b < ring_.size(); ++b)
        if (jacobians[b]) jacobians[b][0] = 0;
    for (int f : faces_) {
      int blk[3], c = -1;
      Eigen::Vector3d uf;
      for (int k = 0; k < 3; ++k) {
        const int w = p_.F(f, k);
        blk[k] = block_of(w);
        uf[k] = parameters[blk[k]][0];
        if (w == v_) c = k;
      }
      Eigen::Vector3d lam, ang, hc;
      for (int k = 0; k < 3; ++k) lam[k] = p_.lambda(f, k) + uf[(k + 1) % 3] + uf[(k + 2) % 3];
      cetm_triangle_angles(lam, ang, hc);
      theta += ang[c];
      if (jacobians) {
        // d a_c / d u_j = half cot at the third corner k; d a_c / d u_c = -(sum of the two).
        const int j = (c + 1) % 3, k = (c + 2) % 3;
        if (jacobians[blk[j]]) jacobians[blk[j]][0] += hc[k];
        if (jacobians[blk[k]]) jacobians[blk[k]][0] += hc[j];
        if (jacobians[blk[c]]) jacobians[blk[c]][0] -= hc[j] + hc[k];
      }
    }
    residuals[0] = theta - p_.target[v_];
    return std::isfinite(residuals[0]);
  }

private:
  int block_of(int w) const {
    for (size_t b = 0; b < ring_.size(); ++b)
      if (ring_[b] == w) return static_cast<int>(b);
    ORB_ASSERT(false, "CETM ceres: face vertex outside the one-ring");
    return 0;
  }
  const CetmProblem& p_;
  int v_;
  std::vector<int> faces_, ring_;
};

}  // namespace

CetmMinimization cetm_ceres(const CetmProblem& p, const CetmOptions& o, int gauge) {
  std::string why;
  if (!o.valid(&why)) throw InputError("CETM options: " + why);
  const int nv = p.num_vertices();
  if (gauge < 0 || gauge >= nv) throw InputError("CETM: gauge vertex " + std::to_string(gauge) + " is not a vertex");
  const auto t0 = std::chrono::steady_clock::now();
  CetmMinimization r;
  r.u = Eigen::VectorXd::Zero(nv);
  std::vector<std::vector<int>> faces_of(nv), ring(nv);
  for (int f = 0; f < p.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int v = p.F(f, k);
      faces_of[v].push_back(f);
      for (int j = 0; j < 3; ++j) {
        const int w = p.F(f, j);
        if (std::find(ring[v].begin(), ring[v].end(), w) == ring[v].end()) ring[v].push_back(w);
      }
    }
  r.error_history.push_back(cetm_max_angle_error(p, r.u));
  ceres::Problem problem;
  for (int v = 0; v < nv; ++v) problem.AddParameterBlock(&r.u[v], 1);
  for (int v = 0; v < nv; ++v) {
    if (faces_of[v].empty()) continue;
    std::vector<double*> blocks;
    for (int w : ring[v]) blocks.push_back(&r.u[w]);
    problem.AddResidualBlock(new AngleSumResidual(p, v, faces_of[v], ring[v]), nullptr, blocks);
  }
  problem.SetParameterBlockConstant(&r.u[gauge]);
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = o.max_iterations;
  // Stop on the angle error only (checked below): the cost is 1/2 sum of squared errors, so a
  // max error of tol means a cost of at most #V tol^2 / 2.
  so.function_tolerance = 1e-30;
  so.gradient_tolerance = 1e-30;
  so.parameter_tolerance = 1e-30;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  struct StopAtTolerance : public ceres::IterationCallback {
    const CetmProblem* p;
    const Eigen::VectorXd* u;
    double tol;
    std::vector<double>* history;
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
      if (s.iteration == 0) return ceres::SOLVER_CONTINUE;
      const double e = cetm_max_angle_error(*p, *u);
      history->push_back(e);
      return e <= tol ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
    }
  } stop;
  stop.p = &p;
  stop.u = &r.u;
  stop.tol = o.angle_tolerance;
  stop.history = &r.error_history;
  so.update_state_every_iteration = true;
  so.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  if (r.error_history.back() > o.angle_tolerance) ceres::Solve(so, &problem, &summary);
  const CetmEvaluation ev = cetm_evaluate(p, r.u, false);
  r.max_angle_error = ev.gradient.size() ? ev.gradient.cwiseAbs().maxCoeff() : 0.0;
  r.energy = ev.energy;
  r.violated = ev.violated;
  r.iterations = summary.iterations.empty() ? 0 : static_cast<int>(summary.iterations.size()) - 1;
  r.converged = r.max_angle_error <= o.angle_tolerance;
  r.solver = "ceres levenberg-marquardt, sparse normal cholesky";
  if (!r.converged) r.message = "ceres stopped: " + summary.message;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace orb
