// Landmark correspondence: the k-th mark goes to the k-th role of the group's mark list, on
// every group, whatever the order in which the cut boundary meets the marks.
#include <gtest/gtest.h>
#include <algorithm>
#include <numeric>
#include "orbifold/core/errors.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/embeddings/mark_placement.h"
#include "test_support.h"

using namespace orb;

namespace {

/// Every copy of every mark sits at a tile vertex of that mark's own role, at the role's point
/// of the group's tile (mapped by the shape map), to 1e-9; the result reports the same.
void expect_marks_on_their_roles(const WallpaperGroup& g, const std::vector<int>& marks, const EmbedResult& r,
                                 const std::string& what) {
  const auto roles = g.marks();
  ASSERT_EQ(roles.size(), marks.size());
  const Tile& t = g.tiles.at(r.cut.tile_index);
  const auto placed = mark_placements(r);
  ASSERT_EQ(placed.size(), marks.size()) << what;
  for (size_t k = 0; k < marks.size(); ++k) {
    EXPECT_EQ(r.cut.role_vertex.at(roles[k].name), marks[k]) << what;
    int copies = 0;
    for (int c = 0; c < r.cut.cut.num_vertices(); ++c) {
      if (r.cut.cut.orig[c] != marks[k]) continue;
      ++copies;
      const int j = r.cut.tile_vertex[c];
      ASSERT_GE(j, 0) << what << ": a copy of mark " << k << " is not at a tile vertex";
      EXPECT_EQ(t.vertices[j].role, roles[k].name) << what << ": mark " << k << " (vertex " << marks[k]
                                                   << ") sits at role " << t.vertices[j].role;
      const Eigen::Vector2d want = r.shape_map * t.vertices[j].pos;
      EXPECT_LT((Eigen::Vector2d(r.uv.row(c)) - want).norm(), 1e-9)
          << what << ": mark " << k << " (role " << roles[k].name << ") at (" << r.uv(c, 0) << ", " << r.uv(c, 1)
          << "), its tile point is (" << want.x() << ", " << want.y() << ")";
    }
    EXPECT_GE(copies, 1) << what;
    // What the result reports is where the mark went.
    const MarkPlacement& p = placed[k];
    EXPECT_EQ(p.at_role, roles[k].name) << what;
    EXPECT_LT(p.error, 1e-9) << what;
    EXPECT_EQ(p.vertex, marks[k]) << what;
    EXPECT_EQ(p.role, roles[k].name) << what;
    bool found = false;
    for (int c = 0; c < r.cut.cut.num_vertices(); ++c)
      if (r.cut.cut.orig[c] == marks[k]) found = found || (Eigen::Vector2d(r.uv.row(c)) - p.uv).norm() < 1e-12;
    EXPECT_TRUE(found) << what << ": reported uv of mark " << k << " is not one of its copies' uv";
  }
}

/// All orders of the mark list that permute marks only among roles of equal kind and order.
std::vector<std::vector<int>> equal_order_permutations(const WallpaperGroup& g, const std::vector<int>& marks) {
  const auto roles = g.marks();
  std::vector<int> idx(marks.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::vector<std::vector<int>> out;
  do {
    bool ok = true;
    for (size_t k = 0; k < idx.size(); ++k)
      ok = ok && roles[idx[k]].kind == roles[k].kind && roles[idx[k]].order == roles[k].order;
    if (!ok) continue;
    std::vector<int> p(marks.size());
    for (size_t k = 0; k < idx.size(); ++k) p[k] = marks[idx[k]];
    out.push_back(p);
  } while (std::next_permutation(idx.begin(), idx.end()));
  return out;
}

/// Is `perm` (positions of the listed marks along the boundary) a rotation or reflection of 0..n-1?
bool dihedral(const std::vector<int>& boundary_rank) {
  const int n = static_cast<int>(boundary_rank.size());
  for (int dir : {1, -1}) {
    bool ok = true;
    for (int k = 0; k < n && ok; ++k) ok = ((boundary_rank[(k + 1) % n] - boundary_rank[k]) * dir - 1) % n == 0;
    if (ok) return true;
  }
  return false;
}

class MarkRoles : public testing::TestWithParam<std::string> {};

// Every group, every order of its equal-order marks (reversed included): each mark lands on its
// own role's point. For corner-only disk groups, orders that are not the boundary's cyclic order
// (either direction) have no embedding and are refused.
TEST_P(MarkRoles, EveryMarkLandsOnItsRolesTilePoint) {
  const WallpaperGroup& g = find_group(GetParam());
  const TriMesh m = test::mesh_of(g.topology, 7);
  const auto base = suggest_marks(m, g);
  const auto roles = g.marks();
  bool all_corners = !roles.empty();
  for (const auto& r : roles) all_corners = all_corners && r.kind == RoleKind::Corner;
  int tried = 0, refused = 0;
  for (const auto& marks : equal_order_permutations(g, base)) {
    std::string what = g.conway + " marks";
    for (int v : marks) what += " " + std::to_string(v);
    bool must_work = true;
    if (all_corners && marks.size() > 3) {
      // Boundary rank of each listed mark, relative to the suggestion (which follows the boundary).
      std::vector<int> rank(marks.size());
      for (size_t k = 0; k < marks.size(); ++k)
        rank[k] = static_cast<int>(std::find(base.begin(), base.end(), marks[k]) - base.begin());
      must_work = dihedral(rank);
    }
    if (!must_work) {
      const std::string msg = test::message_of<InputError>([&] { embed(m, g, marks, EmbedOptions{}); });
      EXPECT_NE(msg.find("boundary order"), std::string::npos) << what << ": " << msg;
      ++refused;
      continue;
    }
    EmbedOptions o;
    o.weights = WeightType::MeanValue;
    const EmbedResult r = embed(m, g, marks, o);
    ASSERT_TRUE(r.usable()) << what << ": " << r.message;
    expect_marks_on_their_roles(g, marks, r, what);
    test::expect_orbifold_invariants(m, g, r, o.weights);
    ++tried;
  }
  EXPECT_GE(tried, 1);
  if (g.conway == "*2222") EXPECT_EQ(refused, 16);  // 24 orders, 8 of them dihedral
}

// The reproductions (skipped without ../shared/meshes): mesh2 is the authors' planar disk.
TEST(MarkRoles, TheReportedPermutationsOnRealDisks) {
  if (!test::have_shared_meshes()) GTEST_SKIP() << "no shared meshes";
  struct Case { const char* mesh; const char* group; std::vector<int> marks; double shape; };
  for (const Case& c : {Case{"mesh2_planar.off", "*442", {444, 1503, 27}, 1.0},
                        Case{"hemisphere.obj", "*333", {15, 59, 47}, 1.0},
                        Case{"mesh2_planar.off", "*2222", {27, 132, 0, 113}, 2.0}}) {
    SCOPED_TRACE(std::string(c.mesh) + " " + c.group);
    const TriMesh m = read_mesh(test::shared_dir() + "/meshes/" + c.mesh);
    const WallpaperGroup& g = find_group(c.group);
    EmbedOptions o;
    if (c.shape != 1.0) o.tile_shape = Eigen::Vector2d(1.0, c.shape).asDiagonal();
    const EmbedResult r = embed(m, g, c.marks, o);
    ASSERT_TRUE(r.usable()) << r.message;
    expect_marks_on_their_roles(g, c.marks, r, c.group);
    if (std::string(c.group) == "*2222") EXPECT_LT(r.distortion_mean, 1.1);  // 3.06 with C1..C4 permuted
  }
}

std::vector<std::string> all_group_names() {
  std::vector<std::string> v;
  for (const auto& g : builtin_groups()) v.push_back(g.conway);
  return v;
}
std::string group_case_name(const testing::TestParamInfo<std::string>& i) {
  std::string n = i.param;
  for (auto& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = c == '*' ? 's' : 'x';
  return n.empty() ? "none" : n;
}
INSTANTIATE_TEST_SUITE_P(AllGroups, MarkRoles, testing::ValuesIn(all_group_names()), group_case_name);

}  // namespace
