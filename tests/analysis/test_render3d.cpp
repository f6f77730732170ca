// 3D rasterizer: pixel coverage of a known triangle, depth order, flat-shaded colours against the
// colour map, supersampled edges, interpolated fields and UV checkerboards, spheres and tubes,
// thread independence, PNG round trip, camera fitting and input checks.
#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <string>

#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "test_helpers.h"

using orb::Image;
using orb::Render3dOptions;
using orb::Rgb;
using orb::RowMat2d;
using orb::RowMat3d;
using orb::RowMat3i;
using orb::Scene3d;

namespace {

// An orthographic camera on +z looking at the origin with 1 world unit = 1 pixel: world (x, y)
// lands on pixel coordinates (W/2 + x, H/2 - y).
Render3dOptions pixel_camera(int w, int h, int ss) {
  Render3dOptions o;
  o.width = w;
  o.height = h;
  o.supersample = ss;
  o.auto_camera = false;
  o.camera.eye = {0, 0, 50};
  o.camera.target = {0, 0, 0};
  o.camera.up = {0, 1, 0};
  o.camera.fov_deg = 0;
  o.camera.ortho_height = h;
  o.ambient = 1;
  o.diffuse = 0;
  o.threads = 1;
  return o;
}

// A point at pixel coordinates (px, py) and depth z of pixel_camera(w, h, .).
Eigen::RowVector3d at_pixel(double px, double py, double z, int w, int h) {
  return {px - 0.5 * w, 0.5 * h - py, z};
}

bool same(const Rgb& a, const Rgb& b, double tol = 1.0 / 255 + 1e-9) {
  return std::abs(a.r - b.r) <= tol && std::abs(a.g - b.g) <= tol && std::abs(a.b - b.b) <= tol;
}

std::string str(const Rgb& c) {
  return "(" + std::to_string(c.r) + ", " + std::to_string(c.g) + ", " + std::to_string(c.b) + ")";
}

const Rgb kWhite{1, 1, 1};

}  // namespace

TEST(Render3d, KnownTriangleCoversExactlyThePixelsInside) {
  const int W = 64, H = 64;
  RowMat3d V(3, 3);
  V.row(0) = at_pixel(16, 48, 0, W, H);
  V.row(1) = at_pixel(48, 48, 0, W, H);
  V.row(2) = at_pixel(16, 16, 0, W, H);
  RowMat3i F(1, 3);
  F << 0, 1, 2;
  Scene3d s;
  s.V = &V;
  s.F = &F;
  Render3dOptions o = pixel_camera(W, H, 1);
  o.flat = {1, 0, 0};
  const Image img = orb::render_scene(s, o);
  ASSERT_EQ(img.width, W);
  ASSERT_EQ(img.height, H);
  // Inside: 16 <= x < 48, 16 <= y < 48 and below the diagonal from (16,16) to (48,48), i.e. the
  // pixel centre has cx <= cy. Pixels on the diagonal (cx == cy) are on the edge: covered or not
  // by the fill rule; every other pixel is decided.
  int covered = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Rgb c = img.at(x, y);
      const bool red = same(c, {1, 0, 0}), white = same(c, kWhite);
      ASSERT_TRUE(red || white) << "pixel " << x << "," << y << " is " << str(c);
      covered += red;
      const bool in_square = x >= 16 && x < 48 && y >= 16 && y < 48;
      if (!in_square || x > y) EXPECT_TRUE(white) << "pixel " << x << "," << y << " outside the triangle is covered";
      if (in_square && x < y) EXPECT_TRUE(red) << "pixel " << x << "," << y << " inside the triangle is not covered";
    }
  // 32 x 32 / 2 minus half the diagonal, plus the diagonal pixels the rule gives it.
  EXPECT_GE(covered, 32 * 31 / 2);
  EXPECT_LE(covered, 32 * 33 / 2);
}

