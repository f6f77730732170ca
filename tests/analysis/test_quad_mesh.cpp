// Quad meshes from the integer iso-lines of 2222 / 442 embeddings of generated spheres: closed,
// manifold, the sphere's Euler characteristic, valence 4 away from the marks (where it shows the
// cone angle: 2 at an order-2 cone, 1 at an order-4 cone), no inverted quad.
#include <gtest/gtest.h>
#include "orbifold/analysis/quad_mesh.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/embeddings/auto_marks.h"

using namespace orb;

TEST(QuadMesh, ClosedManifoldSphereWithRegularValenceAwayFromTheCones) {
  for (const char* name : {"2222", "442"}) {
    const WallpaperGroup& g = find_group(name);
    for (const TriMesh& m : {make_icosphere(4, 0.05, 3), make_bumpy_blob(4, 0.3, 5)}) {
      const MappedSurface s = embed_for_map(m, g, suggest_marks(m, g), {});
      ASSERT_TRUE(s.embedding.usable()) << name;
      for (int n : {3, 6}) {
        QuadMeshOptions o;
        o.resolution = n;
        const QuadMeshResult q = extract_quads(s, g, o);
        EXPECT_TRUE(q.closed_manifold()) << name << " N=" << n << ": " << q.to_json().dump();
        EXPECT_EQ(q.euler_characteristic, 2) << name << " N=" << n;
        EXPECT_EQ(q.irregular_vertices, 0) << name << " N=" << n;
        EXPECT_EQ(q.inverted_quads, 0) << name << " N=" << n;
        // Cells per fundamental domain: the tile's area times N^2.
        EXPECT_EQ(static_cast<double>(q.quads.size()), s.embedding.tile.area() * n * n) << name;
        const std::vector<Role> marks = g.marks();
        ASSERT_EQ(q.mark_vertex.size(), marks.size());
        for (size_t k = 0; k < marks.size(); ++k) {
          ASSERT_GE(q.mark_vertex[k], 0) << name << " mark " << k;
          EXPECT_EQ(q.valence[static_cast<size_t>(q.mark_vertex[k])], 4 / marks[k].order) << name << " mark " << k;
        }
        // Every vertex lies on the mesh: its recorded surface point reproduces its position.
        for (int v = 0; v < q.V.rows(); v += 5)
          EXPECT_LT((s.position(q.vertex_point[static_cast<size_t>(v)]) - q.V.row(v).transpose()).norm(), 1e-9);
      }
    }
  }
}

TEST(QuadMesh, OtherGroupsAndOffGridTilesAreRefused) {
  const TriMesh m = make_icosphere(3);
  const WallpaperGroup& g333 = find_group("333");
  const MappedSurface s333 = embed_for_map(m, g333, suggest_marks(m, g333), {});
  EXPECT_THROW(extract_quads(s333, g333, {}), InputError);
  const WallpaperGroup& g = find_group("2222");
  EmbedOptions eo;
  eo.tile_shape << 1.0, 0.3, 0.0, 1.2;
  const MappedSurface skew = embed_for_map(m, g, suggest_marks(m, g), eo);
  EXPECT_THROW(extract_quads(skew, g, {}), InputError);
  QuadMeshOptions bad;
  bad.resolution = 0;
  EXPECT_THROW(extract_quads(embed_for_map(m, g, suggest_marks(m, g), {}), g, bad), InputError);
}

TEST(QuadMesh, AFoldInTheEmbeddingIsCounted) {
  // Reflect one free vertex of a 2222 embedding across the opposite side of one of its faces:
  // its faces fold over, grid points land in flipped faces, and their quads are counted.
  const TriMesh m = make_icosphere(3, 0.05, 2);
  const WallpaperGroup& g = find_group("2222");
  MappedSurface s = embed_for_map(m, g, suggest_marks(m, g), {});
  const OrbifoldCut& oc = s.embedding.cut;
  int v = 0;
  while (oc.kind[static_cast<size_t>(v)] != VertexKind::Free) ++v;
  const int c = oc.reference_copy[static_cast<size_t>(v)];
  const RowMat3i& F = s.embedding.uv_faces;
  for (int f = 0; f < F.rows(); ++f) {
    int k = 0;
    while (k < 3 && F(f, k) != c) ++k;
    if (k == 3) continue;
    const Eigen::Vector2d x1 = s.embedding.uv.row(F(f, (k + 1) % 3)), x2 = s.embedding.uv.row(F(f, (k + 2) % 3));
    s.embedding.uv.row(c) = (x1 + x2 - Eigen::Vector2d(s.embedding.uv.row(c))).transpose();
    break;
  }
  QuadMeshOptions o;
  o.resolution = 40;
  const QuadMeshResult q = extract_quads(s, g, o);
  EXPECT_GT(q.inverted_quads + q.unlocated, 0);
}
