// suggest_marks (pruned distance updates, no tree after the last cone) chooses exactly the marks
// of the plain definition: farthest-point sampling with a full shortest-path tree per step.
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <random>
#include <string>
#include <vector>
#include "mesh_fixtures.h"
#include "orbifold/core/cut.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/report.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/groups/group.h"
#include "test_data.h"

namespace {
using namespace orb;

/// The cones by the definition (corners are taken from suggest_marks: their walk is unchanged).
/// Full Dijkstra from the corners (or vertex 0), then for each cone the interior vertex
/// maximizing min(distance to the chosen, 2 x distance to the boundary), and a full tree from it.
std::vector<int> reference_cones(const TriMesh& m, const WallpaperGroup& g, std::vector<int> out) {
  EdgeTopology t(m);
  std::vector<char> onb(m.num_vertices(), 0);
  std::vector<int> bverts;
  for (int e = 0; e < t.num_edges(); ++e)
    if (t.is_boundary(e))
      for (int v : t.edge_v[e]) onb[v] = 1;
  for (int v = 0; v < m.num_vertices(); ++v)
    if (onb[v]) bverts.push_back(v);
  const auto marks = g.marks();
  std::vector<int> chosen;
  for (size_t i = 0; i < marks.size(); ++i)
    if (marks[i].kind != RoleKind::Cone) chosen.push_back(out[i]);
  const std::vector<double> db =
      bverts.empty() ? std::vector<double>(m.num_vertices(), 1e300) : shortest_path_tree(m, t, bverts).dist;
  std::vector<double> dmin = shortest_path_tree(m, t, chosen.empty() ? std::vector<int>{0} : chosen).dist;
  for (size_t i = 0; i < marks.size(); ++i) {
    if (marks[i].kind != RoleKind::Cone) continue;
    int best = -1;
    double bestv = -1;
    for (int v = 0; v < m.num_vertices(); ++v) {
      if (onb[v]) continue;
      const double s = std::min(dmin[v], bverts.empty() ? 1e300 : 2.0 * db[v]);
      if (s > bestv && std::isfinite(s)) {
        bestv = s;
        best = v;
      }
    }
    out[i] = best;
    const auto d = shortest_path_tree(m, t, {best}).dist;
    for (int v = 0; v < m.num_vertices(); ++v) dmin[v] = std::min(dmin[v], d[v]);
  }
  return out;
}

int cone_count(const WallpaperGroup& g) {
  int n = 0;
  for (const auto& r : g.marks()) n += r.kind == RoleKind::Cone;
  return n;
}

void expect_reference(const TriMesh& m, const WallpaperGroup& g, const std::string& what) {
  const std::vector<int> got = suggest_marks(m, g);
  ASSERT_EQ(got.size(), g.marks().size()) << what;
  EXPECT_EQ(got, reference_cones(m, g, got)) << what << " on " << g.conway;
  // The cones are distinct interior vertices.
  std::vector<int> s = got;
  std::sort(s.begin(), s.end());
  EXPECT_EQ(std::adjacent_find(s.begin(), s.end()), s.end()) << what;
}

TEST(AutoMarks, SameConesAsFullTreesOnGeneratedMeshes) {
  int checked = 0;
  for (const WallpaperGroup& g : builtin_groups()) {
    if (cone_count(g) == 0) continue;
    for (std::uint64_t seed : {1u, 2u, 3u}) {
      const TriMesh m = test::mesh_of(g.topology, seed);
      expect_reference(m, g, "mesh_of seed " + std::to_string(seed));
      ++checked;
    }
  }
  EXPECT_GE(checked, 3 * 8) << "groups with cones";
  // Noisy icospheres: many near-ties between far vertices.
  for (int sub : {3, 4})
    for (double noise : {0.0, 0.3})
      for (const char* name : {"442", "333", "632", "2222"})
        expect_reference(make_icosphere(sub, noise, 7), find_group(name),
                         "icosphere " + std::to_string(sub) + " noise " + std::to_string(noise));
}

TEST(AutoMarks, SameConesWhenVertexIdsAreUnrelatedToTheFaces) {
  // suggest_marks works in a renumbering by the faces; a tie between far vertices must still go
  // to the lowest mesh id. Noise-free icospheres have exact ties; shuffled ids move them around.
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const TriMesh m = make_icosphere(3, seed == 3 ? 0.2 : 0.0, 5);
    std::vector<int> perm(m.num_vertices());
    for (int v = 0; v < m.num_vertices(); ++v) perm[v] = v;
    std::mt19937_64 rng(seed);
    std::shuffle(perm.begin(), perm.end(), rng);
    TriMesh p = m;
    for (int v = 0; v < m.num_vertices(); ++v) p.V.row(perm[v]) = m.V.row(v);
    for (int f = 0; f < m.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) p.F(f, k) = perm[m.F(f, k)];
    for (const char* name : {"442", "333", "632", "2222", "22x"})
      expect_reference(p, find_group(name), "shuffled icosphere seed " + std::to_string(seed));
  }
  // A disk with shuffled ids: corners first, then the cones away from them and the boundary.
  const TriMesh d = test::mesh_of(find_group("*442").topology, 4);
  std::vector<int> perm(d.num_vertices());
  for (int v = 0; v < d.num_vertices(); ++v) perm[v] = d.num_vertices() - 1 - v;
  TriMesh p = d;
  for (int v = 0; v < d.num_vertices(); ++v) p.V.row(perm[v]) = d.V.row(v);
  for (int f = 0; f < d.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) p.F(f, k) = perm[d.F(f, k)];
  for (const WallpaperGroup& g : builtin_groups())
    if (cone_count(g) > 0 && g.topology == find_group("*442").topology) expect_reference(p, g, "reversed disk");
}

TEST(AutoMarks, TooFewVerticesIsAMeshError) {
  EXPECT_THROW(suggest_marks(TriMesh(), find_group("442")), MeshError);  // no vertex 0 to start from
  TriMesh one;
  one.V = RowMat3d::Zero(3, 3);
  one.V(1, 0) = one.V(2, 1) = 1.0;
  one.F.resize(1, 3);
  one.F << 0, 1, 2;
  EXPECT_THROW(suggest_marks(one, find_group("442")), MeshError);  // all three on the boundary
}

TEST(AutoMarks, SameConesAsFullTreesOnSharedMeshes) {
  if (!test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  int checked = 0;
  for (const char* file : {"spot.obj", "bunny.obj", "fish.obj", "alligator.obj", "face.obj"}) {
    const std::string path = test::shared_dir() + "/meshes/" + file;
    if (!std::filesystem::exists(path)) continue;
    const TriMesh m = read_mesh(path);
    const MeshReport rep = make_report(m);
    for (const WallpaperGroup& g : builtin_groups()) {
      if (cone_count(g) == 0 || !rep.clean() || g.topology != rep.surface) continue;
      expect_reference(m, g, file);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