TEST(Render3d, TwoTrianglesSharingAnEdgeLeaveNoGap) {
  const int W = 40, H = 40;
  RowMat3d V(4, 3);
  V.row(0) = at_pixel(5.3, 35.1, 0, W, H);
  V.row(1) = at_pixel(34.7, 33.9, 0, W, H);
  V.row(2) = at_pixel(33.2, 4.6, 0, W, H);
  V.row(3) = at_pixel(6.1, 5.8, 0, W, H);
  RowMat3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  Eigen::VectorXd val(2);
  val << 1.0, 3.0;
  Scene3d s;
  s.V = &V;
  s.F = &F;
  s.face_value = val;
  const Image img = orb::render_scene(s, pixel_camera(W, H, 1));
  // Every pixel centre strictly inside the quad (away from its outline) is one of the two colours.
  const Rgb c0 = orb::ColourMap::distortion().at(0), c1 = orb::ColourMap::distortion().at(1);
  for (int y = 9; y < 31; ++y)
    for (int x = 9; x < 31; ++x) {
      const Rgb c = img.at(x, y);
      EXPECT_TRUE(same(c, c0) || same(c, c1)) << "pixel " << x << "," << y << " is " << str(c);
    }
}

TEST(Render3d, NearerTriangleWinsInEitherDrawingOrder) {
  const int W = 48, H = 48;
  for (double fov : {0.0, 30.0}) {
    for (int order = 0; order < 2; ++order) {
      RowMat3d V(6, 3);
      // A big far triangle (z = -5) and a small near one (z = +5), both over the image centre.
      V << -20, -20, -5, 20, -20, -5, 0, 20, -5, -6, -6, 5, 6, -6, 5, 0, 6, 5;
      RowMat3i F(2, 3);
      if (order == 0)
        F << 0, 1, 2, 3, 4, 5;
      else
        F << 3, 4, 5, 0, 1, 2;
      Eigen::VectorXd val(2);
      val << (order == 0 ? 1.0 : 3.0), (order == 0 ? 3.0 : 1.0);  // the near face always has value 3
      Scene3d s;
      s.V = &V;
      s.F = &F;
      s.face_value = val;
      Render3dOptions o = pixel_camera(W, H, 1);
      if (fov > 0) {
        o.camera.fov_deg = fov;
        o.camera.eye = {0, 0, 80};
      }
      const Image img = orb::render_scene(s, o);
      EXPECT_TRUE(same(img.at(W / 2, H / 2), orb::ColourMap::distortion().at(1)))
          << "fov " << fov << " order " << order << ": centre is " << str(img.at(W / 2, H / 2));
      // Beside the near triangle, the far one shows.
      EXPECT_TRUE(same(img.at(W / 2 - 12, H / 2 + 10), orb::ColourMap::distortion().at(0)))
          << "fov " << fov << " order " << order;
    }
  }
}

TEST(Render3d, FlatShadedFaceHasTheColourMapColourTimesTheLight) {
  const int W = 32, H = 32;
  RowMat3d V(3, 3);
  V << -14, -14, 0, 14, -14, 0, 0, 14, 0;  // facing the camera (normal +z)
  RowMat3i F(1, 3);
  F << 0, 1, 2;
  for (double v : {1.0, 1.7, 2.5, 9.0}) {
    Eigen::VectorXd val(1);
    val << v;
    Scene3d s;
    s.V = &V;
    s.F = &F;
    s.face_value = val;
    Render3dOptions o = pixel_camera(W, H, 2);
    o.ambient = 0.3;
    o.diffuse = 0.6;
    o.value_lo = 1;
    o.value_hi = 2.5;
    const Image img = orb::render_scene(s, o);
    const Rgb base = orb::ColourMap::distortion().at(orb::normalized(v, 1, 2.5));
    const double shade = 0.3 + 0.6 * std::abs(orb::head_light().z());  // normal (0, 0, 1) towards the eye
    const Rgb want{base.r * shade, base.g * shade, base.b * shade};
    EXPECT_TRUE(same(img.at(W / 2, H / 2 + 4), want)) << "value " << v << ": " << str(img.at(W / 2, H / 2 + 4))
                                                      << " vs " << str(want);
  }
}

TEST(Render3d, SupersamplingBlendsEdgePixelsByCoverage) {
  const int W = 20, H = 20;
  // A rectangle from pixel x = 10.25 to 18, y = 2 to 18 (two triangles), flat black on white.
  RowMat3d V(4, 3);
  V.row(0) = at_pixel(10.25, 18, 0, W, H);
  V.row(1) = at_pixel(18, 18, 0, W, H);
  V.row(2) = at_pixel(18, 2, 0, W, H);
  V.row(3) = at_pixel(10.25, 2, 0, W, H);
  RowMat3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  Scene3d s;
  s.V = &V;
  s.F = &F;
  Render3dOptions o = pixel_camera(W, H, 1);
  o.flat = {0, 0, 0};
  const Image hard = orb::render_scene(s, o);
  // Without supersampling the edge pixel (centre 10.5, inside) is fully black, pixel 9 white.
  EXPECT_TRUE(same(hard.at(10, 10), {0, 0, 0}));
  EXPECT_TRUE(same(hard.at(9, 10), kWhite));
  // With 4 x 4 samples (x = 10.125, 10.375, 10.625, 10.875) three of four columns are inside.
  o.supersample = 4;
  const Image soft = orb::render_scene(s, o);
  EXPECT_TRUE(same(soft.at(10, 10), {0.25, 0.25, 0.25})) << str(soft.at(10, 10));
  EXPECT_TRUE(same(soft.at(12, 10), {0, 0, 0}));
  EXPECT_TRUE(same(soft.at(9, 10), kWhite));
}

