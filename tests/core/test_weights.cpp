// Edge weights (core/weights.h) against hand values and against the identities that define them:
// cotan and mean-value weights reproduce linear functions on a planar one-ring.
#include <gtest/gtest.h>
#include <cmath>
#include "orbifold/core/generators.h"
#include "orbifold/core/mesh.h"
#include "orbifold/core/weights.h"

using namespace orb;

namespace {

// One triangle (0,0), (3,0), (1,2): angles with cot 1/2 at v0, 1 at v1, 1/3 at v2.
TriMesh one_triangle() {
  TriMesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 0, 3, 0, 0, 1, 2, 0;
  m.F.resize(1, 3);
  m.F << 0, 1, 2;
  return m;
}

TEST(Weights, CotanOfOneTriangleByHand) {
  const TriMesh m = one_triangle();
  const FaceWeights W = compute_face_weights(m, EdgeTopology(m), WeightType::Cotan, NegativeWeightPolicy::Keep);
  // side k runs F(k) -> F(k+1); its weight is 0.5 cot of the angle opposite it, in both rows.
  const double want[3] = {0.5 / 3, 0.5 * 0.5, 0.5 * 1.0};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(W(0, 2 * k), want[k], 1e-15) << "side " << k;
    EXPECT_NEAR(W(0, 2 * k + 1), want[k], 1e-15) << "side " << k;
  }
}

TEST(Weights, MeanValueOfOneTriangleByHand) {
  const TriMesh m = one_triangle();
  const FaceWeights W = compute_face_weights(m, EdgeTopology(m), WeightType::MeanValue);
  // row of a: tan(angle at a / 2) / |ab|; tan(t/2) = (1 - cos t) / sin t.
  auto half_tan = [](double cot) { const double s = 1 / std::sqrt(1 + cot * cot), c = cot * s; return (1 - c) / s; };
  const double cot[3] = {0.5, 1.0, 1.0 / 3};
  const double len[3] = {3.0, std::sqrt(8.0), std::sqrt(5.0)};
  for (int k = 0; k < 3; ++k) {
    const int k1 = (k + 1) % 3;
    EXPECT_NEAR(W(0, 2 * k), half_tan(cot[k]) / len[k], 1e-15) << "side " << k;
    EXPECT_NEAR(W(0, 2 * k + 1), half_tan(cot[k1]) / len[k], 1e-15) << "side " << k;
  }
  EXPECT_NEAR(half_tan(1.0), std::sqrt(2.0) - 1, 1e-15);  // tan(22.5 deg)
}

TEST(Weights, UniformCountsEveryEdgeOnce) {
  const TriMesh m = make_disk(4, 0.1, 0.0, 2);
  const EdgeTopology topo(m);
  const FaceWeights W = compute_face_weights(m, topo, WeightType::Uniform);
  // Summed over the faces of an edge, every edge weighs exactly 1 in both rows.
  std::vector<double> sum(topo.num_edges(), 0.0), back(topo.num_edges(), 0.0);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      sum[topo.face_edge[3 * f + k]] += W(f, 2 * k);
      back[topo.face_edge[3 * f + k]] += W(f, 2 * k + 1);
    }
  for (int e = 0; e < topo.num_edges(); ++e) {
    EXPECT_DOUBLE_EQ(sum[e], 1.0) << e;
    EXPECT_DOUBLE_EQ(back[e], 1.0) << e;
  }
}

// Row sums of sum_j w_ij (x_j - x_i) over the faces of vertex i.
Eigen::MatrixXd laplacian_of_position(const TriMesh& m, const FaceWeights& W) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(m.num_vertices(), 3);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      L.row(a) += W(f, 2 * k) * (m.V.row(b) - m.V.row(a));
      L.row(b) += W(f, 2 * k + 1) * (m.V.row(a) - m.V.row(b));
    }
  return L;
}

// A flat, irregular disk: at every interior vertex cotan and mean-value weights reproduce the
// (linear) position, uniform weights do not (the mesh is not regular).
TEST(Weights, CotanAndMeanValueReproduceLinearFunctionsOnAPlanarMesh) {
  const TriMesh m = make_disk(6, 0.2, 0.0, 5);  // bump 0: planar
  ASSERT_LT(m.V.col(2).cwiseAbs().maxCoeff(), 1e-15);
  const EdgeTopology topo(m);
  std::vector<char> onb(m.num_vertices(), 0);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (topo.is_boundary(e)) onb[topo.edge_v[e][0]] = onb[topo.edge_v[e][1]] = 1;
  double uniform_worst = 0;
  for (WeightType w : all_weight_types()) {
    const Eigen::MatrixXd L = laplacian_of_position(m, compute_face_weights(m, topo, w, NegativeWeightPolicy::Keep));
    double worst = 0;
    int interior = 0;
    for (int v = 0; v < m.num_vertices(); ++v)
      if (!onb[v]) {
        worst = std::max(worst, L.row(v).norm());
        ++interior;
      }
    ASSERT_GT(interior, 10);
    if (w == WeightType::Uniform) uniform_worst = worst;
    else EXPECT_LT(worst, 1e-12) << to_string(w);
  }
  EXPECT_GT(uniform_worst, 1e-3);  // the identity is not automatic: uniform weights break it
}

TEST(Weights, MeanValueWeightsArePositiveCotanNeedNotBe) {
  const TriMesh m = make_bumpy_blob(2, 0.5, 3);
  const EdgeTopology topo(m);
  const FaceWeights mvc = compute_face_weights(m, topo, WeightType::MeanValue);
  EXPECT_GT(mvc.minCoeff(), 0.0);
  WeightStats st;
  compute_face_weights(m, topo, WeightType::Cotan, NegativeWeightPolicy::Keep, &st);
  EXPECT_GE(st.negative_edges, 0);
  EXPECT_EQ(st.clamped_edges, 0);  // keep changes nothing
}

}  // namespace
