#pragma once
// Edge weights of the convex-combination (Tutte) equations, computed once, in one place.
#include <string>
#include <vector>
#include <Eigen/Dense>
#include "orbifold/core/mesh.h"

namespace orb {

enum class WeightType { Uniform, Cotan, MeanValue };
const char* to_string(WeightType w);                   ///< "uniform", "cotan", "mvc"
WeightType weight_type_from_string(const std::string&);  ///< throws InputError listing the values
const std::vector<WeightType>& all_weight_types();
inline bool is_symmetric(WeightType w) { return w != WeightType::MeanValue; }

/// What to do with negative summed cotan edge weights.
enum class NegativeWeightPolicy { Keep, Clamp, MeanValueFallback };
const char* to_string(NegativeWeightPolicy p);  ///< "keep", "clamp", "mvc"
NegativeWeightPolicy negative_policy_from_string(const std::string&);
const std::vector<NegativeWeightPolicy>& all_negative_policies();

/// Per-face directed weight contributions, #F by 6. For side k of face f (from a=F(f,k) to
/// b=F(f,k+1)): column 2k is the weight of neighbour b in the row of a, column 2k+1 the weight
/// of a in the row of b. The Laplacian row of a vertex sums the contributions of its faces, so a
/// mesh cut along seams inherits exactly the glued weights face by face.
using FaceWeights = Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor>;

struct WeightStats {
  int negative_edges = 0;    ///< interior edges whose summed weight was < 0 (before the policy)
  int clamped_edges = 0;
  bool fell_back_to_mvc = false;
};

/// Computes the weights. Precondition: no zero-area faces (the mesh report rejects them).
/// Throws MeshError if a weight is not finite (names the face).
FaceWeights compute_face_weights(const TriMesh& m, const EdgeTopology& topo, WeightType type,
                                 NegativeWeightPolicy policy = NegativeWeightPolicy::Clamp,
                                 WeightStats* stats = nullptr);

}  // namespace orb