TEST(Render3d, VertexValuesAreInterpolatedBeforeTheColourMap) {
  const int W = 40, H = 40;
  RowMat3d V(3, 3);
  V.row(0) = at_pixel(0, 40, 0, W, H);
  V.row(1) = at_pixel(40, 40, 0, W, H);
  V.row(2) = at_pixel(0, 0, 0, W, H);
  RowMat3i F(1, 3);
  F << 0, 1, 2;
  Eigen::VectorXd vv(3);
  vv << 1.0, 3.0, 1.0;  // value = 1 + 2 * (x / 40)
  Scene3d s;
  s.V = &V;
  s.F = &F;
  s.vertex_value = vv;
  const Image img = orb::render_scene(s, pixel_camera(W, H, 1));
  for (int x : {2, 10, 17, 25}) {
    const double value = 1 + 2 * ((x + 0.5) / 40.0);
    const Rgb want = orb::ColourMap::distortion().at(orb::normalized(value, 1, 3));
    EXPECT_TRUE(same(img.at(x, 36), want)) << "x " << x << ": " << str(img.at(x, 36)) << " vs " << str(want);
  }
}

TEST(Render3d, CheckerboardFollowsTheCornerUvs) {
  // 42 pixels: the pixel centres 10.5 and 31.5 are at u (or 1 - v) = 0.25 and 0.75 exactly.
  const int W = 42, H = 42;
  RowMat3d V(4, 3);
  V.row(0) = at_pixel(0, 42, 0, W, H);
  V.row(1) = at_pixel(42, 42, 0, W, H);
  V.row(2) = at_pixel(42, 0, 0, W, H);
  V.row(3) = at_pixel(0, 0, 0, W, H);
  RowMat3i F(2, 3);
  F << 0, 1, 2, 0, 2, 3;
  RowMat2d uv(4, 2);
  uv << 0, 0, 1, 0, 1, 1, 0, 1;  // the square is [0,1]^2, v up
  Scene3d s;
  s.V = &V;
  s.F = &F;
  s.uv = &uv;
  s.uv_faces = &F;
  Render3dOptions o = pixel_camera(W, H, 1);
  o.checker_cells = 2;
  const Image img = orb::render_scene(s, o);
  // Cell (0,0) (lower left on screen) and (1,1) are checker_a, the others checker_b.
  EXPECT_TRUE(same(img.at(5, 36), o.checker_a));
  EXPECT_TRUE(same(img.at(36, 5), o.checker_a));
  EXPECT_TRUE(same(img.at(36, 36), o.checker_b));
  EXPECT_TRUE(same(img.at(5, 5), o.checker_b));
  // The same through a 2 x 2 texture image (texel (0,0) at the top left, v up): at texel centres
  // the bilinear lookup gives the texel itself.
  Image tex;
  tex.width = tex.height = 2;
  tex.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 0};  // red green / blue yellow
  s.texture = &tex;
  const Image t = orb::render_scene(s, o);
  EXPECT_TRUE(same(t.at(10, 10), {1, 0, 0})) << str(t.at(10, 10));
  EXPECT_TRUE(same(t.at(31, 10), {0, 1, 0})) << str(t.at(31, 10));
  EXPECT_TRUE(same(t.at(10, 31), {0, 0, 1})) << str(t.at(10, 31));
  EXPECT_TRUE(same(t.at(31, 31), {1, 1, 0})) << str(t.at(31, 31));
  // Between two texel centres: linear in u (pixel 20: u = 20.5 / 42, 0.4762 of the way to green).
  const double w = 20.5 / 42 * 2 - 0.5;
  EXPECT_TRUE(same(t.at(20, 10), {1 - w, w, 0})) << str(t.at(20, 10));
}

