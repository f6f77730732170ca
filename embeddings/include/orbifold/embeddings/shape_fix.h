#pragma once
// The shape fix (Aigerman & Lipman 2015, type (iv)): the linear map L applied after a planar map
// that minimizes the area-weighted LSCM energy sum_f area_f LSCM(L J_f) — any 2x2 map (a 4x4
// eigenproblem; o, 2222) or a diagonal one (1-modulus groups) — normalized to det L = 1.
#include <string>
#include <vector>
#include <Eigen/Core>
#include "orbifold/core/mesh.h"
#include "orbifold/groups/group.h"
#include "orbifold/core/name_table.h"

namespace orb {

/// Face weights of the LSCM energy: the 3D face areas (the paper's energy, the default) or 1 per
/// face (as the authors' Matlab code does, to reproduce their numbers).
enum class ShapeFixWeights { Area, Uniform };
const char* to_string(ShapeFixWeights w);                      ///< "area", "uniform"
ShapeFixWeights shape_fix_weights_from_string(const std::string& s);  ///< throws InputError
const std::vector<ShapeFixWeights>& all_shape_fix_weights();
template <> const NameTable<ShapeFixWeights>& name_table<ShapeFixWeights>();  ///< core/name_table.h

/// LSCM energies of the identity and of the returned map (normalized by |vec L|^2).
struct ShapeFixEnergy {
  double before = 0, after = 0;
};

/// The LSCM-minimizing linear map for per-face Jacobians J (#F, 2 by 2; non-finite ones skipped)
/// and face areas (#F). kind Affine: upper triangular with a positive diagonal (the rotation
/// ambiguity removed by QR); Diagonal: diag(s1, s2) with a positive trace; None: the identity.
/// det = 1. An orientation-reversing minimizer is not usable: the identity comes back.
Eigen::Matrix2d lscm_shape_map(const std::vector<Eigen::Matrix2d>& J, const Eigen::VectorXd& area, ShapeFix kind,
                               ShapeFixEnergy* energy = nullptr);

/// The same for a map of a mesh: 3D faces V/F3 (#F by 3 into V), plane faces uv/Fuv (#F by 3 into uv),
/// faces weighted by `weights`. kind None gives the identity and the map's own energy.
Eigen::Matrix2d lscm_shape_map(const RowMat3d& V, const RowMat3i& F3, const RowMat2d& uv, const RowMat3i& Fuv,
                               ShapeFix kind, ShapeFixEnergy* energy = nullptr,
                               ShapeFixWeights weights = ShapeFixWeights::Area);

}  // namespace orb
