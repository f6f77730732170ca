// The 3D pictures of the applications, checked on their pixels: the two halves of transfer.png
// show the same colour at corresponding points (the marks, and vertices of A against their
// images on B), and not with B's own field; the pattern render shows the pattern at the texture
// coordinates of the surface point under each pixel; the quads render draws the quad edges dark
// and the quad interiors in the face colour; the writers put them in transfer.png / render.png / quads.png.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "orbifold/analysis/application_renders.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/experiments/map_outputs.h"
#include "orbifold/experiments/pattern_outputs.h"
#include "orbifold/experiments/quad_outputs.h"
#include "../test_helpers.h"

namespace fs = std::filesystem;
using namespace orb;

namespace {

/// Unshaded views (ambient 1, no diffuse) so a colour depends on the surface point only.
ApplicationView flat_view(int w, int h) {
  ApplicationView v;
  v.render.width = w;
  v.render.height = h;
  v.render.supersample = 3;
  v.render.ambient = 1;
  v.render.diffuse = 0;
  v.render.threads = 1;
  v.marks = false;
  return v;
}

double diff(const Rgb& a, const Rgb& b) { return std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)}); }

/// The pixel under p for camera cam, or false if p is off the picture or turned away from the
/// eye (the meshes here are star-shaped about `centre`: a point faces the eye when its outward
/// direction does, with a margin).
bool pixel_of(const Camera& cam, const Eigen::Vector3d& p, const Eigen::Vector3d& centre, int w, int h, int* x, int* y) {
  const Eigen::Vector3d n = (p - centre).normalized(), to_eye = (cam.eye - p).normalized();
  if (n.dot(to_eye) < 0.4) return false;
  const Eigen::Vector3d q = project_to_pixel(cam, p, w, h);
  *x = static_cast<int>(std::floor(q.x()));
  *y = static_cast<int>(std::floor(q.y()));
  return *x >= 1 && *y >= 1 && *x < w - 1 && *y < h - 1;
}

Eigen::Vector3d centre_of(const RowMat3d& V) { return 0.5 * (V.colwise().maxCoeff() + V.colwise().minCoeff()).transpose(); }

struct Agreement {
  int compared = 0, agreeing = 0;
};

/// Colours of A's vertices in the left half against their images on B in the right half.
Agreement compare_halves(const SurfaceMapResult& r, const Image& img, const Camera& ca, const Camera& cb, int w, int h) {
  Agreement out;
  const Eigen::Vector3d c_a = centre_of(r.a.mesh.V), c_b = centre_of(r.b.mesh.V);
  for (int v = 0; v < r.a.mesh.num_vertices(); ++v) {
    if (r.a_to_b.image[static_cast<size_t>(v)].face < 0) continue;
    int xa, ya, xb, yb;
    if (!pixel_of(ca, r.a.mesh.V.row(v).transpose(), c_a, w, h, &xa, &ya)) continue;
    if (!pixel_of(cb, r.a_to_b.positions.row(v).transpose(), c_b, w, h, &xb, &yb)) continue;
    ++out.compared;
    out.agreeing += diff(img.at(xa, ya), img.at(w + xb, yb)) < 0.08;
  }
  return out;
}

}  // namespace

TEST(ApplicationRenders, TransferHalvesAgreeAtCorrespondingPoints) {
  const TriMesh A = make_icosphere(3);
  TriMesh B = make_icosphere(3, 0.05, 7);
  B.V.col(0) *= 1.6;
  B.V.col(2) *= 0.8;
  const WallpaperGroup& g = find_group("2222");
  const std::vector<int> ma = suggest_marks(A, g), mb = suggest_marks(B, g);
  const SurfaceMapResult r = compute_surface_map(A, B, g, ma, mb);
  ASSERT_EQ(r.status, MapStatus::Ok) << r.message;
  // A smooth field (x on the unit sphere A: linear on A's faces), carried to B by the map.
  const Eigen::VectorXd fa = A.V.col(0) / A.V.col(0).cwiseAbs().maxCoeff();
  const Eigen::VectorXd fb = pull_field(r.b_to_a, A, fa);
  const int w = 320, h = 240;
  Camera ca, cb;
  const Image img = render_transfer(r, fa, fb, flat_view(w, h), &ca, &cb);
  ASSERT_EQ(img.width, 2 * w);
  ASSERT_EQ(img.height, h);
  // The marks: mark k of A and mark k of B carry the same value.
  int marks_compared = 0;
  for (size_t k = 0; k < ma.size(); ++k) {
    int xa, ya, xb, yb;
    if (!pixel_of(ca, A.V.row(ma[k]).transpose(), centre_of(A.V), w, h, &xa, &ya)) continue;
    if (!pixel_of(cb, B.V.row(mb[k]).transpose(), centre_of(B.V), w, h, &xb, &yb)) continue;
    ++marks_compared;
    EXPECT_LT(diff(img.at(xa, ya), img.at(w + xb, yb)), 0.08) << "mark " << k;
    EXPECT_LT(diff(img.at(xa, ya), ColourMap::distortion().at(normalized(fa(ma[k]), -1, 1))), 0.08) << "mark " << k;
  }
  EXPECT_GE(marks_compared, 1);  // the views are aimed at the marks
  const Agreement good = compare_halves(r, img, ca, cb, w, h);
  ASSERT_GT(good.compared, 50);
  EXPECT_GT(good.agreeing, 0.9 * good.compared) << good.agreeing << " of " << good.compared;
  // B drawn with a field of its own (not carried by the map) disagrees: the check can fail.
  const Image wrong = render_transfer(r, fa, transfer_field(B), flat_view(w, h));
  const Agreement bad = compare_halves(r, wrong, ca, cb, w, h);
  EXPECT_LT(bad.agreeing, 0.6 * bad.compared) << bad.agreeing << " of " << bad.compared;
  // Sizes are checked.
  EXPECT_THROW(render_transfer(r, fa, fa.head(10), flat_view(w, h)), InputError);
}

