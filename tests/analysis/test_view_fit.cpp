// View fitting and label placement (analysis/view_fit.h): every point lands inside the device
// rectangle, the scale is uniform and as large as possible, content is centred, labels stay in
// their area and beside their point.
#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include "orbifold/analysis/view_fit.h"

using namespace orb;

namespace {

TEST(ViewFit, EveryPointLandsInsideTheDeviceRectangle) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-50, 50), ext(0.01, 30);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Eigen::Vector2d> pts;
    const double cx = u(rng), cy = u(rng), ex = ext(rng), ey = ext(rng);
    std::uniform_real_distribution<double> px(cx - ex, cx + ex), py(cy - ey, cy + ey);
    Box2 world;
    for (int i = 0; i < 40; ++i) {
      pts.emplace_back(px(rng), py(rng));
      world.add(pts.back());
    }
    const Box2 device{10, 20, 10 + ext(rng) * 40, 20 + ext(rng) * 40};
    const ViewFit v = fit_view(world, device);
    ASSERT_GT(v.s, 0);
    for (const auto& p : pts) EXPECT_TRUE(device.contains(v.to_device(p), 1e-9)) << trial;
    // Largest scale: the padded world box touches both sides of the device in one direction.
    const Box2 w = padded_box(world);
    const double fill_x = v.s * w.width() / device.width(), fill_y = v.s * w.height() / device.height();
    EXPECT_NEAR(std::max(fill_x, fill_y), 1.0, 1e-12) << trial;
    // Centred: the world box's centre maps to the device centre.
    const Eigen::Vector2d c = v.to_device({0.5 * (w.x0 + w.x1), 0.5 * (w.y0 + w.y1)});
    EXPECT_NEAR(c.x(), 0.5 * (device.x0 + device.x1), 1e-9);
    EXPECT_NEAR(c.y(), 0.5 * (device.y0 + device.y1), 1e-9);
  }
}

TEST(ViewFit, UniformScaleAndYFlip) {
  const Box2 world{0, 0, 2, 1};
  const ViewFit v = fit_view(world, Box2{0, 0, 200, 200});
  EXPECT_DOUBLE_EQ(v.s, 100.0);
  // y up in the world is y down on the device; equal world lengths are equal device lengths.
  const Eigen::Vector2d a = v.to_device({0, 0}), b = v.to_device({0, 1}), c = v.to_device({1, 0});
  EXPECT_LT(b.y(), a.y());
  EXPECT_NEAR((b - a).norm(), (c - a).norm(), 1e-12);
  EXPECT_NEAR(a.y(), 150.0, 1e-12);  // centred vertically: 50 px above and below
}

TEST(ViewFit, DegenerateContentStillFits) {
  Box2 point;
  point.add(Eigen::Vector2d(3, 4));
  const ViewFit v = fit_view(point, Box2{0, 0, 100, 50});
  EXPECT_TRUE(std::isfinite(v.s));
  EXPECT_TRUE(Box2({0, 0, 100, 50}).contains(v.to_device({3, 4})));
  Box2 line;
  line.add(Eigen::Vector2d(0, 0));
  line.add(Eigen::Vector2d(8, 0));
  EXPECT_DOUBLE_EQ(padded_box(line).height(), 2.0);  // a quarter of the width
  EXPECT_DOUBLE_EQ(padded_box(Box2{}).width(), 1.0);
  const ViewFit e = fit_view(Box2{}, Box2{0, 0, 10, 10});
  EXPECT_DOUBLE_EQ(e.s, 10.0);
}

TEST(PlaceLabel, StaysInItsAreaAndBesideItsPoint) {
  const Box2 area{0, 40, 300, 300};  // e.g. below a title band of height 40
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(0, 300), y(40, 300);
  for (int trial = 0; trial < 500; ++trial) {
    const double px = x(rng), py = y(rng);
    const Box2 b = place_label(px, py, 60, 14, 6, area);
    EXPECT_TRUE(area.contains(b, 1e-9)) << px << "," << py;
    EXPECT_NEAR(b.width(), 60, 1e-12);
    EXPECT_NEAR(b.height(), 14, 1e-12);
  }
  // Room everywhere: upper right, clear of the point by the gap.
  const Box2 b = place_label(100, 150, 60, 14, 6, area);
  EXPECT_DOUBLE_EQ(b.x0, 106);
  EXPECT_DOUBLE_EQ(b.y1, 144);
  // A point at the top edge (a cone on the tile's top side): the label goes below it, never up
  // into the band above the area (where the title is).
  const Box2 top = place_label(100, 41, 60, 14, 6, area);
  EXPECT_GE(top.y0, 47);
  // At the right edge: to the left.
  const Box2 right = place_label(295, 150, 60, 14, 6, area);
  EXPECT_LE(right.x1, 289);
  EXPECT_FALSE(right.overlaps(Box2{289, 144, 301, 156}));
}

}  // namespace