TEST(Render3d, SpheresAndTubesOccludeTheMeshBehindThem) {
  const int W = 60, H = 60;
  RowMat3d V(3, 3);
  V << -28, -28, 0, 28, -28, 0, 0, 28, 0;
  RowMat3i F(1, 3);
  F << 0, 1, 2;
  Scene3d s;
  s.V = &V;
  s.F = &F;
  s.spheres.push_back({Eigen::Vector3d(0, 0, 5), 6.0, Rgb{0, 0, 1}});
  s.tubes.push_back({{Eigen::Vector3d(-20, -20, 3), Eigen::Vector3d(20, -20, 3)}, 2.0, Rgb{0, 1, 0}});
  Render3dOptions o = pixel_camera(W, H, 1);
  o.flat = {1, 0, 0};
  const Image img = orb::render_scene(s, o);
  const Rgb c = img.at(W / 2, H / 2);  // sphere centre: blue, possibly with a highlight
  EXPECT_LT(c.r, 0.6);
  EXPECT_GT(c.b, 0.8);
  const Rgb t = img.at(W / 2, H / 2 + 20);  // on the tube
  EXPECT_LT(t.r, 0.6);
  EXPECT_GT(t.g, 0.8);
  EXPECT_TRUE(same(img.at(W / 2, H / 2 + 12), {1, 0, 0}));  // between them: the mesh
  // Moved behind the mesh, the sphere is hidden.
  s.spheres[0].centre.z() = -10;  // entirely behind z = 0
  s.tubes.clear();
  EXPECT_TRUE(same(orb::render_scene(s, o).at(W / 2, H / 2), {1, 0, 0}));
}

TEST(Render3d, ImageDoesNotDependOnTheThreadCount) {
  const orb::TriMesh m = orb::make_bumpy_blob(3, 0.3);
  Eigen::VectorXd val(m.num_faces());
  for (int f = 0; f < m.num_faces(); ++f) val[f] = 1 + (f % 17) / 8.0;
  Scene3d s;
  s.V = &m.V;
  s.F = &m.F;
  s.face_value = val;
  s.spheres.push_back({Eigen::Vector3d(m.V.row(0)), 0.05, orb::mark_colour(0)});
  Render3dOptions o;
  o.width = 160;
  o.height = 120;
  o.threads = 1;
  const Image a = orb::render_scene(s, o);
  o.threads = 3;
  const Image b = orb::render_scene(s, o);
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(Render3d, FittedCameraShowsTheWholeMesh) {
  const orb::TriMesh m = orb::make_torus(24, 12);
  for (double az : {0.0, 40.0, 90.0}) {
    for (double el : {0.0, 30.0, 90.0}) {
      Scene3d s;
      s.V = &m.V;
      s.F = &m.F;
      Render3dOptions o;
      o.width = 120;
      o.height = 80;
      o.supersample = 1;
      o.azimuth_deg = az;
      o.elevation_deg = el;
      const Image img = orb::render_scene(s, o);
      int inside = 0, border = 0;
      for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
          const bool bg = same(img.at(x, y), kWhite);
          inside += !bg;
          if (!bg && (x == 0 || y == 0 || x == img.width - 1 || y == img.height - 1)) ++border;
        }
      EXPECT_EQ(border, 0) << "az " << az << " el " << el << ": the mesh touches the picture border";
      EXPECT_GT(inside, img.width * img.height / 20) << "az " << az << " el " << el;
    }
  }
}

TEST(Render3d, PngRoundTrip) {
  orb::test::TempDir dir("orb_render3d");
  Image img;
  img.width = 3;
  img.height = 2;
  img.rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 200, 100, 50, 255, 255, 255};
  const std::string path = dir / "x.png";
  orb::write_png(img, path);
  cairo_surface_t* s = cairo_image_surface_create_from_png(path.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  ASSERT_EQ(cairo_image_surface_get_width(s), 3);
  ASSERT_EQ(cairo_image_surface_get_height(s), 2);
  const unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      const auto p = reinterpret_cast<const std::uint32_t*>(d + y * stride)[x];
      const size_t o = 3 * (y * 3 + x);
      EXPECT_EQ((p >> 16) & 255, img.rgb[o]);
      EXPECT_EQ((p >> 8) & 255, img.rgb[o + 1]);
      EXPECT_EQ(p & 255, img.rgb[o + 2]);
    }
  cairo_surface_destroy(s);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_THROW(orb::write_png(img, dir / "missing/x.png"), orb::IOError);
}

