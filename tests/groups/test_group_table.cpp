// The built-in table, the enum name tables, find_group, Isometry.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <set>

#include "groups/group_test_util.h"
#include "orbifold/core/errors.h"
#include "orbifold/groups/group.h"

namespace orb {
namespace {

using test::iso;
const double S3 = std::sqrt(3.0);
const double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------ Isometry

TEST(Isometry, RotationUsesExactConstants) {
  const Isometry r120 = Isometry::rotation(2 * kPi / 3, Eigen::Vector2d::Zero());
  EXPECT_EQ(r120.A(0, 0), -0.5);
  EXPECT_EQ(r120.A(0, 1), -S3 / 2);
  EXPECT_EQ(r120.A(1, 0), S3 / 2);
  EXPECT_EQ(r120.A(1, 1), -0.5);
  const Isometry r90 = Isometry::rotation(kPi / 2, Eigen::Vector2d(1, 1));
  EXPECT_EQ(r90.A(0, 0), 0.0);
  EXPECT_EQ(r90.A(1, 0), 1.0);
  EXPECT_LT((r90(Eigen::Vector2d(1, 1)) - Eigen::Vector2d(1, 1)).norm(), 1e-15);  // fixes the centre
  EXPECT_LT((r90(Eigen::Vector2d(2, 1)) - Eigen::Vector2d(1, 2)).norm(), 1e-15);  // CCW
  // a generic angle is not snapped
  const Isometry r = Isometry::rotation(0.3, Eigen::Vector2d::Zero());
  EXPECT_EQ(r.A(0, 0), std::cos(0.3));
}

TEST(Isometry, ReflectionAndGlide) {
  const Eigen::Vector2d p(1, 0), d(-1, 1);
  const Isometry s = Isometry::reflection(p, d);
  EXPECT_NEAR(s.det(), -1.0, 1e-15);
  EXPECT_LT((s(p) - p).norm(), 1e-15);
  EXPECT_LT((s(p + 3 * d) - (p + 3 * d)).norm(), 1e-14);
  EXPECT_LT((s(Eigen::Vector2d(0, 0)) - Eigen::Vector2d(1, 1)).norm(), 1e-15);  // x+y=1 mirror
  EXPECT_LT(s.distance(iso(0, -1, -1, 0, 1, 1)), 1e-15);                           // *442 side 1
  EXPECT_LT((s * s).distance(Isometry::identity()), 1e-15);
  const Isometry g = Isometry::glide(Eigen::Vector2d(0.5, 0), Eigen::Vector2d(0, 2), 0.5);
  EXPECT_LT(g.distance(iso(-1, 0, 0, 1, 1, 0.5)), 1e-15);  // xx-A side 0
  const Isometry gg = g * g;
  EXPECT_LT(gg.distance(Isometry::translation(Eigen::Vector2d(0, 1))), 1e-15);
}

TEST(Isometry, CompositionInverseDistance) {
  const Isometry a = iso(0, -1, 1, 0, 2, 3), b = iso(1, 0, 0, -1, -1, 4);
  const Eigen::Vector2d x(0.3, -1.7);
  EXPECT_LT(((a * b)(x) - a(b(x))).norm(), 1e-15);
  EXPECT_LT((a * a.inverse()).distance(Isometry::identity()), 1e-15);
  EXPECT_LT((b.inverse() * b).distance(Isometry::identity()), 1e-15);
  EXPECT_DOUBLE_EQ(a.distance(b), 3.0);  // entries of A differ by 1, t by (3,-1)
}

// ------------------------------------------------------------------ enum name tables

template <class E>
void check_names(const std::vector<E>& all, E (*from)(const std::string&), size_t expected_count) {
  ASSERT_EQ(all.size(), expected_count);
  std::set<std::string> seen;
  for (E e : all) {
    const std::string s = to_string(e);
    EXPECT_FALSE(s.empty());
    EXPECT_TRUE(seen.insert(s).second) << "duplicate name " << s;
    EXPECT_EQ(from(s), e) << s;
  }
  EXPECT_THROW(from("no such value"), InputError);
  EXPECT_THROW(from(""), InputError);
}

TEST(NameTables, RoleKind) {
  check_names<RoleKind>(all_role_kinds(), role_kind_from_string, 4);
  EXPECT_STREQ(to_string(RoleKind::Cone), "cone");
  EXPECT_STREQ(to_string(RoleKind::BoundaryPoint), "boundary_point");
}

TEST(NameTables, SideKind) {
  check_names<SideKind>(all_side_kinds(), side_kind_from_string, 2);
  EXPECT_STREQ(to_string(SideKind::Mirror), "mirror");
}

TEST(NameTables, ShapeFix) {
  check_names<ShapeFix>(all_shape_fixes(), shape_fix_from_string, 3);
  EXPECT_STREQ(to_string(ShapeFix::Diagonal), "diagonal");
}

TEST(NameTables, FromStringErrorListsValidNames) {
  try {
    role_kind_from_string("apex");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'apex'"), std::string::npos);
    for (RoleKind k : all_role_kinds()) EXPECT_NE(m.find(to_string(k)), std::string::npos) << m;
  }
}

TEST(NameTables, SurfaceTypeNamesAreDistinct) {  // the group JSON reads topology by these names
  std::set<std::string> seen;
  for (SurfaceType t : all_surface_types()) EXPECT_TRUE(seen.insert(to_string(t)).second);
  EXPECT_EQ(seen.size(), all_surface_types().size());
}

// ------------------------------------------------------------------ the table

struct Expect {
  const char *iuc, *conway;
  int paper;
  SurfaceType topo;
  const char* marks;
  int moduli;
  ShapeFix fix;
  int pg;
  std::vector<std::string> cut;
  int loops;
  size_t tiles;
};

const std::vector<Expect>& expected() {
  static const std::vector<Expect> e = {
      {"p1", "o", 0, SurfaceType::Torus, "none", 2, ShapeFix::Affine, 1, {}, 2, 1},
      {"p2", "2222", 4, SurfaceType::Sphere, "cones 2,2,2,2", 2, ShapeFix::Affine, 2, {"P1", "P2", "P3", "P4"}, 0, 1},
      {"p3", "333", 2, SurfaceType::Sphere, "cones 3,3,3", 0, ShapeFix::None, 3, {"c1", "c3", "c2"}, 0, 1},
      {"p4", "442", 1, SurfaceType::Sphere, "cones 4,4,2", 0, ShapeFix::None, 4, {"c1", "c3", "c2"}, 0, 1},
      {"p6", "632", 3, SurfaceType::Sphere, "cones 6,3,2", 0, ShapeFix::None, 6, {"c6", "c3", "c2"}, 0, 1},
      {"pm", "**", 0, SurfaceType::Annulus, "none", 1, ShapeFix::Diagonal, 2, {"p", "q"}, 0, 1},
      {"pg", "xx", 0, SurfaceType::KleinBottle, "none", 1, ShapeFix::Diagonal, 2, {}, 2, 2},
      {"cm", "*x", 0, SurfaceType::MobiusBand, "none", 1, ShapeFix::Diagonal, 2, {"p", "q"}, 0, 1},
      {"pmm", "*2222", 0, SurfaceType::Disk, "corners 2,2,2,2", 1, ShapeFix::Diagonal, 4, {}, 0, 1},
      {"pmg", "22*", 0, SurfaceType::Disk, "cones 2,2", 1, ShapeFix::Diagonal, 4, {"P", "c1", "c2"}, 0, 1},
      {"pgg", "22x", 0, SurfaceType::ProjectivePlane, "cones 2,2", 1, ShapeFix::Diagonal, 4, {"c1", "c2"}, 1, 2},
      {"cmm", "2*22", 0, SurfaceType::Disk, "cone 2, corners 2,2", 1, ShapeFix::Diagonal, 4, {"c", "C1"}, 0, 1},
      {"p4m", "*442", 0, SurfaceType::Disk, "corners 4,4,2", 0, ShapeFix::None, 8, {}, 0, 1},
      {"p4g", "4*2", 0, SurfaceType::Disk, "cone 4, corner 2", 0, ShapeFix::None, 8, {"c", "C"}, 0, 1},
      {"p3m1", "*333", 0, SurfaceType::Disk, "corners 3,3,3", 0, ShapeFix::None, 6, {}, 0, 1},
      {"p31m", "3*3", 0, SurfaceType::Disk, "cone 3, corner 3", 0, ShapeFix::None, 6, {"c", "C"}, 0, 1},
      {"p6m", "*632", 0, SurfaceType::Disk, "corners 6,3,2", 0, ShapeFix::None, 12, {}, 0, 1},
  };
  return e;
}

TEST(Table, SeventeenGroupsWithTheReferenceMetadata) {
  const auto& G = builtin_groups();
  ASSERT_EQ(G.size(), 17u);
  for (size_t i = 0; i < G.size(); ++i) {
    const Expect& e = expected()[i];
    SCOPED_TRACE(e.iuc);
    EXPECT_EQ(G[i].iuc, e.iuc);
    EXPECT_EQ(G[i].conway, e.conway);
    EXPECT_EQ(G[i].paper_type, e.paper);
    EXPECT_EQ(G[i].topology, e.topo);
    EXPECT_EQ(G[i].marks_string(), e.marks);
    EXPECT_EQ(G[i].moduli, e.moduli);
    EXPECT_EQ(G[i].shape_fix, e.fix);
    EXPECT_EQ(G[i].point_group_order, e.pg);
    EXPECT_EQ(G[i].cut.path, e.cut);
    EXPECT_EQ(G[i].cut.loops, e.loops);
    EXPECT_EQ(G[i].tiles.size(), e.tiles);
    EXPECT_FALSE(G[i].description.empty());
    // every side of every tile: mirror sides carry a reflection, pairs are listed on both sides
    for (const Tile& t : G[i].tiles) {
      ASSERT_EQ(t.sides.size(), t.vertices.size());
      EXPECT_EQ(t.lattice.size(), 2u);
      for (size_t s = 0; s < t.sides.size(); ++s) {
        const TileSide& side = t.sides[s];
        if (side.kind == SideKind::Mirror) {
          EXPECT_EQ(side.twin, -1);
          EXPECT_NEAR(side.g.det(), -1.0, 1e-15);
        } else {
          ASSERT_GE(side.twin, 0);
          EXPECT_EQ(t.sides[side.twin].twin, static_cast<int>(s));
        }
      }
    }
  }
}

TEST(Table, MarksFollowTheConwaySymbol) {
  auto orders = [](const char* name) {
    std::vector<std::pair<std::string, int>> v;
    for (const Role& r : find_group(name).marks()) v.push_back({r.name, r.order});
    return v;
  };
  using V = std::vector<std::pair<std::string, int>>;
  EXPECT_EQ(orders("442"), (V{{"c1", 4}, {"c2", 4}, {"c3", 2}}));
  EXPECT_EQ(orders("333"), (V{{"c1", 3}, {"c2", 3}, {"c3", 3}}));
  EXPECT_EQ(orders("632"), (V{{"c6", 6}, {"c3", 3}, {"c2", 2}}));
  EXPECT_EQ(orders("2222"), (V{{"P1", 2}, {"P2", 2}, {"P3", 2}, {"P4", 2}}));
  EXPECT_EQ(orders("*2222"), (V{{"C1", 2}, {"C2", 2}, {"C3", 2}, {"C4", 2}}));
  EXPECT_EQ(orders("22*"), (V{{"c1", 2}, {"c2", 2}}));
  EXPECT_EQ(orders("22x"), (V{{"c1", 2}, {"c2", 2}}));
  EXPECT_EQ(orders("2*22"), (V{{"c", 2}, {"C1", 2}, {"C2", 2}}));
  EXPECT_EQ(orders("*442"), (V{{"C4a", 4}, {"C4b", 4}, {"C2", 2}}));
  EXPECT_EQ(orders("4*2"), (V{{"c", 4}, {"C", 2}}));
  EXPECT_EQ(orders("*333"), (V{{"C1", 3}, {"C2", 3}, {"C3", 3}}));
  EXPECT_EQ(orders("3*3"), (V{{"c", 3}, {"C", 3}}));
  EXPECT_EQ(orders("*632"), (V{{"C6", 6}, {"C3", 3}, {"C2", 2}}));
  EXPECT_TRUE(find_group("o").marks().empty());
  EXPECT_EQ(find_group("2*22").role("c").kind, RoleKind::Cone);
  EXPECT_EQ(find_group("2*22").role("C1").kind, RoleKind::Corner);
}

TEST(Table, NonMarkRoles) {
  EXPECT_EQ(find_group("o").role("b").kind, RoleKind::Base);
  EXPECT_EQ(find_group("xx").role("b").kind, RoleKind::Base);
  const auto& pm = find_group("pm");
  EXPECT_EQ(pm.role("p").kind, RoleKind::BoundaryPoint);
  EXPECT_EQ(pm.role("p").boundary_loop, 0);
  EXPECT_EQ(pm.role("q").boundary_loop, 1);
  EXPECT_EQ(find_group("*x").role("p").boundary_loop, -1);
  EXPECT_EQ(find_group("*x").role("q").kind, RoleKind::BoundaryPoint);
  EXPECT_EQ(find_group("22*").role("P").kind, RoleKind::BoundaryPoint);
  EXPECT_EQ(find_group("22*").role("P").mark_index, -1);
  EXPECT_THROW(find_group("442").role("zz"), InputError);
  EXPECT_EQ(find_group("xx").tile("xx-B").vertices.size(), 4u);
  EXPECT_EQ(find_group("22x").tile("22x-B").vertices[1].role, "c2");
  EXPECT_THROW(find_group("xx").tile("xx-C"), InputError);
}

TEST(Table, ExactValues) {
  // spot checks against the reference tables (exact doubles, sqrt(3) computed)
  const Tile& t333 = find_group("333").tiles[0];
  EXPECT_EQ(t333.vertices[1].pos, Eigen::Vector2d(0.5, -S3 / 2));
  EXPECT_EQ(t333.sides[1].g.t, Eigen::Vector2d(1.5, S3 / 2));
  EXPECT_EQ(t333.sides[0].g.A, Isometry::rotation(2 * kPi / 3, Eigen::Vector2d::Zero()).A);
  const Tile& t632 = find_group("p6").tiles[0];
  EXPECT_EQ(t632.vertices[2].pos, Eigen::Vector2d(0.75, S3 / 4));
  EXPECT_EQ(t632.sides[0].g.A, Isometry::rotation(kPi / 3, Eigen::Vector2d::Zero()).A);
  const Tile& t632m = find_group("p6m").tiles[0];
  EXPECT_EQ(t632m.vertices[2].pos, Eigen::Vector2d(1, S3 / 3));
  EXPECT_EQ(find_group("p31m").tiles[0].vertices[2].pos, Eigen::Vector2d(0.5, S3 / 6));
  const Tile& t22x = find_group("pgg").tiles[0];
  EXPECT_EQ(t22x.sides[2].g.A, (Eigen::Matrix2d() << 1, 0, 0, -1).finished());
  EXPECT_EQ(t22x.sides[2].g.t, Eigen::Vector2d(-1, 1));
  // pins: exactly the translations that commute with the group, i.e. the dimension of the subspace
  // fixed by every linear part of the side maps (o: 2; pm, pg, cm: 1; every other group: 0).
  for (const WallpaperGroup& g : builtin_groups())
    for (const Tile& t : g.tiles) {
      size_t dirs = 0;
      for (const Pin& p : t.pins) dirs += p.directions.size();
      Eigen::MatrixXd stack(2 * t.sides.size(), 2);
      for (size_t s = 0; s < t.sides.size(); ++s) stack.block(2 * s, 0, 2, 2) = t.sides[s].g.A - Eigen::Matrix2d::Identity();
      const Eigen::Index fixed_dim = 2 - Eigen::FullPivLU<Eigen::MatrixXd>(stack).setThreshold(1e-9).rank();
      EXPECT_EQ(dirs, static_cast<size_t>(fixed_dim)) << t.name;
    }
}

// The fixed-subspace count above reproduces the reference values (o: 2; pm, pg, cm: 1).
TEST(Table, PinnedTranslationsOfTheReferenceGroups) {
  auto dirs = [](const char* name) {
    size_t n = 0;
    for (const Pin& p : find_group(name).tiles[0].pins) n += p.directions.size();
    return n;
  };
  EXPECT_EQ(dirs("o"), 2u);
  EXPECT_EQ(dirs("**"), 1u);
  EXPECT_EQ(dirs("xx"), 1u);
  EXPECT_EQ(dirs("*x"), 1u);
  EXPECT_EQ(dirs("442"), 0u);
  EXPECT_EQ(dirs("*2222"), 0u);
}

TEST(Table, AreaAndMirrored) {
  EXPECT_DOUBLE_EQ(find_group("442").tiles[0].area(), 1.0);
  EXPECT_DOUBLE_EQ(find_group("*632").tiles[0].area(), S3 / 6);
  EXPECT_DOUBLE_EQ(find_group("2222").tiles[0].area(), 2.0);
  const Tile& t = find_group("*632").tiles[0];
  const Tile m = t.mirrored();
  EXPECT_EQ(m.name, "*632-mirrored");
  EXPECT_DOUBLE_EQ(m.area(), t.area());  // still CCW
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[0].role, "C6");
  EXPECT_EQ(m.vertices[1].role, "C3");  // order reversed: C6, C3, C2
  EXPECT_EQ(m.vertices[2].role, "C2");
  EXPECT_EQ(m.vertices[1].pos, Eigen::Vector2d(1, -S3 / 3));
  // new side 0 (C6 -> C3) is old side 2 reversed; its reflection is conjugated by diag(1,-1)
  EXPECT_LT((m.sides[0].g(m.vertices[1].pos) - m.vertices[1].pos).norm(), 1e-15);
  const Tile m2 = m.mirrored();
  for (size_t i = 0; i < t.vertices.size(); ++i) EXPECT_EQ(m2.vertices[i].pos, t.vertices[i].pos);
  const Tile& p2 = find_group("2222").tiles[0];
  const Tile pm = p2.mirrored();
  for (size_t s = 0; s < pm.sides.size(); ++s) EXPECT_EQ(pm.sides[pm.sides[s].twin].twin, static_cast<int>(s));
  // new side k is old side 5-k: old pairs 0-5, 1-4, 2-3 become 5-0, 4-1, 3-2
  EXPECT_EQ(pm.sides[0].twin, 5);
  EXPECT_EQ(pm.sides[1].twin, 4);
  EXPECT_EQ(pm.sides[2].twin, 3);
}

// ------------------------------------------------------------------ find_group

TEST(FindGroup, AllNames) {
  for (const WallpaperGroup& g : builtin_groups()) {
    EXPECT_EQ(&find_group(g.conway), &g);
    EXPECT_EQ(&find_group(g.iuc), &g);
    std::string upper = g.iuc;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(&find_group(upper), &g) << upper;
  }
  EXPECT_EQ(find_group("type1").conway, "442");
  EXPECT_EQ(find_group("type2").conway, "333");
  EXPECT_EQ(find_group("type3").conway, "632");
  EXPECT_EQ(find_group("type4").conway, "2222");
  EXPECT_EQ(find_group("i").conway, "442");
  EXPECT_EQ(find_group("ii").conway, "333");
  EXPECT_EQ(find_group("iii").conway, "632");
  EXPECT_EQ(find_group("iv").conway, "2222");
  EXPECT_EQ(find_group("TYPE4").conway, "2222");
  EXPECT_EQ(find_group("P31M").conway, "3*3");
  EXPECT_EQ(find_group("p3m1").conway, "*333");
}

TEST(FindGroup, UnknownNameListsValidNames) {
  for (const char* bad : {"p7", "", "type5", "v", "*443"}) {
    try {
      find_group(bad);
      FAIL() << bad;
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(std::string("'") + bad + "'"), std::string::npos) << m;
      for (const WallpaperGroup& g : builtin_groups()) {
        EXPECT_NE(m.find(g.iuc), std::string::npos) << m;
        EXPECT_NE(m.find(g.conway), std::string::npos) << m;
      }
      EXPECT_NE(m.find("type1"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace orb
