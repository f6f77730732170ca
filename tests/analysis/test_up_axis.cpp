// The up axis of the 3D renders: every up frame is a rotation with the axis as its up row; a mesh
// rendered with up = U is the same picture as the mesh turned by up_frame(U) rendered y-up; a tall
// z-up object stands upright with up = z (its top at the top of the picture) and is seen end-on
// from above with the default y-up view; the view towards the marks prefers side views around up.
#include <gtest/gtest.h>

#include <cmath>

#include "orbifold/analysis/cut_decorations.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/core/generators.h"

using namespace orb;

namespace {

/// A tall (z-up) ellipsoid: 3 units high along z, its top quarter drawn red (face value 3).
struct Tower {
  TriMesh m = make_icosphere(3);
  Eigen::VectorXd value;
  Tower() {
    m.V.col(2) *= 3.0;
    value.resize(m.num_faces());
    for (int f = 0; f < m.num_faces(); ++f) {
      const double z = (m.V(m.F(f, 0), 2) + m.V(m.F(f, 1), 2) + m.V(m.F(f, 2), 2)) / 3;
      value(f) = z > 1.5 ? 3.0 : 1.0;
    }
  }
};

struct Extent {
  int count = 0;
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9, cy = 0;
};

/// Bounding box and mean row of the pixels for which `pick` holds.
template <class Pick>
Extent extent(const Image& img, Pick pick) {
  Extent e;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (pick(img.at(x, y))) {
        ++e.count;
        e.x0 = std::min<double>(e.x0, x);
        e.x1 = std::max<double>(e.x1, x);
        e.y0 = std::min<double>(e.y0, y);
        e.y1 = std::max<double>(e.y1, y);
        e.cy += y;
      }
  if (e.count) e.cy /= e.count;
  return e;
}

bool is_background(const Rgb& c) { return c.r > 0.99 && c.g > 0.99 && c.b > 0.99; }
bool is_red(const Rgb& c) { return c.r > 0.35 && c.g < 0.25 && c.b < 0.25; }  // the colour map's high end

Render3dOptions base_options() {
  Render3dOptions o;
  o.width = 160;
  o.height = 160;
  o.supersample = 2;
  o.threads = 1;
  return o;
}

}  // namespace

