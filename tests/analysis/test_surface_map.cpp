// Surface-to-surface maps through a common orbifold: identity on the same mesh and on a rigidly
// moved copy, every vertex located exactly once (against brute force), marks on marks, the
// bookkeeping of meshes whose boundary chords were split, and the overlap check can fail.
#include <gtest/gtest.h>
#include <random>
#include "orbifold/analysis/surface_map.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/groups/group_elements.h"
#include "../test_support.h"

using namespace orb;

namespace {

double diag(const TriMesh& m) { return (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm(); }

/// Max distance of f(v) from `expected` row v, relative to the diagonal of `expected`.
double max_deviation(const MapDirection& d, const RowMat3d& expected) {
  double e = 0;
  for (int v = 0; v < expected.rows(); ++v) {
    const double dv = (d.positions.row(v) - expected.row(v)).norm();
    e = std::max(e, std::isfinite(dv) ? dv : 1e300);
  }
  return e / diag(TriMesh{expected, {}});
}

}  // namespace

TEST(SurfaceMap, SameMeshSameMarksIsTheIdentity) {
  for (const char* name : {"442", "333", "632", "2222", "*442", "o"}) {
    const WallpaperGroup& g = find_group(name);
    const TriMesh m = g.topology == SurfaceType::Disk ? test::disk_with_chords(3) : test::mesh_of(g.topology, 4);
    const std::vector<int> marks = suggest_marks(m, g);
    const SurfaceMapResult r = compute_surface_map(m, m, g, marks, marks);
    ASSERT_EQ(r.status, MapStatus::Ok) << name << ": " << r.message;
    EXPECT_EQ(r.a_to_b.not_located, 0) << name;
    EXPECT_EQ(r.a_to_b.multiply_located, 0) << name;
    EXPECT_LT(max_deviation(r.a_to_b, m.V), 1e-9) << name;
    EXPECT_LT(max_deviation(r.b_to_a, m.V), 1e-9) << name;
    EXPECT_LT(r.round_trip_a.max, 1e-9) << name;
    // Each vertex lands on itself: a barycentric weight 1 on that vertex of its image face.
    for (int v = 0; v < m.num_vertices(); v += 7) {
      const SurfacePoint& p = r.a_to_b.image[static_cast<size_t>(v)];
      ASSERT_GE(p.face, 0);
      int k = 0;
      while (k < 3 && m.F(p.face, k) != v) ++k;
      ASSERT_LT(k, 3) << name << " vertex " << v << " mapped into a face that does not hold it";
      EXPECT_NEAR(p.bary(k), 1.0, 1e-9);
    }
    EXPECT_NEAR(r.distortion.of("conformal").minCoeff(), 1.0, 1e-6) << name;
    EXPECT_NEAR(r.distortion.of("conformal").maxCoeff(), 1.0, 1e-6) << name;
  }
}

TEST(SurfaceMap, RigidlyMovedCopyIsTheIdentity) {
  const TriMesh a = make_bumpy_blob(3, 0.3, 9);
  TriMesh b = a;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -0.5).normalized()).toRotationMatrix();
  const Eigen::RowVector3d t(3.0, -1.5, 20.0);
  b.V = ((a.V * R.transpose()).rowwise() + t).eval();
  for (const char* name : {"442", "2222"}) {
    const WallpaperGroup& g = find_group(name);
    const std::vector<int> marks = suggest_marks(a, g);
    const SurfaceMapResult r = compute_surface_map(a, b, g, marks, marks);
    ASSERT_EQ(r.status, MapStatus::Ok) << r.message;
    EXPECT_LT(max_deviation(r.a_to_b, b.V), 1e-9) << name;
    EXPECT_LT(max_deviation(r.b_to_a, a.V), 1e-9) << name;
  }
}

