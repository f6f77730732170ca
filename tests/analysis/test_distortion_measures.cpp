// Per-face distortion measures against hand-computed values, and their statistics.
#include <gtest/gtest.h>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/analysis/layout_measure.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "test_helpers.h"

using namespace orb;

namespace {

/// A planar mesh (z = 0) and its image under the linear map M.
struct Mapped {
  RowMat3d V;
  RowMat3i F;
  RowMat2d uv;
};
Mapped affine_image(const Eigen::Matrix2d& M) {
  Mapped m;
  const TriMesh d = make_disk(4, 0.2, 0.0, 3);
  m.V = d.V;
  m.V.col(2).setZero();
  m.F = d.F;
  m.uv = (d.V.leftCols(2) * M.transpose()).eval();
  return m;
}

TEST(DistortionMeasures, TableNamesEveryMeasure) {
  // Every row has a unique name, a function and a description; face_measures fills one column per
  // row and the statistics and the CSV name every row.
  const auto& table = measure_table();
  std::set<std::string> names;
  for (size_t k = 0; k < table.size(); ++k) {
    EXPECT_TRUE(names.insert(table[k].name).second) << table[k].name;
    EXPECT_NE(table[k].per_face, nullptr);
    EXPECT_GT(std::string(table[k].description).size(), 10u) << table[k].name;
    EXPECT_EQ(measure_index(table[k].name), static_cast<int>(k));
  }
  EXPECT_EQ(std::string(table.front().name), "conformal");
  const std::string err = test::message_of<InputError>([] { measure_index("stretch"); });
  EXPECT_NE(err.find("unknown measure 'stretch'"), std::string::npos) << err;
  for (const auto& d : table) EXPECT_NE(err.find(d.name), std::string::npos) << err;
  const Mapped m = affine_image(Eigen::Matrix2d::Identity());
  const FaceMeasures fm = face_measures(m.V, m.F, m.uv, m.F);
  ASSERT_EQ(fm.values.size(), table.size());
  const nlohmann::json j = measures_to_json(fm);
  for (const auto& d : table) {
    EXPECT_EQ(fm.of(d.name).size(), m.F.rows());
    EXPECT_TRUE(j.contains(d.name)) << d.name;
  }
  EXPECT_EQ(j.size(), table.size());
  std::string header = "face,area_3d";
  for (const auto& d : table) header += std::string(",") + d.name;
  const std::string csv = measure_layout(m.V, m.F, m.uv, m.F).faces_csv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')), header);
}

TEST(DistortionMeasures, ReadmeListsEveryMeasure) {
  std::ifstream in(std::string(ORB_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(in) << "README.md not found";
  std::stringstream ss;
  ss << in.rdbuf();
  for (const auto& d : measure_table())
    EXPECT_NE(ss.str().find(std::string("| `") + d.name + "` | " + d.description + " |"), std::string::npos)
        << "README.md has no row | `" << d.name << "` | " << d.description << " |";
}

TEST(DistortionMeasures, IsometryIsUndistorted) {
  const double c = std::cos(0.7), s = std::sin(0.7);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  const Mapped m = affine_image(R);
  const FaceMeasures fm = face_measures(m.V, m.F, m.uv, m.F);
  for (int f = 0; f < m.F.rows(); ++f) {
    EXPECT_NEAR(fm.of("conformal")[f], 1.0, 1e-9);
    EXPECT_NEAR(fm.of("area_log")[f], 0.0, 1e-12);
    EXPECT_NEAR(fm.of("dirichlet")[f], 2.0, 1e-12);
    EXPECT_NEAR(fm.of("lscm")[f], 0.0, 1e-12);
    EXPECT_NEAR(fm.of("symmetric_dirichlet")[f], 4.0, 1e-12);
  }
}

TEST(DistortionMeasures, KnownAffineMapGivesItsSingularValues) {
  // M = R(0.3) diag(3, 0.5) R(-1.1): singular values 3 and 0.5, det 1.5.
  auto rot = [](double a) { Eigen::Matrix2d R; R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a); return R; };
  const Eigen::Matrix2d M = rot(0.3) * Eigen::Vector2d(3.0, 0.5).asDiagonal() * rot(-1.1);
  const Mapped m = affine_image(M);
  const FaceMeasures fm = face_measures(m.V, m.F, m.uv, m.F);
  for (int f = 0; f < m.F.rows(); ++f) {
    EXPECT_NEAR(fm.of("conformal")[f], 6.0, 1e-9);
    // Every face is scaled by det = 1.5, so after normalizing the totals: no area distortion.
    EXPECT_NEAR(fm.of("area_log")[f], 0.0, 1e-12);
    EXPECT_NEAR(fm.of("dirichlet")[f], 9.25, 1e-9);
    EXPECT_NEAR(fm.of("lscm")[f], (3.0 - 0.5) * (3.0 - 0.5), 1e-9);
    EXPECT_NEAR(fm.of("symmetric_dirichlet")[f], 9.25 + 1.0 / 9 + 4.0, 1e-9);
  }
}

TEST(DistortionMeasures, AreaDistortionOfTwoFacesScaledDifferently) {
  // Two unit right triangles in 3D; in the plane one keeps its size, the other is 4x larger.
  RowMat3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  RowMat3i F(2, 3);
  F << 0, 1, 2, 1, 3, 2;
  RowMat2d uv(6, 2);
  uv << 0, 0, 1, 0, 0, 1, 10, 0, 12, 2, 10, 2;  // second face: (1,0)->(10,0), scaled by 2 (area x4)
  RowMat3i Fuv(2, 3);
  Fuv << 0, 1, 2, 3, 4, 5;
  const FaceMeasures fm = face_measures(V, F, uv, Fuv);
  // Totals: 3D 1, plane 0.5 + 2 = 2.5; normalized shares 0.5/2.5 vs 0.5, 2/2.5 vs 0.5.
  EXPECT_NEAR(fm.of("area_log")[0], std::log(0.2 / 0.5), 1e-12);
  EXPECT_NEAR(fm.of("area_log")[1], std::log(0.8 / 0.5), 1e-12);
  // A flipped face: NaN area distortion, infinite symmetric Dirichlet (K: see the next test).
  uv.row(1).swap(uv.row(2));
  const FaceMeasures flip = face_measures(V, F, uv, Fuv);
  EXPECT_TRUE(std::isnan(flip.of("area_log")[0]));
  EXPECT_TRUE(std::isinf(flip.of("symmetric_dirichlet")[0]));
  EXPECT_THROW(face_measures(V, F, uv, RowMat3i(Fuv.topRows(1))), InputError);
}

// The header's contract for flipped and zero-area faces (distortion_measures.h): K is the ratio of
// the singular values whatever the orientation, so a mirror image keeps the K of the map it
// mirrors; the orientation-aware measures say it is flipped.
TEST(DistortionMeasures, FlippedFaceKeepsTheSingularValueRatioZeroAreaIsInfinite) {
  auto rot = [](double a) { Eigen::Matrix2d R; R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a); return R; };
  const Eigen::Matrix2d M = rot(0.3) * Eigen::Vector2d(3.0, 0.5).asDiagonal() * rot(-1.1);  // K = 6
  const Eigen::Matrix2d reflect = Eigen::Vector2d(1.0, -1.0).asDiagonal();
  for (const Eigen::Matrix2d& A : {Eigen::Matrix2d(reflect), Eigen::Matrix2d(reflect * M)}) {
    const Mapped m = affine_image(A);
    const FaceMeasures fm = face_measures(m.V, m.F, m.uv, m.F);
    const double k = A.isApprox(reflect) ? 1.0 : 6.0;
    for (int f = 0; f < m.F.rows(); ++f) {
      EXPECT_NEAR(fm.of("conformal")[f], k, 1e-9) << "K of a flipped face is finite: s1/s2";
      EXPECT_TRUE(std::isnan(fm.of("area_log")[f]));
      EXPECT_TRUE(std::isinf(fm.of("symmetric_dirichlet")[f]));
      EXPECT_NEAR(fm.of("dirichlet")[f], A.squaredNorm(), 1e-9);
      const double lscm = std::pow(A(0, 0) - A(1, 1), 2) + std::pow(A(0, 1) + A(1, 0), 2);
      EXPECT_NEAR(fm.of("lscm")[f], lscm, 1e-9);
    }
    if (A.isApprox(reflect)) EXPECT_NEAR(fm.of("lscm")[0], 4.0, 1e-12);
  }
  // Zero-area image (rank 1): K and symmetric Dirichlet infinite, area_log NaN.
  Eigen::Matrix2d P;
  P << 1, 0, 0, 0;
  const Mapped z = affine_image(P);
  const FaceMeasures fz = face_measures(z.V, z.F, z.uv, z.F);
  for (int f = 0; f < z.F.rows(); ++f) {
    EXPECT_TRUE(std::isinf(fz.of("conformal")[f]));
    EXPECT_TRUE(std::isinf(fz.of("symmetric_dirichlet")[f]));
    EXPECT_TRUE(std::isnan(fz.of("area_log")[f]));
  }
}

TEST(DistortionMeasures, StatisticsByHand) {
  Eigen::VectorXd v(6);
  v << 5, 1, 3, std::numeric_limits<double>::infinity(), 2, 4;
  Eigen::VectorXd w(6);
  w << 1, 1, 1, 1, 1, 5;
  const MeasureStats s = measure_stats(v, w);
  EXPECT_EQ(s.count, 5);
  EXPECT_EQ(s.nonfinite, 1);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.weighted_mean, (5 + 1 + 3 + 2 + 20) / 9.0);
  EXPECT_DOUBLE_EQ(s.median, 3.0);
  EXPECT_DOUBLE_EQ(s.p95, 5.0);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 5.0);
  // 100 values 1..100: nearest-rank p95 = 95, p99 = 99, median 50.
  Eigen::VectorXd h(100);
  for (int i = 0; i < 100; ++i) h[i] = 100 - i;
  const MeasureStats t = measure_stats(h);
  EXPECT_DOUBLE_EQ(t.median, 50);
  EXPECT_DOUBLE_EQ(t.p95, 95);
  EXPECT_DOUBLE_EQ(t.p99, 99);
  EXPECT_DOUBLE_EQ(t.weighted_mean, 50.5);
  EXPECT_EQ(measure_stats(Eigen::VectorXd()).count, 0);
  EXPECT_THROW(measure_stats(v, Eigen::VectorXd::Ones(2)), InputError);
  const nlohmann::json j = measure_stats(v, w).to_json();
  EXPECT_DOUBLE_EQ(j["p95"].get<double>(), 5.0);
}

}  // namespace

