#pragma once
// Edge weights of the convex-combination (Tutte) equations, computed once, in one place.
#include <string>
#include <vector>
#include <Eigen/Dense>
#include "orbifold/core/mesh.h"
#include "orbifold/core/name_table.h"

namespace orb {

enum class WeightType { Uniform, Cotan, MeanValue };
const char* to_string(WeightType w);                   ///< "uniform", "cotan", "mvc"
WeightType weight_type_from_string(const std::string&);  ///< throws InputError listing the values
const std::vector<WeightType>& all_weight_types();
template <> const NameTable<WeightType>& name_table<WeightType>();  ///< core/name_table.h
inline bool is_symmetric(WeightType w) { return w != WeightType::MeanValue; }

/// What to do with negative cotan edge weights (measured in README "Negative cotan weights").
/// Every policy but Keep gives non-negative weights; Authors, Floor and MeanValueFallback
/// positive ones (Tutte's theorem applies); Clamp can leave zero weights (collapsed faces).
enum class NegativeWeightPolicy {
  Keep,               ///< "keep": use them as they are (the system may flip faces or be indefinite)
  Clamp,              ///< "clamp": negative summed edge weights set to 0 (as CGAL does)
  Authors,            ///< "authors": the authors' Matlab code: every negative off-diagonal entry of
                      ///< the cut mesh's cotan Laplacian set to +0.01 (needs the cut edges)
  Floor,              ///< "floor": negative summed edge weights of the glued mesh set to +0.01
                      ///< (the authors' value, independent of where the cut runs)
  MeanValueFallback,  ///< "mvc": mean-value weights for the whole mesh if any edge is negative
};
const char* to_string(NegativeWeightPolicy p);  ///< "keep", "clamp", "authors", "floor", "mvc"
/// Inverse of to_string(NegativeWeightPolicy); throws InputError listing the valid names.
NegativeWeightPolicy negative_policy_from_string(const std::string&);
const std::vector<NegativeWeightPolicy>& all_negative_policies();
template <> const NameTable<NegativeWeightPolicy>& name_table<NegativeWeightPolicy>();  ///< core/name_table.h
/// Policies whose weights can stay negative, so the map can flip (only Keep).
inline bool can_flip(NegativeWeightPolicy p) { return p == NegativeWeightPolicy::Keep; }
/// What a policy that can flip falls back to when the check finds a flip: positive weights.
constexpr NegativeWeightPolicy kFlipFreePolicy = NegativeWeightPolicy::MeanValueFallback;
/// The weight the authors' code (and Floor) puts in place of a negative one (cot units).
constexpr double kAuthorsNegativeWeight = 0.01;

/// Per-face directed weight contributions, #F by 6. For side k of face f (from a=F(f,k) to
/// b=F(f,k+1)): column 2k is the weight of neighbour b in the row of a, column 2k+1 the weight
/// of a in the row of b. The Laplacian row of a vertex sums the contributions of its faces, so a
/// mesh cut along seams inherits exactly the glued weights face by face.
using FaceWeights = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

struct WeightStats {
  NegativeWeightPolicy policy = NegativeWeightPolicy::Keep;  ///< the policy that was applied
  int negative_edges = 0;    ///< edges whose summed (glued) weight was < 0 (before the policy)
  int clamped_edges = 0;     ///< Laplacian entries the policy replaced (Authors: of the cut mesh)
  bool fell_back_to_mvc = false;
};

/// Computes the weights. Precondition: no zero-area faces (the mesh report rejects them).
/// cut_edges (#E, nonzero = cut; may be null = no cut) is read by the Authors policy only: a cut
/// edge's two sides are separate entries of the cut mesh's Laplacian. Throws MeshError if a
/// weight is not finite (names the face).
FaceWeights compute_face_weights(const TriMesh& m, const EdgeTopology& topo, WeightType type,
                                 NegativeWeightPolicy policy = NegativeWeightPolicy::Floor,
                                 WeightStats* stats = nullptr, const std::vector<char>* cut_edges = nullptr);

}  // namespace orb
