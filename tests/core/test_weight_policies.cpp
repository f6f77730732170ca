// Negative cotan weight policies: each one computed independently here and compared, over every
// value of the policy table.
#include <gtest/gtest.h>
#include <map>
#include <set>
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/weights.h"

using namespace orb;

namespace {

// A sphere stretched 20:1: obtuse triangles everywhere, many negative summed cotan weights.
TriMesh stretched_sphere() {
  TriMesh m = make_icosphere(2);
  m.V.col(0) *= 20.0;
  return m;
}

// 0.5 cot of the angle at c in triangle (a, b, c), computed from scratch.
double half_cot(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d u = a - c, v = b - c;
  return 0.5 * u.dot(v) / u.cross(v).norm();
}

// Summed weight per edge from a FaceWeights table (row-of-a direction), and per face side.
std::vector<double> edge_sums(const TriMesh& m, const EdgeTopology& t, const FaceWeights& W) {
  std::vector<double> s(t.num_edges(), 0.0);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) s[t.face_edge[3 * f + k]] += W(f, 2 * k);
  return s;
}

std::vector<double> raw_edge_sums(const TriMesh& m, const EdgeTopology& t) {
  std::vector<double> s(t.num_edges(), 0.0);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      s[t.face_edge[3 * f + k]] += half_cot(m.V.row(m.F(f, k)), m.V.row(m.F(f, (k + 1) % 3)), m.V.row(m.F(f, (k + 2) % 3)));
  return s;
}

TEST(WeightPolicies, NamesRoundTripForEveryValue) {
  std::set<std::string> names;
  for (NegativeWeightPolicy p : all_negative_policies()) {
    const std::string n = to_string(p);
    EXPECT_TRUE(names.insert(n).second) << "duplicate name " << n;
    EXPECT_EQ(negative_policy_from_string(n), p);
  }
  EXPECT_EQ(names, (std::set<std::string>{"keep", "clamp", "authors", "floor", "mvc"}));
  try {
    negative_policy_from_string("clip");
    ADD_FAILURE() << "no exception";
  } catch (const InputError& e) {
    const std::string w = e.what();
    for (const auto& n : names) EXPECT_NE(w.find(n), std::string::npos) << w;
  }
}

TEST(WeightPolicies, EveryPolicyOnAStretchedSphere) {
  const TriMesh m = stretched_sphere();
  const EdgeTopology t(m);
  const auto raw = raw_edge_sums(m, t);
  int negative = 0;
  for (double w : raw) negative += w < 0;
  ASSERT_GT(negative, 10);
  for (NegativeWeightPolicy p : all_negative_policies()) {
    SCOPED_TRACE(to_string(p));
    WeightStats st;
    const FaceWeights W = compute_face_weights(m, t, WeightType::Cotan, p, &st);
    EXPECT_EQ(st.policy, p);
    EXPECT_EQ(st.negative_edges, negative);
    EXPECT_EQ(st.fell_back_to_mvc, p == NegativeWeightPolicy::MeanValueFallback);
    const auto sums = edge_sums(m, t, W);
    for (int e = 0; e < t.num_edges(); ++e) {
      switch (p) {
        case NegativeWeightPolicy::Keep: EXPECT_NEAR(sums[e], raw[e], 1e-12); break;
        case NegativeWeightPolicy::Clamp: EXPECT_NEAR(sums[e], std::max(raw[e], 0.0), 1e-12); break;
        // No cut given: the authors' cut-mesh Laplacian is the glued one, as Floor.
        case NegativeWeightPolicy::Authors:
        case NegativeWeightPolicy::Floor: EXPECT_NEAR(sums[e], raw[e] < 0 ? 0.01 : raw[e], 1e-12); break;
        case NegativeWeightPolicy::MeanValueFallback: EXPECT_GT(sums[e], 0); break;
      }
    }
    EXPECT_EQ(st.clamped_edges, p == NegativeWeightPolicy::Keep || p == NegativeWeightPolicy::MeanValueFallback ? 0 : negative);
    // Symmetric policies: both directions of a side carry the same weight.
    if (p != NegativeWeightPolicy::MeanValueFallback)
      for (int f = 0; f < m.num_faces(); ++f)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(W(f, 2 * k), W(f, 2 * k + 1));
  }
}

