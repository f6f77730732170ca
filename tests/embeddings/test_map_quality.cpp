// The face part of a map's status (map_quality.h): a long protrusion far from the marks collapses
// below double precision (positive, not flipped: a warning naming the region, with a hint), a
// constructed layout with every kind of face is classified exactly, extreme distortion is a
// warning naming its faces, and extreme tile shapes are refused up front.
#include <gtest/gtest.h>
#include <cmath>
#include <limits>
#include <string>
#include <vector>
#include "mesh_fixtures.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/orient2d.h"
#include "orbifold/core/report.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/map_quality.h"
#include "test_helpers.h"
#include "test_support.h"

using namespace orb;

namespace {

#define EXPECT_CONTAINS(haystack, needle)                                                            \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos)                                  \
      << "text: \"" << (haystack) << "\"\n does not contain: \"" << (needle) << "\""

// Tube lengths at which the far end of the capsule is collapsed (faces with doubled UV area down
// to ~1e3 ulp^2 for cotan, ~4e2 ulp^2 for mvc, below the bound of ~1e4 ulp^2) but every face is
// still exactly positive; some 4 units longer the solve's rounding flips faces there.
constexpr double kCapsuleLength = 32;
double collapsing_length(WeightType w) { return w == WeightType::MeanValue ? 30 : kCapsuleLength; }

/// Three marks on ring 2 of the capsule (near its bottom end), a third of a turn apart.
std::vector<int> bottom_marks(int n = 12) { return {2 * n, 2 * n + n / 3, 2 * n + 2 * n / 3}; }

const MapWarning* finding(const EmbedResult& r, const std::string& kind) {
  for (const auto& w : r.findings)
    if (w.kind == kind) return &w;
  return nullptr;
}

}  // namespace

TEST(MapQuality, CapsuleFixtureIsAClosedOutwardSphere) {
  const TriMesh m = test::capsule(kCapsuleLength);
  const MeshReport rep = make_report(m);
  EXPECT_TRUE(rep.clean()) << rep.text();
  EXPECT_EQ(rep.surface, SurfaceType::Sphere);
  EXPECT_TRUE(rep.oriented);
  double volume = 0;  // positive for outward faces
  for (int f = 0; f < m.num_faces(); ++f)
    volume += Eigen::Vector3d(m.V.row(m.F(f, 0))).dot(Eigen::Vector3d(m.V.row(m.F(f, 1))).cross(Eigen::Vector3d(m.V.row(m.F(f, 2))))) / 6;
  EXPECT_NEAR(volume, 3.0 * kCapsuleLength + 1.0, 1e-9);  // 12-gon prism (area 3) and two cones of height 0.5
}

// Issue 10.4: a harmonic map shrinks the far end of a long protrusion exponentially. Its faces
// stay exactly positive (bijective), so the run is a warning (collapsed-faces, usable) naming
// where they are and how to avoid it, not "flipped" (before: status flipped-faces, "0 flipped and
// N degenerate faces", exit 4).
TEST(MapQuality, FarProtrusionIsCollapsedNotFlipped) {
  const WallpaperGroup& g = find_group("442");
  for (WeightType w : {WeightType::Cotan, WeightType::MeanValue}) {
    SCOPED_TRACE(to_string(w));
    const double length = collapsing_length(w);
    const TriMesh m = test::capsule(length);
    EmbedOptions o;
    o.weights = w;
    const EmbedResult r = embed(m, g, bottom_marks(), o);
    EXPECT_EQ(r.flipped_faces, 0);
    EXPECT_EQ(r.degenerate_faces, 0);
    ASSERT_GT(r.collapsed_faces, 0) << r.brief_report();
    EXPECT_EQ(r.status, EmbedStatus::CollapsedFaces) << r.message;
    EXPECT_TRUE(r.usable());
    EXPECT_CONTAINS(r.message, std::to_string(r.collapsed_faces) + " faces collapsed below double precision");
    EXPECT_CONTAINS(r.message, "--cones auto");
    // Every collapsed face is exactly positive, below the bound, and on the far half of the tube.
    const double bound = collapsed_area_bound(tile_diameter(r.tile));
    const MapWarning* c = finding(r, "collapsed-faces");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->faces, r.collapsed_faces);
    int counted = 0;
    for (int f = 0; f < r.uv_faces.rows(); ++f) {
      const Eigen::Vector2d a = r.uv.row(r.uv_faces(f, 0)), b = r.uv.row(r.uv_faces(f, 1)), d = r.uv.row(r.uv_faces(f, 2));
      ASSERT_EQ(orient2d_sign(a, b, d), 1) << "face " << f;
      const double det = (b - a).x() * (d - a).y() - (b - a).y() * (d - a).x();
      if (!(det <= bound)) continue;
      ++counted;
      double z = 0;
      for (int k = 0; k < 3; ++k) z += m.V(r.cut.cut.orig[r.uv_faces(f, k)], 2) / 3;
      EXPECT_GT(z, length / 2) << "face " << f << " collapsed near the marks";
    }
    EXPECT_EQ(counted, r.collapsed_faces);
    // The region: one component at the far end, the nearest mark named, the hint a vertex in it.
    ASSERT_FALSE(c->regions.empty());
    const FaceRegion& reg = c->regions.front();
    EXPECT_GT(reg.box_min.z(), length / 2);
    EXPECT_GT(m.V(reg.center_vertex, 2), length / 2);
    EXPECT_GE(reg.nearest_mark, 0);
    EXPECT_EQ(reg.nearest_mark_vertex, bottom_marks()[static_cast<size_t>(reg.nearest_mark)]);
    EXPECT_CONTAINS(r.message, "e.g. vertex " + std::to_string(reg.center_vertex));
    const nlohmann::json j = r.to_json();
    EXPECT_EQ(j.at("status"), "collapsed-faces");
    EXPECT_EQ(j.at("usable"), true);
    EXPECT_EQ(j.at("collapsed_faces"), r.collapsed_faces);
    EXPECT_EQ(j.at("findings").at(0).at("kind"), "collapsed-faces");
    // The invariant kit agrees (positive weights: no flips; collapse allowed).
    test::InvariantTolerances tol;
    tol.allow_collapsed = true;
    test::expect_orbifold_invariants(m, g, r, w, tol);
  }
  // The hint works: automatic marks spread along the tube leave nothing collapsed.
  const TriMesh m = test::capsule(kCapsuleLength);
  const EmbedResult a = embed(m, g, suggest_marks(m, g));
  EXPECT_EQ(a.collapsed_faces + a.degenerate_faces + a.flipped_faces, 0) << a.brief_report();
}