#include "orbifold/analysis/histogram.h"

namespace {

TEST(Histogram, CountsByHand) {
  Eigen::VectorXd v(7);
  v << 1.0, 1.5, 2.0, 2.99, 3.0, -1.0, std::nan("");
  const orb::Histogram h = orb::histogram(v, 2, 1.0, 3.0);
  EXPECT_EQ(h.counts, (std::vector<double>{2, 2}));  // [1,2): 1, 1.5; [2,3): 2, 2.99
  EXPECT_EQ(h.below, 1);
  EXPECT_EQ(h.above, 1);  // 3.0 is at hi
  EXPECT_EQ(h.nonfinite, 1);
  EXPECT_DOUBLE_EQ(h.bin_width(), 1.0);
  Eigen::VectorXd w = Eigen::VectorXd::Constant(7, 0.5);
  EXPECT_EQ(orb::histogram(v, 2, 1.0, 3.0, w).counts, (std::vector<double>{1, 1}));
  EXPECT_THROW(orb::histogram(v, 0, 0, 1), orb::InputError);
  EXPECT_THROW(orb::histogram(v, 2, 1, 1), orb::InputError);
  EXPECT_THROW(orb::histogram(v, 2, 0, 1, Eigen::VectorXd::Ones(3)), orb::InputError);
}

}  // namespace
