#pragma once
// The CETM energy (Springborn, Schroeder & Pinkall 2008, "Conformal equivalence of triangle
// meshes", sec. 4): for log scale factors u (one per vertex) the new lengths are
// l~_ij = e^{(u_i + u_j)/2} l_ij, i.e. lambda~_ij = 2 log l_ij + u_i + u_j, and
//   E(u) = sum_T [ sum_k a~_k lambda~_k + 2 L(a~_k) - (pi/2) lambda~_k ] + sum_i target_i u_i
// (a~_k the new angle at corner k, lambda~_k of the side opposite it, L the Lobachevsky function).
// E is convex; dE/du_i = target_i - Theta_i(u) (Theta_i: angle sum at i in the new metric); its
// Hessian is the cotan Laplacian of the new metric, H_ij = -(cot a~_k + cot a~_l)/2. A triangle
// whose new lengths violate the triangle inequality gets angles (0, 0, pi) and no cotan weights:
// the continuous convex extension of E (the paper's sec. 3.2 failure case).
#include <vector>
#include <Eigen/Core>
#include "orbifold/core/mesh.h"
#include "orbifold/core/sparse_solve.h"

namespace orb {

using RowMat3dA = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// The data of one CETM problem: F (#F by 3), lambda(f, k) = 2 log of the original length of the
/// side of face f opposite corner k, and the target angle sum of every vertex (#V).
struct CetmProblem {
  RowMat3i F;
  RowMat3dA lambda;
  Eigen::VectorXd target;
  int num_vertices() const { return static_cast<int>(target.size()); }
};

/// The problem of mesh m with targets (#V). Throws InputError (size mismatch, a non-finite target)
/// and MeshError (a zero-length or non-finite edge, naming the face).
CetmProblem cetm_problem(const TriMesh& m, const Eigen::VectorXd& target);

/// Angles and half cotangents (cot/2) at the three corners of a triangle whose side opposite
/// corner k has length exp(lambda[k] / 2). Returns false if the lengths violate the triangle
/// inequality (then angle pi opposite the longest side, 0 at the others, half cotangents 0).
bool cetm_triangle_angles(const Eigen::Vector3d& lambda, Eigen::Vector3d& angle, Eigen::Vector3d& half_cot);

/// New-metric angles and half cotangents per corner (#F by 3 each) and the faces whose new
/// lengths violate the triangle inequality (ascending).
struct CetmAngles {
  RowMat3dA angle, half_cot;
  std::vector<int> violated;
};
/// u: #V. Scale-invariant per face (lengths are normalized before exponentiating).
CetmAngles cetm_angles(const CetmProblem& p, const Eigen::VectorXd& u);

/// Energy, gradient (#V, target - Theta) and, if requested, the Hessian (#V by #V) at u.
struct CetmEvaluation {
  double energy = 0;
  /// Sum of the magnitudes of the energy's terms: the scale of its rounding error.
  double energy_scale = 0;
  Eigen::VectorXd gradient;
  SpMat hessian;
  std::vector<int> violated;
};
CetmEvaluation cetm_evaluate(const CetmProblem& p, const Eigen::VectorXd& u, bool with_hessian);

double cetm_energy(const CetmProblem& p, const Eigen::VectorXd& u);
Eigen::VectorXd cetm_gradient(const CetmProblem& p, const Eigen::VectorXd& u);
SpMat cetm_hessian(const CetmProblem& p, const Eigen::VectorXd& u);
/// Angle sums Theta_i (#V) in the metric of u.
Eigen::VectorXd cetm_angle_sums(const CetmProblem& p, const Eigen::VectorXd& u);
/// max_i |Theta_i(u) - target_i|.
double cetm_max_angle_error(const CetmProblem& p, const Eigen::VectorXd& u);

}  // namespace orb
