#include "orbifold/core/weights.h"
#include <cmath>
#include <sstream>
#include "orbifold/core/errors.h"

namespace orb {

namespace {
constexpr NameEntry<WeightType> kWeightNames[] = {
    {WeightType::Uniform, "uniform"}, {WeightType::Cotan, "cotan"}, {WeightType::MeanValue, "mvc"}};
constexpr NameEntry<NegativeWeightPolicy> kPolicyNames[] = {{NegativeWeightPolicy::Keep, "keep"},
                                                            {NegativeWeightPolicy::Clamp, "clamp"},
                                                            {NegativeWeightPolicy::Authors, "authors"},
                                                            {NegativeWeightPolicy::Floor, "floor"},
                                                            {NegativeWeightPolicy::MeanValueFallback, "mvc"}};
}  // namespace

ORB_DEFINE_NAME_TABLE(WeightType, "weights", kWeightNames, all_weight_types)
WeightType weight_type_from_string(const std::string& s) {
  if (s == "cot" || s == "cotangent") return WeightType::Cotan;  // aliases
  if (s == "mean-value" || s == "meanvalue") return WeightType::MeanValue;
  return value_of<WeightType>(s);
}
ORB_DEFINE_NAME_TABLE(NegativeWeightPolicy, "negative-weight policy", kPolicyNames, all_negative_policies)
NegativeWeightPolicy negative_policy_from_string(const std::string& s) { return value_of<NegativeWeightPolicy>(s); }

namespace {
void fill(const TriMesh& m, const EdgeTopology& topo, WeightType type, FaceWeights& W) {
  const int nf = m.num_faces();
  W.resize(nf, 6);
  for (int f = 0; f < nf; ++f) {
    Eigen::Vector3d p[3];
    for (int k = 0; k < 3; ++k) p[k] = m.V.row(m.F(f, k)).transpose();
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      switch (type) {
        case WeightType::Uniform: {
          const int e = topo.face_edge[3 * f + k];
          const double w = topo.is_boundary(e) ? 1.0 : 0.5;
          W(f, 2 * k) = w;
          W(f, 2 * k + 1) = w;
          break;
        }
        case WeightType::Cotan: {
          // angle at corner k2, opposite side k (p[k] -> p[k1])
          const Eigen::Vector3d a = p[k] - p[k2], b = p[k1] - p[k2];
          const double c = 0.5 * a.dot(b) / a.cross(b).norm();
          W(f, 2 * k) = c;
          W(f, 2 * k + 1) = c;
          break;
        }
        case WeightType::MeanValue: {
          // row of p[k]: tan(theta_k / 2) / |e|, theta_k = angle at k; row of p[k1]: angle at k1.
          auto half_tan = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
            const double s = u.cross(v).norm(), c = u.dot(v);
            // tan(theta/2) = sin / (1 + cos) with normalized vectors = s / (|u||v| + c)
            return s / (u.norm() * v.norm() + c);
          };
          const Eigen::Vector3d e = p[k1] - p[k];
          const double len = e.norm();
          W(f, 2 * k) = half_tan(p[k1] - p[k], p[k2] - p[k]) / len;
          W(f, 2 * k + 1) = half_tan(p[k] - p[k1], p[k2] - p[k1]) / len;
          break;
        }
      }
    }
  }
  for (int f = 0; f < nf; ++f)
    for (int j = 0; j < 6; ++j)
      if (!std::isfinite(W(f, j))) {
        std::ostringstream s;
        s << to_string(type) << " weight of face " << f << " is not finite (degenerate triangle "
          << m.F(f, 0) << "," << m.F(f, 1) << "," << m.F(f, 2) << ")";
        throw MeshError(s.str());
      }
}
}  // namespace

FaceWeights compute_face_weights(const TriMesh& m, const EdgeTopology& topo, WeightType type,
                                 NegativeWeightPolicy policy, WeightStats* stats,
                                 const std::vector<char>* cut_edges) {
  FaceWeights W;
  fill(m, topo, type, W);
  WeightStats st;
  st.policy = policy;
  if (cut_edges) ORB_ASSERT(static_cast<int>(cut_edges->size()) == topo.num_edges(), "cut_edges is not #E");
  if (type == WeightType::Cotan) {
    // Sum per edge (both faces); negative sums are the hazard, single negative halves are fine.
    const int nf = m.num_faces(), ne = topo.num_edges();
    std::vector<double> sum(ne, 0.0);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) sum[topo.face_edge[3 * f + k]] += W(f, 2 * k);
    for (int e = 0; e < ne; ++e) if (sum[e] < 0) ++st.negative_edges;
    auto set_side = [&](int f, int k, double w) { W(f, 2 * k) = W(f, 2 * k + 1) = w; };
    auto sides_of = [&](int e) { return topo.is_boundary(e) ? 1 : 2; };
    switch (policy) {
      case NegativeWeightPolicy::Keep: break;
      case NegativeWeightPolicy::Clamp:
      case NegativeWeightPolicy::Floor: {
        // The edge's summed weight becomes `to`, shared equally by its faces.
        const double to = policy == NegativeWeightPolicy::Clamp ? 0.0 : kAuthorsNegativeWeight;
        for (int f = 0; f < nf; ++f)
          for (int k = 0; k < 3; ++k) {
            const int e = topo.face_edge[3 * f + k];
            if (sum[e] < 0) set_side(f, k, to / sides_of(e));
          }
        st.clamped_edges = st.negative_edges;
        break;
      }
      case NegativeWeightPolicy::Authors: {
        // The cut mesh's Laplacian: an uncut edge is one entry (both faces), each side of a cut
        // edge (and a mesh-boundary edge) its own. Negative entries become +0.01.
        for (int f = 0; f < nf; ++f)
          for (int k = 0; k < 3; ++k) {
            const int e = topo.face_edge[3 * f + k];
            const bool own_entry = topo.is_boundary(e) || (cut_edges && (*cut_edges)[e]);
            if (own_entry) {
              if (W(f, 2 * k) < 0) { set_side(f, k, kAuthorsNegativeWeight); ++st.clamped_edges; }
            } else if (sum[e] < 0) {
              set_side(f, k, 0.5 * kAuthorsNegativeWeight);
              if (topo.edge_face[e][0] == f) ++st.clamped_edges;  // count the entry once
            }
          }
        break;
      }
      case NegativeWeightPolicy::MeanValueFallback:
        if (st.negative_edges > 0) {
          fill(m, topo, WeightType::MeanValue, W);
          st.fell_back_to_mvc = true;
        }
        break;
    }
  }
  if (stats) *stats = st;
  return W;
}

}  // namespace orb
