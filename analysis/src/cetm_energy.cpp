#include "orbifold/analysis/cetm_energy.h"
#include <algorithm>
#include <cmath>
#include <sstream>
#include "orbifold/analysis/lobachevsky.h"
#include "orbifold/core/errors.h"

namespace orb {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// New lambda of the three sides of face f (side k opposite corner k).
Eigen::Vector3d face_lambda(const CetmProblem& p, const Eigen::VectorXd& u, int f) {
  Eigen::Vector3d lam;
  for (int k = 0; k < 3; ++k) lam[k] = p.lambda(f, k) + u[p.F(f, (k + 1) % 3)] + u[p.F(f, (k + 2) % 3)];
  return lam;
}

}  // namespace

bool cetm_triangle_angles(const Eigen::Vector3d& lam, Eigen::Vector3d& angle, Eigen::Vector3d& half_cot) {
  const double m = lam.maxCoeff();
  const Eigen::Vector3d l = ((lam.array() - m) * 0.5).exp();
  // Differences of the semi-perimeter computed directly (more accurate than s - l_k).
  const Eigen::Vector3d d(0.5 * (-l[0] + l[1] + l[2]), 0.5 * (l[0] - l[1] + l[2]), 0.5 * (l[0] + l[1] - l[2]));
  if (!(d.minCoeff() > 0)) {
    int big = 0;
    l.maxCoeff(&big);
    angle.setZero();
    angle[big] = kPi;
    half_cot.setZero();
    return false;
  }
  const double s = 0.5 * (l[0] + l[1] + l[2]);
  const double area = std::sqrt(s * d[0] * d[1] * d[2]);
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    angle[k] = 2 * std::atan2(std::sqrt(d[i] * d[j]), std::sqrt(s * d[k]));
    half_cot[k] = (l[i] * l[i] + l[j] * l[j] - l[k] * l[k]) / (8 * area);
  }
  return true;
}

namespace {

void check_u(const CetmProblem& p, const Eigen::VectorXd& u) {
  ORB_ASSERT(u.size() == p.num_vertices(), "CETM: u has the wrong length");
}

}  // namespace

CetmProblem cetm_problem(const TriMesh& m, const Eigen::VectorXd& target) {
  if (target.size() != m.num_vertices()) {
    std::ostringstream s;
    s << "CETM: " << target.size() << " target angles for " << m.num_vertices() << " vertices";
    throw InputError(s.str());
  }
  for (int v = 0; v < target.size(); ++v)
    if (!std::isfinite(target[v])) throw InputError("CETM: target angle of vertex " + std::to_string(v) + " is not finite");
  CetmProblem p;
  p.F = m.F;
  p.target = target;
  p.lambda.resize(m.num_faces(), 3);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, (k + 1) % 3), b = m.F(f, (k + 2) % 3);
      ORB_ASSERT(a >= 0 && a < m.num_vertices() && b >= 0 && b < m.num_vertices(), "CETM: face index out of range");
      const double len = (m.V.row(a) - m.V.row(b)).norm();
      if (!(len > 0) || !std::isfinite(len)) {
        std::ostringstream s;
        s << "CETM: edge " << a << "-" << b << " of face " << f << " has length " << len
          << " (the log scale factors need positive edge lengths)";
        throw MeshError(s.str());
      }
      p.lambda(f, k) = 2 * std::log(len);
    }
  return p;
}

CetmAngles cetm_angles(const CetmProblem& p, const Eigen::VectorXd& u) {
  check_u(p, u);
  CetmAngles a;
  const int nf = static_cast<int>(p.F.rows());
  a.angle.resize(nf, 3);
  a.half_cot.resize(nf, 3);
  for (int f = 0; f < nf; ++f) {
    Eigen::Vector3d ang, hc;
    if (!cetm_triangle_angles(face_lambda(p, u, f), ang, hc)) a.violated.push_back(f);
    a.angle.row(f) = ang.transpose();
    a.half_cot.row(f) = hc.transpose();
  }
  return a;
}

CetmEvaluation cetm_evaluate(const CetmProblem& p, const Eigen::VectorXd& u, bool with_hessian) {
  check_u(p, u);
  const int nv = p.num_vertices(), nf = static_cast<int>(p.F.rows());
  CetmEvaluation e;
  e.gradient = p.target;
  std::vector<Eigen::Triplet<double>> trip;
  if (with_hessian) trip.reserve(static_cast<size_t>(nf) * 12);
  double energy = 0, scale = 0;
  for (int f = 0; f < nf; ++f) {
    const Eigen::Vector3d lam = face_lambda(p, u, f);
    Eigen::Vector3d ang, hc;
    if (!cetm_triangle_angles(lam, ang, hc)) e.violated.push_back(f);
    for (int k = 0; k < 3; ++k) {
      const double t1 = ang[k] * lam[k], t2 = 2 * lobachevsky(ang[k]), t3 = 0.5 * kPi * lam[k];
      energy += t1 + t2 - t3;
      scale += std::abs(t1) + std::abs(t2) + std::abs(t3);
      e.gradient[p.F(f, k)] -= ang[k];
    }
    if (with_hessian)
      for (int k = 0; k < 3; ++k) {
        const int i = p.F(f, (k + 1) % 3), j = p.F(f, (k + 2) % 3);
        const double w = hc[k];
        trip.emplace_back(i, i, w);
        trip.emplace_back(j, j, w);
        trip.emplace_back(i, j, -w);
        trip.emplace_back(j, i, -w);
      }
  }
  for (int v = 0; v < nv; ++v) {
    energy += p.target[v] * u[v];
    scale += std::abs(p.target[v] * u[v]);
  }
  e.energy = energy;
  e.energy_scale = scale;
  if (with_hessian) {
    e.hessian.resize(nv, nv);
    e.hessian.setFromTriplets(trip.begin(), trip.end());
  }
  return e;
}

double cetm_energy(const CetmProblem& p, const Eigen::VectorXd& u) { return cetm_evaluate(p, u, false).energy; }
Eigen::VectorXd cetm_gradient(const CetmProblem& p, const Eigen::VectorXd& u) {
  return cetm_evaluate(p, u, false).gradient;
}
SpMat cetm_hessian(const CetmProblem& p, const Eigen::VectorXd& u) { return cetm_evaluate(p, u, true).hessian; }

Eigen::VectorXd cetm_angle_sums(const CetmProblem& p, const Eigen::VectorXd& u) {
  return p.target - cetm_gradient(p, u);
}

double cetm_max_angle_error(const CetmProblem& p, const Eigen::VectorXd& u) {
  const Eigen::VectorXd g = cetm_gradient(p, u);
  return g.size() ? g.cwiseAbs().maxCoeff() : 0.0;
}

}  // namespace orb