TEST(UpAxis, EveryFrameIsARotationWithTheAxisUp) {
  const Eigen::Vector3d expect_up[] = {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {0, -1, 0}, {0, 0, -1}, {-1, 0, 0}};
  ASSERT_EQ(all_up_axes().size(), 6u);
  for (size_t i = 0; i < all_up_axes().size(); ++i) {
    const UpAxis a = all_up_axes()[i];
    const Eigen::Matrix3d R = up_frame(a);
    SCOPED_TRACE(to_string(a));
    EXPECT_LT((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
    EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
    EXPECT_LT((R.row(1).transpose() - expect_up[i]).norm(), 1e-15);
    // Elevation 90 looks straight down the up axis; azimuth turns around it.
    EXPECT_LT((view_direction(0, 90, a) - expect_up[i]).norm(), 1e-12);
    for (double az : {0.0, 40.0, 135.0}) EXPECT_NEAR(view_direction(az, 0, a).dot(expect_up[i]), 0.0, 1e-12);
  }
  // The conventions: y up looks from +z, z up from -y (the front view); azimuth 90 from +x for both.
  EXPECT_LT((view_direction(0, 0, UpAxis::Y) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-12);
  EXPECT_LT((view_direction(0, 0, UpAxis::Z) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  EXPECT_LT((view_direction(90, 0, UpAxis::Y) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  EXPECT_LT((view_direction(90, 0, UpAxis::Z) - Eigen::Vector3d(1, 0, 0)).norm(), 1e-12);
  // The fitted camera's up is the axis (and minus the front when looking along the axis).
  const RowMat3d P = make_icosphere(1).V;
  EXPECT_LT((fit_camera(P, view_direction(30, 20, UpAxis::Z), 30, 1, UpAxis::Z).up - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);
  EXPECT_LT((fit_camera(P, Eigen::Vector3d(0, 0, 1), 30, 1, UpAxis::Z).up - Eigen::Vector3d(0, 1, 0)).norm(), 1e-15);
  EXPECT_LT((fit_camera(P, Eigen::Vector3d(0, 1, 0), 30, 1, UpAxis::Y).up - Eigen::Vector3d(0, 0, -1)).norm(), 1e-15);
}

TEST(UpAxis, RenderingWithAnUpAxisEqualsRenderingTheTurnedMeshYUp) {
  const Tower t;
  for (UpAxis a : {UpAxis::Z, UpAxis::X, UpAxis::NegZ}) {
    SCOPED_TRACE(to_string(a));
    const Eigen::Matrix3d R = up_frame(a);
    const RowMat3d turned = t.m.V * R.transpose();  // rows R v
    Scene3d s;
    s.V = &t.m.V;
    s.F = &t.m.F;
    s.face_value = t.value;
    Render3dOptions o = base_options();
    o.azimuth_deg = 35;
    o.elevation_deg = 20;
    o.up = a;
    const Image with_axis = render_scene(s, o);
    Scene3d s2 = s;
    s2.V = &turned;
    o.up = UpAxis::Y;
    const Image y_up = render_scene(s2, o);
    ASSERT_EQ(with_axis.rgb.size(), y_up.rgb.size());
    long differing = 0;
    double sum = 0;
    for (size_t i = 0; i < y_up.rgb.size(); ++i) {
      const int d = std::abs(int(with_axis.rgb[i]) - int(y_up.rgb[i]));
      differing += d > 3;
      sum += d;
    }
    // Equal up to rounding of the turned coordinates (a few edge samples may flip).
    EXPECT_LT(differing, static_cast<long>(y_up.rgb.size() / 500)) << differing;
    EXPECT_LT(sum / y_up.rgb.size(), 0.2);
  }
}

TEST(UpAxis, ZUpTowerStandsUprightWithUpZAndIsSeenFromAboveWithYUp) {
  const Tower t;
  Scene3d s;
  s.V = &t.m.V;
  s.F = &t.m.F;
  s.face_value = t.value;
  Render3dOptions o = base_options();
  o.up = UpAxis::Z;
  const Image upright = render_scene(s, o);
  const Extent all = extent(upright, [](const Rgb& c) { return !is_background(c); });
  const Extent red = extent(upright, is_red);
  ASSERT_GT(all.count, 1000);
  ASSERT_GT(red.count, 50);
  // Tall in the picture (3 : 1), its red top in the upper part of it.
  EXPECT_GT(all.y1 - all.y0, 2.2 * (all.x1 - all.x0));
  EXPECT_LT(red.cy, all.y0 + 0.3 * (all.y1 - all.y0));
  EXPECT_LT(red.y1, all.cy);
  // Upside down with -z.
  o.up = UpAxis::NegZ;
  const Image down = render_scene(s, o);
  const Extent all_d = extent(down, [](const Rgb& c) { return !is_background(c); });
  const Extent red_d = extent(down, is_red);
  ASSERT_GT(red_d.count, 50);
  EXPECT_GT(red_d.cy, all_d.y0 + 0.7 * (all_d.y1 - all_d.y0));
  // The default (y up, elevation 15 from +z) looks down the tower's axis: a round outline,
  // mostly the red top.
  o.up = UpAxis::Y;
  const Image above = render_scene(s, o);
  const Extent all_a = extent(above, [](const Rgb& c) { return !is_background(c); });
  const Extent red_a = extent(above, is_red);
  EXPECT_LT(all_a.y1 - all_a.y0, 1.4 * (all_a.x1 - all_a.x0));
  EXPECT_GT(red_a.count, all_a.count / 3);
}

TEST(UpAxis, ViewTowardsTheMarksPrefersSideViewsAroundUp) {
  // Nothing to show: the up axis's front.
  const RowMat3d V = make_icosphere(2).V;
  CutDecorations3d none;
  EXPECT_LT((view_towards(none, V, UpAxis::Y) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);
  EXPECT_LT((view_towards(none, V, UpAxis::Z) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-15);
  // Marks all round the equator of the up axis: every side view scores alike but for the tie
  // break, which keeps the view horizontal (normal to up).
  for (UpAxis a : {UpAxis::Y, UpAxis::Z, UpAxis::X}) {
    const Eigen::Matrix3d R = up_frame(a);
    CutDecorations3d d;
    for (int k = 0; k < 8; ++k) {
      const double ang = 2 * M_PI * k / 8;
      d.spheres.push_back({R.transpose() * Eigen::Vector3d(std::cos(ang), 0, std::sin(ang)), 0.05, mark_colour(k)});
    }
    const Eigen::Vector3d dir = view_towards(d, V, a);
    EXPECT_NEAR(dir.dot(R.row(1).transpose()), 0.0, 1e-12) << to_string(a);
  }
}
