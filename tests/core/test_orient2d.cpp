// Exact orientation: compared with 128-bit integer arithmetic on grid points, including nearly
// collinear triples where the rounded determinant has the wrong sign.
#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include <set>
#include "orbifold/core/orient2d.h"

using namespace orb;

namespace {

using i128 = __int128;

// Points x = X * 2^-53 with |X| < 2^59: the exact determinant fits in 128 bits.
struct GridPoint {
  long long X, Y;
  Eigen::Vector2d p() const { return {std::ldexp(static_cast<double>(X), -53), std::ldexp(static_cast<double>(Y), -53)}; }
};
int exact_grid_sign(const GridPoint& a, const GridPoint& b, const GridPoint& c) {
  const i128 d = static_cast<i128>(a.X - c.X) * (b.Y - c.Y) - static_cast<i128>(a.Y - c.Y) * (b.X - c.X);
  return d > 0 ? 1 : d < 0 ? -1 : 0;
}
int naive_sign(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double d = (a - c).x() * (b - c).y() - (a - c).y() * (b - c).x();
  return d > 0 ? 1 : d < 0 ? -1 : 0;
}

// Kettner et al.'s classroom configuration, randomized: a within a few hundred ulps of 0.5 on
// the diagonal, b and c far out on the diagonal. The differences a - c round, so the rounded
// determinant often has the wrong sign (or is zero where the exact one is not, and vice versa).
TEST(Orient2d, ExactOnNearlyCollinearPoints) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<long long> off(0, 255), far(2, 31);
  const long long half = 1LL << 52;  // 0.5 * 2^53
  int naive_wrong = 0, zeros = 0;
  for (int i = 0; i < 100000; ++i) {
    const long long p = far(rng), q = far(rng) + 32;
    const GridPoint a{half + off(rng), half + off(rng)}, b{p << 53, p << 53}, c{q << 53, q << 53};
    const int want = exact_grid_sign(a, b, c);
    ASSERT_EQ(orient2d_sign(a.p(), b.p(), c.p()), want) << i;
    ASSERT_EQ(orient2d_sign(b.p(), c.p(), a.p()), want) << i;   // cyclic
    ASSERT_EQ(orient2d_sign(b.p(), a.p(), c.p()), -want) << i;  // swap
    naive_wrong += naive_sign(a.p(), b.p(), c.p()) != want;
    zeros += want == 0;
  }
  EXPECT_GT(naive_wrong, 1000) << "the cases must be hard for rounded arithmetic";
  EXPECT_GT(zeros, 100);
}

TEST(Orient2d, ExactlyCollinearAndTinyTriangles) {
  // Collinear points whose rounded determinant is not zero (classic 0.5 + k ulp examples).
  const Eigen::Vector2d a(0.5, 0.5), b(12, 12), c(24, 24);
  EXPECT_EQ(orient2d_sign(a, b, c), 0);
  Eigen::Vector2d ak = a;
  for (int k = 1; k < 64; ++k) {
    ak.x() = std::nextafter(ak.x(), 1.0);  // k ulps right of the diagonal: clockwise
    EXPECT_EQ(orient2d_sign(ak, b, c), -1) << k;
    EXPECT_EQ(orient2d_sign(Eigen::Vector2d(0.5, ak.x()), b, c), 1) << k;  // above it: counter-clockwise
  }
  EXPECT_EQ(orient2d_sign({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orient2d_sign({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(orient2d_sign({0, 0}, {1e-100, 0}, {0, 1e-100}), 1);
  EXPECT_EQ(orient2d_sign({0, 0}, {NAN, 0}, {0, 1}), 0);
}

TEST(Orient2d, ClassificationOverEveryValue) {
  std::set<std::string> names;
  for (TriangleOrientation o : all_triangle_orientations()) EXPECT_TRUE(names.insert(to_string(o)).second);
  EXPECT_EQ(names, (std::set<std::string>{"positive", "collapsed", "degenerate", "flipped"}));
  const Eigen::Vector2d o(0.3, 0.7);
  EXPECT_EQ(classify_triangle(o, o + Eigen::Vector2d(1, 0), o + Eigen::Vector2d(0, 1)), TriangleOrientation::Positive);
  EXPECT_EQ(classify_triangle(o, o + Eigen::Vector2d(0, 1), o + Eigen::Vector2d(1, 0)), TriangleOrientation::Flipped);
  // Positive, but a one-ulp triangle near (1, 1): doubled area 2^-104, below a size bound of
  // 1e4 ulp^2 (the embedding's resolution): collapsed, not flipped.
  const double ulp = std::ldexp(1.0, -52);
  const Eigen::Vector2d p(1.0, 1.0), q(std::nextafter(1.0, 2.0), 1.0), r(1.0, std::nextafter(1.0, 2.0));
  EXPECT_EQ(orient2d_sign(p, q, r), 1);
  EXPECT_EQ(classify_triangle(p, q, r, 1e4 * ulp * ulp), TriangleOrientation::Collapsed);
  EXPECT_EQ(classify_triangle(p, q, r), TriangleOrientation::Positive);  // no size bound: resolved and positive
  // A clockwise sliver is flipped however small.
  EXPECT_EQ(classify_triangle(p, r, q, 1e4 * ulp * ulp), TriangleOrientation::Flipped);
  // Exactly collinear, also where rounding gives a non-zero value: degenerate.
  EXPECT_EQ(classify_triangle({0.5, 0.5}, {12, 12}, {24, 24}), TriangleOrientation::Degenerate);
  EXPECT_EQ(classify_triangle(p, p, q), TriangleOrientation::Degenerate);
  EXPECT_EQ(classify_triangle(p, {NAN, 1}, q), TriangleOrientation::Degenerate);
  // Exactly positive but within the rounding of its own area (k ulps off the diagonal, far
  // out): collapsed whatever the size bound; exactly negative ones: flipped.
  Eigen::Vector2d ak(0.5, 0.5);
  int collapsed = 0;
  for (int k = 1; k < 64; ++k) {
    ak.x() = std::nextafter(ak.x(), 1.0);
    EXPECT_EQ(classify_triangle(ak, {12, 12}, {24, 24}), TriangleOrientation::Flipped) << k;
    const TriangleOrientation up = classify_triangle(Eigen::Vector2d(0.5, ak.x()), {12, 12}, {24, 24});
    EXPECT_NE(up, TriangleOrientation::Flipped);
    EXPECT_NE(up, TriangleOrientation::Degenerate);
    collapsed += up == TriangleOrientation::Collapsed;
  }
  EXPECT_GT(collapsed, 0) << "some of these must be below the rounding bound";
  // Small but well resolved (no size bound): positive.
  EXPECT_EQ(classify_triangle({0, 0}, {1e-100, 0}, {0, 1e-100}), TriangleOrientation::Positive);
}

}  // namespace
