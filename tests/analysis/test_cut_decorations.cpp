// Marks and seams as the pictures draw them: the two sides of every seam in the tile picture are
// images of each other under the seam's isometry and share its colour; the 3D tubes run through
// the mesh positions of the cut and carry the same colours; mark spheres sit on the marks.
#include <gtest/gtest.h>
#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/cut_decorations.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"

using namespace orb;

namespace {
bool same(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }
}  // namespace

TEST(CutDecorations, SeamSidesAreImagesUnderTheSeamIsometryInOneColour) {
  struct Case {
    const char* group;
    TriMesh mesh;
  };
  const std::vector<Case> cases = {{"442", make_bumpy_blob(2, 0.3)}, {"632", make_icosphere(2)},
                                   {"2222", make_icosphere(2)}, {"*442", make_disk(6)}, {"o", make_torus(16, 8)}};
  for (const Case& c : cases) {
    const WallpaperGroup& g = find_group(c.group);
    const EmbedResult r = embed(c.mesh, g, suggest_marks(c.mesh, g), EmbedOptions{});
    ASSERT_TRUE(r.usable()) << c.group << ": " << r.message;
    const std::vector<Polyline2> lines = seam_polylines(r.cut, r.uv);
    // The cut's isometries are the reference tile's; the result is that tile under shape_map L,
    // where seam sides are related by L g L^-1.
    const Eigen::Matrix2d L = r.shape_map, Li = L.inverse();
    ASSERT_EQ(lines.size(), 2 * r.cut.seams.size() + r.cut.mirrors.size()) << c.group;
    for (size_t i = 0; i < r.cut.seams.size(); ++i) {
      const SeamPair& sp = r.cut.seams[i];
      const Polyline2 &a = lines[2 * i], &b = lines[2 * i + 1];
      ASSERT_EQ(a.points.size(), b.points.size());
      EXPECT_TRUE(same(a.colour, seam_colour(static_cast<int>(i))) && same(b.colour, a.colour)) << c.group;
      for (size_t k = 0; k < a.points.size(); ++k)
        EXPECT_LT((L * sp.g(Li * a.points[k]) - b.points[k]).norm(), 1e-8) << c.group << " seam " << i << " point " << k;
    }
    for (size_t m = 0; m < r.cut.mirrors.size(); ++m) {
      const Polyline2& l = lines[2 * r.cut.seams.size() + m];
      EXPECT_TRUE(same(l.colour, mirror_colour()));
      const MirrorSide& ms = r.cut.mirrors[m];
      const Eigen::Vector2d n(-ms.dir.y(), ms.dir.x());
      for (const auto& p : l.points) EXPECT_LT(std::abs((Li * p - ms.point).dot(n)), 1e-8) << c.group << " mirror " << m;
    }

    const TriMesh& mesh = r.mesh(c.mesh);
    const CutDecorations3d deco = cut_decorations_3d(mesh.V, r.cut);
    ASSERT_EQ(deco.tubes.size(), r.cut.seams.size() + r.cut.mirrors.size()) << c.group;
    for (size_t i = 0; i < r.cut.seams.size(); ++i) {
      const Tube3& t = deco.tubes[i];
      EXPECT_TRUE(same(t.colour, seam_colour(static_cast<int>(i))));
      ASSERT_EQ(t.points.size(), r.cut.seams[i].a.size());
      for (size_t k = 0; k < t.points.size(); ++k) {
        const int v = r.cut.cut.orig[r.cut.seams[i].a[k]];
        EXPECT_EQ((t.points[k] - mesh.V.row(v).transpose()).norm(), 0.0);
        // Both sides of a seam are copies of the same mesh vertices.
        EXPECT_EQ(r.cut.cut.orig[r.cut.seams[i].b[k]], v) << c.group;
      }
    }
    ASSERT_EQ(deco.spheres.size(), r.cut.mark_roles.size());
    for (size_t k = 0; k < deco.spheres.size(); ++k) {
      EXPECT_TRUE(same(deco.spheres[k].colour, mark_colour(static_cast<int>(k))));
      const int v = r.cut.role_vertex.at(r.cut.mark_roles[k]);
      EXPECT_EQ((deco.spheres[k].centre - mesh.V.row(v).transpose()).norm(), 0.0);
      EXPECT_GT(deco.spheres[k].radius, deco.tubes.empty() ? 0.0 : deco.tubes[0].radius);
    }
  }
}

TEST(CutDecorations, PaletteColoursAreDistinctAndRepeat) {
  for (int i = 0; i < seam_colour_count(); ++i)
    for (int j = i + 1; j < seam_colour_count(); ++j) EXPECT_FALSE(same(seam_colour(i), seam_colour(j))) << i << " " << j;
  EXPECT_TRUE(same(seam_colour(seam_colour_count()), seam_colour(0)));
  EXPECT_TRUE(same(mark_colour(mark_colour_count() + 1), mark_colour(1)));
  EXPECT_TRUE(same(seam_colour(-3), seam_colour(0)));
  // Seams stay apart from the distortion map's lightest and darkest colours.
  for (int i = 0; i < seam_colour_count(); ++i)
    for (double t : {0.0, 1.0}) {
      const Rgb a = seam_colour(i), b = ColourMap::distortion().at(t);
      EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.3) << i;
    }
}

TEST(CutDecorations, ViewFacesTheMarksAndAFlatMeshFaceOn) {
  // Marks on the +x side of a sphere: the view comes from +x (within the candidates' spacing).
  const TriMesh m = make_icosphere(2);
  CutDecorations3d d;
  for (const Eigen::Vector3d p : {Eigen::Vector3d(1, 0.1, 0), Eigen::Vector3d(0.9, -0.2, 0.3), Eigen::Vector3d(0.95, 0, -0.3)})
    d.spheres.push_back({p.normalized(), 0.05, mark_colour(0)});
  const Eigen::Vector3d v = view_towards(d, m.V);
  EXPECT_NEAR(v.norm(), 1.0, 1e-12);
  EXPECT_GT(v.x(), 0.7) << v.transpose();
  // A flat disk in the z = 0 plane with its marks on the boundary is seen along z.
  const TriMesh disk = make_disk(5);
  CutDecorations3d b;
  b.spheres.push_back({Eigen::Vector3d(disk.V.row(disk.num_vertices() - 1)), 0.05, mark_colour(0)});
  const Eigen::Vector3d w = view_towards(b, disk.V);
  EXPECT_GT(std::abs(w.z()), 0.99) << w.transpose();
  EXPECT_EQ(view_towards(CutDecorations3d{}, m.V), Eigen::Vector3d::UnitZ());
}