TEST(SurfaceMap, EveryVertexLocatedExactlyOnceAgainstBruteForce) {
  const TriMesh a = make_icosphere(3, 0.1, 2);
  const TriMesh b = make_bumpy_blob(3, 0.4, 5);
  for (const char* name : {"442", "333", "632", "2222"}) {
    const WallpaperGroup& g = find_group(name);
    const std::vector<int> ma = suggest_marks(a, g), mb = suggest_marks(b, g);
    const SurfaceMapResult r = compute_surface_map(a, b, g, ma, mb);
    ASSERT_EQ(r.status, MapStatus::Ok) << name << ": " << r.message;
    ASSERT_EQ(r.a_to_b.not_located, 0);
    ASSERT_EQ(r.a_to_b.multiply_located, 0);
    ASSERT_EQ(r.b_to_a.not_located, 0);
    // Brute force over a wide set of group elements and every face of B's embedding: the distinct
    // 3D points found for a vertex of A are exactly one, the map's image.
    const EmbedResult& eb = r.b.embedding;
    const std::vector<Isometry> E = group_elements_near(eb.tile, 6.0 * std::sqrt(eb.tile.area()));
    for (int v = 0; v < a.num_vertices(); v += 11) {
      const Eigen::Vector2d p = r.a.embedding.uv.row(r.a.embedding.cut.reference_copy[v]);
      std::vector<Eigen::Vector3d> hits;
      for (const Isometry& e : E) {
        const Eigen::Vector2d q = e.inverse()(p);
        for (int f = 0; f < eb.uv_faces.rows(); ++f) {
          const Eigen::Vector2d x0 = eb.uv.row(eb.uv_faces(f, 0)), x1 = eb.uv.row(eb.uv_faces(f, 1)),
                                x2 = eb.uv.row(eb.uv_faces(f, 2));
          Eigen::Matrix2d M;
          M << x1 - x0, x2 - x0;
          const Eigen::Vector2d l = M.inverse() * (q - x0);
          const Eigen::Vector3d bary(1 - l.sum(), l.x(), l.y());
          if (bary.minCoeff() < -1e-9) continue;
          const Eigen::Vector3d x = r.b.position(r.b.point_of(f, bary));
          bool seen = false;
          for (const auto& h : hits) seen = seen || (h - x).norm() < 1e-7 * diag(b);
          if (!seen) hits.push_back(x);
        }
      }
      ASSERT_EQ(hits.size(), 1u) << name << " vertex " << v;
      EXPECT_LT((hits[0] - r.a_to_b.positions.row(v).transpose()).norm(), 1e-9 * diag(b));
    }
    // Marks on marks, both ways.
    for (size_t k = 0; k < ma.size(); ++k) {
      EXPECT_LT((r.a_to_b.positions.row(ma[k]) - b.V.row(mb[k])).norm(), 1e-9 * diag(b)) << name;
      EXPECT_LT((r.b_to_a.positions.row(mb[k]) - a.V.row(ma[k])).norm(), 1e-9 * diag(a)) << name;
    }
    // A bijective smooth map and its inverse, sampled at the vertices: the round trip is small.
    EXPECT_LT(r.round_trip_a.median, 0.01) << name;
    EXPECT_EQ(r.reversed_faces, 0) << name;
  }
}

TEST(SurfaceMap, SplitChordsMapToTheFacesAsRead) {
  // A disk with boundary chords onto *442 (mirrors): the chords are split before embedding, the
  // map still names faces of the mesh as read with coordinates that reproduce the positions.
  const TriMesh a = test::disk_with_chords(7);
  ASSERT_GT(test::count_boundary_chords(a), 0);
  const WallpaperGroup& g = find_group("*442");
  const std::vector<int> marks = suggest_marks(a, g);
  const SurfaceMapResult r = compute_surface_map(a, a, g, marks, marks);
  ASSERT_EQ(r.status, MapStatus::Ok) << r.message;
  EXPECT_GT(r.a.refined.num_vertices(), a.num_vertices());
  for (int v = 0; v < a.num_vertices(); ++v) {
    const SurfacePoint& p = r.a_to_b.image[static_cast<size_t>(v)];
    ASSERT_GE(p.face, 0);
    ASSERT_LT(p.face, a.num_faces());
    EXPECT_NEAR(p.bary.sum(), 1.0, 1e-12);
    EXPECT_GE(p.bary.minCoeff(), -1e-9);
  }
  EXPECT_LT(max_deviation(r.a_to_b, a.V), 1e-9);
}

TEST(SurfaceMap, AnOverlappingTargetIsCountedNotHidden) {
  // Fold B's embedding: move one interior vertex's UV across its neighbours. Vertices of A whose
  // image lies under the fold are then found at two places (or nowhere): the counts say so.
  const TriMesh m = make_bumpy_blob(3, 0.3, 3);
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(m, g);
  MappedSurface a = embed_for_map(m, g, marks, {});
  MappedSurface b = a;
  int moved = 0;
  for (int v = 0; v < m.num_vertices() && moved < 5; ++v) {
    if (a.embedding.cut.kind[v] != VertexKind::Free) continue;
    const int c = a.embedding.cut.reference_copy[v];
    // Reflect the vertex through one of its face's opposite sides.
    for (int f = 0; f < b.embedding.uv_faces.rows(); ++f) {
      int k = 0;
      while (k < 3 && b.embedding.uv_faces(f, k) != c) ++k;
      if (k == 3) continue;
      const Eigen::Vector2d x1 = b.embedding.uv.row(b.embedding.uv_faces(f, (k + 1) % 3));
      const Eigen::Vector2d x2 = b.embedding.uv.row(b.embedding.uv_faces(f, (k + 2) % 3));
      const Eigen::Vector2d x = b.embedding.uv.row(c);
      const Eigen::Vector2d mid = 0.5 * (x1 + x2);
      b.embedding.uv.row(c) = (2.0 * mid - x).transpose();
      ++moved;
      break;
    }
    v += 40;
  }
  ASSERT_GT(moved, 0);
  const MapDirection d = map_vertices(a, b, 1e-9);
  EXPECT_GT(d.multiply_located + d.not_located, 0);
}

TEST(SurfaceMap, BadInputIsRefused) {
  const TriMesh m = make_bumpy_blob(2, 0.3, 1);
  const WallpaperGroup& g = find_group("442");
  const std::vector<int> marks = suggest_marks(m, g);
  EXPECT_THROW(compute_surface_map(m, m, g, marks, {marks[0], marks[1]}), InputError);
  SurfaceMapOptions o;
  o.locate_tolerance = -1;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("locate_tolerance"), std::string::npos);
  EXPECT_THROW(compute_surface_map(m, m, g, marks, marks, o), InputError);
}