TEST(Render3d, BadInputIsAnInputErrorNamingTheProblem) {
  RowMat3d V(3, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  RowMat3i F(1, 3);
  F << 0, 1, 3;
  Scene3d s;
  s.V = &V;
  s.F = &F;
  Render3dOptions o;
  o.width = 32;
  o.height = 32;
  using orb::test::message_of;
  EXPECT_NE(message_of<orb::InputError>([&] { orb::render_scene(s, o); }).find("face 0 has vertex index 3"),
            std::string::npos);
  F << 0, 1, 2;
  Eigen::VectorXd fv(2), vv(3);
  fv << 1, 2;
  vv << 1, 2, 3;
  s.face_value = fv;
  EXPECT_NE(message_of<orb::InputError>([&] { orb::render_scene(s, o); }).find("face_value has 2 entries"),
            std::string::npos);
  s.face_value.resize(1);
  s.vertex_value = vv;
  EXPECT_NE(message_of<orb::InputError>([&] { orb::render_scene(s, o); }).find("at most one"), std::string::npos);
  s.face_value.resize(0);
  V(1, 0) = std::nan("");
  EXPECT_NE(message_of<orb::InputError>([&] { orb::render_scene(s, o); }).find("vertex 1 is not finite"),
            std::string::npos);
  V(1, 0) = 1;
  s.spheres.push_back({Eigen::Vector3d(0, 0, 0), 0.0, Rgb{}});
  EXPECT_NE(message_of<orb::InputError>([&] { orb::render_scene(s, o); }).find("sphere 0"), std::string::npos);
  s.spheres.clear();
  o.supersample = 0;
  EXPECT_NE(message_of<orb::InputError>([&] { orb::render_scene(s, o); }).find("supersample"), std::string::npos);
  o.supersample = 2;
  o.auto_camera = false;
  o.camera.eye = o.camera.target;
  EXPECT_NE(message_of<orb::InputError>([&] { orb::render_scene(s, o); }).find("eye and target coincide"),
            std::string::npos);
}

namespace {

// A closed mesh with a face field, corner UVs (spherical angles), a mark and a cut tube.
struct ClosedScene {
  orb::TriMesh m;
  Eigen::VectorXd val;
  RowMat2d uv;
  Scene3d s;
  explicit ClosedScene(const orb::TriMesh& mesh) : m(mesh) {
    val.resize(m.num_faces());
    for (int f = 0; f < m.num_faces(); ++f) val[f] = 1 + (f % 13) / 6.0;
    uv.resize(m.num_vertices(), 2);
    for (int i = 0; i < m.num_vertices(); ++i)
      uv.row(i) << std::atan2(m.V(i, 1), m.V(i, 0)), std::acos(std::clamp(m.V(i, 2) / m.V.row(i).norm(), -1.0, 1.0));
    s.V = &m.V;
    s.F = &m.F;
    s.spheres.push_back({Eigen::Vector3d(m.V.row(0)), 0.08, orb::mark_colour(0)});
    orb::Tube3 t;
    t.radius = 0.02;
    t.colour = orb::seam_colour(0);
    for (int i = 0; i < 4; ++i) t.points.emplace_back(m.V.row(i * 5));
    s.tubes.push_back(t);
  }
  Scene3d faces() const {
    Scene3d c = s;
    c.face_value = val;
    return c;
  }
  Scene3d checker() const {
    Scene3d c = s;
    c.uv = &uv;
    c.uv_faces = &m.F;
    return c;
  }
};

int differing_pixels(const Image& a, const Image& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  int n = 0;
  for (size_t i = 0; i + 2 < a.rgb.size() && a.rgb.size() == b.rgb.size(); i += 3)
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  return n;
}

}  // namespace

TEST(Render3d, OneRasterShadedTwiceGivesThePixelsOfTwoRenders) {
  const ClosedScene cs(orb::make_bumpy_blob(3, 0.3));
  for (bool closed : {false, true}) {
    Render3dOptions o;
    o.width = 160;
    o.height = 120;
    o.supersample = 3;
    o.azimuth_deg = 30;
    o.closed_surface = closed;
    const Scene3d a = cs.faces(), b = cs.checker();
    const orb::SceneRaster raster = orb::rasterize_scene(a, o);
    const Image fa = orb::shade_scene(raster, a, o);
    Render3dOptions ob = o;
    ob.checker_cells = 3;
    ob.ambient = 0.5;
    const Image fb = orb::shade_scene(raster, b, ob);
    EXPECT_EQ(fa.rgb, orb::render_scene(a, o).rgb) << "closed " << closed;
    EXPECT_EQ(fb.rgb, orb::render_scene(b, ob).rgb) << "closed " << closed;
    EXPECT_GT(differing_pixels(fa, fb), o.width * o.height / 10);  // two different colourings
    // The marks' colours may change between shadings, their geometry may not.
    Scene3d c = a;
    c.spheres[0].colour = Rgb{0, 0, 1};
    EXPECT_EQ(orb::shade_scene(raster, c, o).rgb, orb::render_scene(c, o).rgb);
  }
}

TEST(Render3d, ShadingARasterOfOtherGeometryOrCameraIsAnInputError) {
  const ClosedScene cs(orb::make_icosphere(2));
  Render3dOptions o;
  o.width = 64;
  o.height = 48;
  const orb::SceneRaster raster = orb::rasterize_scene(cs.s, o);
  EXPECT_THROW(orb::shade_scene(orb::SceneRaster{}, cs.s, o), orb::InputError);
  const RowMat3d V2 = cs.m.V;
  Scene3d moved = cs.s;
  moved.V = &V2;  // equal values, another object: the raster may be stale
  EXPECT_THROW(orb::shade_scene(raster, moved, o), orb::InputError);
  Scene3d sphere = cs.s;
  sphere.spheres[0].radius *= 2;
  EXPECT_THROW(orb::shade_scene(raster, sphere, o), orb::InputError);
  for (int k = 0; k < 4; ++k) {
    Render3dOptions p = o;
    if (k == 0) p.width = 65;
    if (k == 1) p.supersample = 2;
    if (k == 2) p.azimuth_deg = 10;
    if (k == 3) p.closed_surface = true;
    const std::string msg = orb::test::message_of<orb::InputError>([&] { orb::shade_scene(raster, cs.s, p); });
    EXPECT_NE(msg.find("differ from the raster"), std::string::npos) << k << ": " << msg;
  }
}

TEST(Render3d, ClosedSurfaceSkipsOnlyHiddenFaces) {
  // A closed surface seen from outside: drawing only the faces towards the eye gives the image of
  // drawing them all (perspective and orthographic, several views, faces oriented either way).
  for (int inward = 0; inward < 2; ++inward) {
    for (const orb::TriMesh& mesh0 : {orb::make_icosphere(3), orb::make_torus(32, 16)}) {
      orb::TriMesh mesh = mesh0;
      if (inward) mesh.F.col(1).swap(mesh.F.col(2));
      const ClosedScene cs(mesh);
      for (double fov : {30.0, 0.0})
        for (double az : {0.0, 70.0}) {
          Render3dOptions o;
          o.width = 120;
          o.height = 90;
          o.supersample = 2;
          o.fov_deg = fov;
          o.azimuth_deg = az;
          o.elevation_deg = 35;
          for (const Scene3d& sc : {cs.faces(), cs.checker()}) {
            const Image all = orb::render_scene(sc, o);
            o.closed_surface = true;
            const Image front = orb::render_scene(sc, o);
            o.closed_surface = false;
            EXPECT_EQ(differing_pixels(all, front), 0) << "inward " << inward << " fov " << fov << " az " << az;
          }
        }
    }
  }
  // An open mesh is drawn from both sides without the option, and loses its far side with it:
  // a half sphere seen from its open side shows its inside only without closed_surface.
  orb::TriMesh half = orb::make_icosphere(3);
  std::vector<int> keep;
  for (int f = 0; f < half.num_faces(); ++f)
    if (half.V(half.F(f, 0), 2) < 0 && half.V(half.F(f, 1), 2) < 0 && half.V(half.F(f, 2), 2) < 0) keep.push_back(f);
  RowMat3i F(static_cast<Eigen::Index>(keep.size()), 3);
  for (size_t i = 0; i < keep.size(); ++i) F.row(static_cast<Eigen::Index>(i)) = half.F.row(keep[i]);
  Scene3d s;
  s.V = &half.V;
  s.F = &F;
  Render3dOptions o;
  o.width = o.height = 40;
  o.elevation_deg = 0;  // eye on +z, looking into the bowl
  const Image both = orb::render_scene(s, o);
  o.closed_surface = true;
  const Image culled = orb::render_scene(s, o);
  EXPECT_FALSE(same(both.at(20, 20), kWhite));
  EXPECT_TRUE(same(culled.at(20, 20), kWhite));
}