// A constructed layout with one face of each kind, fed to the census and the verdict.
TEST(MapQuality, ConstructedLayoutIsClassifiedExactly) {
  const double u = std::ldexp(1.0, -52);  // ulp of 1
  RowMat2d uv(9, 2);
  uv << 0, 0, 1, 0, 0, 1,                            // 0-2: a well-shaped face
      0.5, 0.5, 12, 12, 24, 24,                      // 3-5: exactly collinear (rounding says otherwise)
      1, 1, 1 + 20 * u, 1, 1, 1 + 20 * u;            // 6-8: exactly positive, 20 ulps wide
  RowMat3i F(5, 3);
  F << 0, 1, 2,   // positive
      0, 2, 1,    // flipped
      3, 4, 5,    // degenerate (exact zero)
      6, 7, 8,    // collapsed: doubled area 400 ulp^2 < 1e4 ulp^2 at scale 1
      8, 7, 6;    // its mirror image: flipped however small
  const FaceOrientation o = face_orientation(F, uv, 1.0);
  EXPECT_EQ(o.flipped_ids, (std::vector<int>{1, 4}));
  EXPECT_EQ(o.degenerate_ids, (std::vector<int>{2}));
  EXPECT_EQ(o.collapsed_ids, (std::vector<int>{3}));
  EXPECT_EQ(o.flipped, 2);
  EXPECT_EQ(o.degenerate, 1);
  EXPECT_EQ(o.collapsed, 1);
  // The bound scales with the image: at scale 1e-3 the 20-ulp face is resolved.
  RowMat3i F1 = F.row(3);
  EXPECT_EQ(face_orientation(F1, uv, 1e-3).collapsed, 0);
  // Verdicts: flipped or zero-area faces are a failure, collapsed ones alone a warning.
  const Eigen::VectorXd K = Eigen::VectorXd::Ones(5);
  EXPECT_EQ(face_verdict(o, K, {}).status, MapStatus::FlippedFaces);
  FaceOrientation only_collapsed;
  only_collapsed.collapsed = 1;
  only_collapsed.collapsed_ids = {3};
  const FaceVerdict v = face_verdict(only_collapsed, K, {});
  EXPECT_EQ(v.status, MapStatus::CollapsedFaces);
  EXPECT_TRUE(is_warning(v.status));
  EXPECT_CONTAINS(v.message, "1 face collapsed below double precision");
}