// The authors' Matlab code clamps the cotan Laplacian of the *cut* mesh: a seam edge is two
// entries there, one per side. Built here from the cut mesh itself and glued back.
TEST(WeightPolicies, AuthorsClampsTheCutMeshLaplacian) {
  const TriMesh m = stretched_sphere();
  const EdgeTopology t(m);
  // Cut along every third edge (any edge set works: the cut mesh splits vertices into wedges).
  std::vector<char> cut(t.num_edges(), 0);
  for (int e = 0; e < t.num_edges(); e += 3) cut[e] = 1;
  const CutMesh cm = cut_along_edges(m, t, cut, /*orient=*/false);
  const TriMesh cmm = to_trimesh(cm, m);
  const EdgeTopology ct(cmm);
  // Cut-mesh Laplacian entries, negatives set to 0.01, then summed per original edge.
  std::vector<double> entry(ct.num_edges(), 0.0);
  for (int f = 0; f < cmm.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      entry[ct.face_edge[3 * f + k]] +=
          half_cot(cmm.V.row(cmm.F(f, k)), cmm.V.row(cmm.F(f, (k + 1) % 3)), cmm.V.row(cmm.F(f, (k + 2) % 3)));
  std::map<std::pair<int, int>, double> glued;
  int clamped = 0, split_sign_seams = 0;
  for (int e = 0; e < ct.num_edges(); ++e) {
    int a = cm.orig[ct.edge_v[e][0]], b = cm.orig[ct.edge_v[e][1]];
    if (a > b) std::swap(a, b);
    if (entry[e] < 0) ++clamped;
    glued[{a, b}] += entry[e] < 0 ? 0.01 : entry[e];
  }
  for (int e = 0; e < t.num_edges(); ++e) {
    if (!cut[e]) continue;
    const int f0 = t.edge_face[e][0], f1 = t.edge_face[e][1];
    double h[2];
    for (int s = 0; s < 2; ++s) {
      const int f = s ? f1 : f0;
      for (int k = 0; k < 3; ++k)
        if (t.face_edge[3 * f + k] == e)
          h[s] = half_cot(m.V.row(m.F(f, k)), m.V.row(m.F(f, (k + 1) % 3)), m.V.row(m.F(f, (k + 2) % 3)));
    }
    split_sign_seams += (h[0] < 0) != (h[1] < 0) && h[0] + h[1] > 0;
  }
  ASSERT_GT(split_sign_seams, 0) << "the test cut must cross an obtuse side whose edge sum is positive";
  WeightStats st;
  const FaceWeights W = compute_face_weights(m, t, WeightType::Cotan, NegativeWeightPolicy::Authors, &st, &cut);
  const auto sums = edge_sums(m, t, W);
  for (int e = 0; e < t.num_edges(); ++e) {
    int a = t.edge_v[e][0], b = t.edge_v[e][1];
    if (a > b) std::swap(a, b);
    EXPECT_NEAR(sums[e], glued.at({a, b}), 1e-12) << "edge " << e << (cut[e] ? " (cut)" : "");
  }
  EXPECT_EQ(st.clamped_edges, clamped);
  // The glued policy ignores the cut, so it differs exactly on those seams.
  const auto floor_sums = edge_sums(m, t, compute_face_weights(m, t, WeightType::Cotan, NegativeWeightPolicy::Floor));
  int differ = 0;
  for (int e = 0; e < t.num_edges(); ++e) differ += std::abs(floor_sums[e] - sums[e]) > 1e-12;
  EXPECT_GE(differ, split_sign_seams);
}

}  // namespace