TEST(ApplicationRenders, PatternRenderShowsThePatternAtEachSurfacePoint) {
  const TriMesh m = make_icosphere(3);
  const WallpaperGroup& g = find_group("442");
  const EmbedResult r = embed(m, g, suggest_marks(m, g));
  ASSERT_TRUE(r.usable()) << r.message;
  PatternOptions po;
  po.kind = PatternKind::Squares;
  po.scale = 2;
  const SymmetricPattern p(group_frame(g, r.tile), po);
  const Image tex = p.texture(512, 512);
  const int w = 400, h = 300;
  Camera cam;
  const TriMesh& mesh = r.mesh(m);
  const Image img = render_pattern(mesh, r, p, tex, flat_view(w, h), &cam);
  int compared = 0, agreeing = 0;
  const Eigen::Vector3d c = centre_of(mesh.V);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    for (int k = 0; k < 3; ++k) {
      x += mesh.V.row(mesh.F(f, k)).transpose() / 3;
      u += r.uv.row(r.cut.cut.F(f, k)).transpose() / 3;
    }
    // Only where the pattern is locally constant (not on a motif's border).
    bool constant = true;
    for (int k = 0; k < 3; ++k)
      constant = constant && diff(p.colour(u), p.colour(0.6 * u + 0.4 * Eigen::Vector2d(r.uv.row(r.cut.cut.F(f, k))))) < 0.02;
    int px, py;
    if (!constant || !pixel_of(cam, x, c, w, h, &px, &py)) continue;
    ++compared;
    agreeing += diff(img.at(px, py), p.colour(u)) < 0.08;
  }
  ASSERT_GT(compared, 40);
  EXPECT_GT(agreeing, 0.9 * compared) << agreeing << " of " << compared;
}

TEST(ApplicationRenders, QuadRenderDrawsTheEdgesDarkAndTheQuadsLight) {
  const TriMesh m = make_icosphere(3);
  const WallpaperGroup& g = find_group("2222");
  EmbedOptions eo;
  eo.shape_fix = false;
  const MappedSurface s = embed_for_map(m, g, suggest_marks(m, g), eo);
  QuadMeshOptions qo;
  qo.resolution = 5;
  const QuadMeshResult q = extract_quads(s, g, qo);
  ASSERT_GT(q.quads.size(), 40u);
  const int w = 400, h = 300;
  Camera cam;
  const QuadColours colours;
  const Image img = render_quads(q, s, flat_view(w, h), &cam, 0.06, colours);
  const Eigen::Vector3d c = centre_of(q.V);
  int edges = 0, dark = 0, cells = 0, light = 0;
  for (const auto& quad : q.quads) {
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d a = q.V.row(quad[k]).transpose(), b = q.V.row(quad[(k + 1) % 4]).transpose();
      centre += a / 4;
      int px, py;
      if (!pixel_of(cam, 0.5 * (a + b), c, w, h, &px, &py)) continue;
      ++edges;
      dark += luminance(img.at(px, py)) < luminance(colours.face) - 0.3;  // the tube (with its highlight)
    }
    int px, py;
    if (!pixel_of(cam, centre, c, w, h, &px, &py)) continue;
    ++cells;
    light += diff(img.at(px, py), colours.face) < 0.05;
  }
  ASSERT_GT(edges, 30);
  ASSERT_GT(cells, 8);
  EXPECT_GT(dark, 0.9 * edges) << dark << " of " << edges;
  EXPECT_GT(light, 0.9 * cells) << light << " of " << cells;
  EXPECT_GT(luminance(colours.face) - luminance(colours.edge), 0.5);
}

TEST(ApplicationRenders, WritersPutTheRendersInTheirFiles) {
  test::TempDir dir("orb_app_renders");
  const TriMesh m = make_icosphere(2);
  const WallpaperGroup& g = find_group("2222");
  EmbedOptions eo;
  eo.shape_fix = false;
  const MappedSurface s = embed_for_map(m, g, suggest_marks(m, g), eo);
  QuadMeshOptions qo;
  qo.resolution = 2;
  const QuadMeshResult q = extract_quads(s, g, qo);
  OutputOptions oo;
  oo.image_width = 240;
  const std::string d = (dir.path() / "quads").string();
  write_quad_outputs(d, s, q, qo, oo);
  const ApplicationView v = application_view(oo, 2 * static_cast<long long>(q.quads.size()), oo.image_width);
  const Image expect = render_quads(q, s, v);
  const Image got = read_png(d + "/quads.png");
  EXPECT_EQ(got.width, expect.width);
  EXPECT_EQ(got.rgb, expect.rgb);
  EXPECT_TRUE(fs::exists(d + "/quads_plane.png"));
  // render off: no 3D picture, and summary.json says why.
  oo.render = false;
  const std::string d2 = (dir.path() / "quads_off").string();
  write_quad_outputs(d2, s, q, qo, oo);
  EXPECT_FALSE(fs::exists(d2 + "/quads.png"));
  EXPECT_TRUE(fs::exists(d2 + "/quads_plane.png"));
}