// Issue 10.3 (last bullet): max K over 1e3 on a bijective map is a warning naming the faces,
// never a silent ok (before: status ok). The map is built by hand: face 1 is stretched 5000:1.
TEST(MapQuality, ExtremeDistortionIsAWarningNamingTheFaces) {
  RowMat3d V(4, 3);
  V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0;
  RowMat3i F(2, 3);
  F << 0, 1, 2, 1, 3, 2;
  RowMat2d uv(4, 2);
  uv << 0, 0, 1, 0, 0, 1, 5000, 1;  // face 1: (1,0) (5000,1) (0,1)
  const FaceOrientation o = face_orientation(F, uv, 5000);
  ASSERT_EQ(o.flipped + o.degenerate + o.collapsed, 0);
  const FaceDistortion d = face_conformal_distortion(V, F, uv, F);
  ASSERT_NEAR(d.per_face[0], 1.0, 1e-12);
  ASSERT_GT(d.per_face[1], kExtremeDistortion);
  MapQualityInput q;
  q.V = &V;
  q.F3 = &F;
  q.marks = {0};
  const FaceVerdict v = face_verdict(o, d.per_face, q);
  EXPECT_EQ(v.status, MapStatus::ExtremeDistortion);
  ASSERT_EQ(v.findings.size(), 1u);
  EXPECT_EQ(v.findings[0].faces, 1);
  EXPECT_NEAR(v.findings[0].max_distortion, d.per_face[1], 1e-9 * d.per_face[1]);
  ASSERT_EQ(v.findings[0].regions.size(), 1u);
  EXPECT_EQ(v.findings[0].regions[0].first_faces, (std::vector<int>{1}));
  EXPECT_EQ(v.findings[0].regions[0].min_vertex, 1);
  EXPECT_EQ(v.findings[0].regions[0].max_vertex, 3);
  EXPECT_EQ(v.findings[0].regions[0].nearest_mark_vertex, 0);
  EXPECT_CONTAINS(v.message, "1 face with conformal distortion over 1000");
  EXPECT_CONTAINS(v.message, "face 1 around vertex");
  // Below the threshold: ok.
  uv(3, 0) = 2;
  EXPECT_EQ(face_verdict(face_orientation(F, uv, 2), face_conformal_distortion(V, F, uv, F).per_face, q).status,
            MapStatus::Ok);
}

// Through the solver: a 2222 tile stretched 1e4 : 1e-4 without the shape fix gives max K ~1e8.
TEST(MapQuality, StretchedTileWithoutShapeFixWarnsOfExtremeDistortion) {
  const TriMesh m = make_icosphere(2);
  const WallpaperGroup& g = find_group("2222");
  EmbedOptions o;
  o.shape_fix = false;
  o.tile_shape << 1e4, 0, 0, 1e-4;
  const EmbedResult r = embed(m, g, suggest_marks(m, g), o);
  EXPECT_EQ(r.flipped_faces + r.degenerate_faces + r.collapsed_faces, 0) << r.brief_report();
  ASSERT_GT(r.distortion_max, kExtremeDistortion);
  EXPECT_EQ(r.status, EmbedStatus::ExtremeDistortion) << r.message;
  EXPECT_TRUE(r.usable());
  const MapWarning* w = finding(r, "extreme-distortion");
  ASSERT_NE(w, nullptr);
  int over = 0;
  for (int f = 0; f < r.distortion.size(); ++f) over += r.distortion[f] > kExtremeDistortion;
  EXPECT_EQ(w->faces, over);
  // With the fix the same shape is corrected: ok.
  o.shape_fix = true;
  EXPECT_EQ(embed(m, g, suggest_marks(m, g), o).status, EmbedStatus::Ok);
}

// Issue 10.9: an extreme tile shape is refused up front with the reason (before: non-finite UVs
// that only the picture writer noticed).
TEST(MapQuality, ExtremeTileShapeIsRefusedUpFront) {
  EmbedOptions o;
  std::string why;
  o.tile_shape << 1e10, 0, 0, 1e-10;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_CONTAINS(why, "stretches the tile by 1e+20");
  const TriMesh m = make_icosphere(2);
  const WallpaperGroup& g = find_group("2222");
  const std::string msg = test::message_of<InputError>([&] { embed(m, g, suggest_marks(m, g), o); });
  EXPECT_CONTAINS(msg, "tile_shape");
  // Rotated the same: still refused (the singular values count, not the entries).
  const double c = std::cos(0.4), s = std::sin(0.4);
  Eigen::Matrix2d R;
  R << c, -s, s, c;
  o.tile_shape = R * Eigen::Vector2d(1e5, 1e-5).asDiagonal() * R.transpose();
  EXPECT_FALSE(o.valid(&why));
  // Scales alone beyond the determinant bounds.
  o.tile_shape = 1e7 * Eigen::Matrix2d::Identity();
  EXPECT_FALSE(o.valid(&why));
  EXPECT_CONTAINS(why, "determinant");
  // At the bound the result is exact and finite.
  o.tile_shape << 1e4, 0, 0, 1e-4;
  ASSERT_TRUE(o.valid(&why)) << why;
  const EmbedResult r = embed(m, g, suggest_marks(m, g), o);
  EXPECT_TRUE(r.uv.allFinite());
  EXPECT_TRUE(r.usable()) << r.message;
  // solve_with_shape applies the same check.
  OrbifoldSolver solver(m, g, suggest_marks(m, g));
  Eigen::Matrix2d D;
  D << 1e10, 0, 0, 1e-10;
  EXPECT_CONTAINS(test::message_of<InputError>([&] { solver.solve_with_shape(D); }), "stretches the tile");
}
