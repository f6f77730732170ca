// Distortion primitives (core/distortion.h): Jacobians of known affine maps, singular-value
// ratio, face areas and the LSCM quadratic form.
#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <Eigen/Dense>
#include "orbifold/core/distortion.h"
#include "orbifold/core/generators.h"

using namespace orb;

namespace {

struct Flat {
  RowMat3d V;
  RowMat3i F;
};
// A triangle in the plane z = 0 and its image under x -> M x (as uv).
Flat triangle() {
  Flat t;
  t.V.resize(3, 3);
  t.V << 0.2, 0.1, 0, 1.5, 0.3, 0, 0.4, 1.2, 0;
  t.F.resize(1, 3);
  t.F << 0, 1, 2;
  return t;
}
RowMat2d image(const Flat& t, const Eigen::Matrix2d& M) {
  RowMat2d uv(3, 2);
  for (int i = 0; i < 3; ++i) uv.row(i) = (M * t.V.row(i).head<2>().transpose()).transpose();
  return uv;
}

TEST(Distortion, JacobianOfALinearMapHasItsSingularValues) {
  const Flat t = triangle();
  const double c = std::cos(0.7), s = std::sin(0.7);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  const Eigen::Matrix2d M = R * Eigen::Vector2d(3.0, 0.5).asDiagonal();
  const Eigen::Matrix2d J = face_jacobian(t.V, t.F, image(t, M), t.F, 0);
  // The local frame is an isometry of the triangle's plane, so J = M Q for a rotation Q.
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(J);
  EXPECT_NEAR(svd.singularValues()(0), 3.0, 1e-12);
  EXPECT_NEAR(svd.singularValues()(1), 0.5, 1e-12);
  EXPECT_NEAR(J.determinant(), M.determinant(), 1e-12);  // orientation kept
  EXPECT_NEAR(conformal_distortion(J), 6.0, 1e-12);
}

TEST(Distortion, SimilaritiesHaveDistortionOneAndReflectionsFlipTheSign) {
  const Flat t = triangle();
  Eigen::Matrix2d S;
  S << 2, -1, 1, 2;  // rotation-scaling
  const Eigen::Matrix2d J = face_jacobian(t.V, t.F, image(t, S), t.F, 0);
  EXPECT_NEAR(conformal_distortion(J), 1.0, 1e-12);
  const Eigen::Matrix2d Jr = face_jacobian(t.V, t.F, image(t, Eigen::Vector2d(1, -1).asDiagonal()), t.F, 0);
  EXPECT_LT(Jr.determinant(), 0);
  EXPECT_NEAR(conformal_distortion(Jr), 1.0, 1e-12);
}

TEST(Distortion, SingularAndNonFiniteAreInfinite) {
  Eigen::Matrix2d J;
  J << 1, 2, 2, 4;
  EXPECT_EQ(conformal_distortion(J), std::numeric_limits<double>::infinity());
  J(0, 0) = std::nan("");
  EXPECT_EQ(conformal_distortion(J), std::numeric_limits<double>::infinity());
  EXPECT_GE(conformal_distortion(Eigen::Matrix2d::Identity()), 1.0);
}

TEST(Distortion, FaceAreasSumToTheSurfaceArea) {
  const Flat t = triangle();
  EXPECT_NEAR(face_areas(t.V, t.F)(0), 0.5 * std::abs(1.3 * 1.1 - 0.2 * 0.2), 1e-15);
  // A fine icosphere's area approaches 4 pi from below.
  const TriMesh s = make_icosphere(4);
  const double a = face_areas(s.V, s.F).sum();
  EXPECT_LT(a, 4 * M_PI);
  EXPECT_GT(a, 0.99 * 4 * M_PI);
}

TEST(Distortion, LscmFormVanishesExactlyOnSimilarities) {
  // Faces mapped by M: E(L) = sum area LSCM(L M) is zero iff L M is a similarity, i.e. L = S M^-1.
  const Eigen::Matrix2d M = (Eigen::Matrix2d() << 2, 0.3, -0.1, 0.7).finished();
  std::vector<Eigen::Matrix2d> J(4, M);
  Eigen::VectorXd area(4);
  area << 1, 2, 0.5, 3;
  const Eigen::Matrix4d Q = lscm_quadratic_form(J, area);
  EXPECT_LT((Q - Q.transpose()).norm(), 1e-14);
  EXPECT_GT(Q.selfadjointView<Eigen::Upper>().eigenvalues().minCoeff(), -1e-12);
  auto E = [&](const Eigen::Matrix2d& L) {
    const Eigen::Vector4d v(L(0, 0), L(0, 1), L(1, 0), L(1, 1));
    return v.dot(Q * v);
  };
  const Eigen::Matrix2d S = (Eigen::Matrix2d() << 1.5, -0.4, 0.4, 1.5).finished();
  EXPECT_NEAR(E(S * M.inverse()), 0.0, 1e-12);
  // Identity: sum of area * LSCM(M) with LSCM(M) = (M00 - M11)^2 + (M01 + M10)^2.
  const double lscm = std::pow(2 - 0.7, 2) + std::pow(0.3 - 0.1, 2);
  EXPECT_NEAR(E(Eigen::Matrix2d::Identity()), area.sum() * lscm, 1e-12);
  // Non-finite Jacobians are skipped.
  J.push_back(Eigen::Matrix2d::Constant(std::nan("")));
  area.conservativeResize(5);
  area(4) = 1;
  EXPECT_LT((lscm_quadratic_form(J, area) - Q).norm(), 1e-12);
}

}  // namespace
