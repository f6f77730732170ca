#pragma once
// Helpers shared by the groups tests.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "orbifold/groups/group.h"
#include "orbifold/groups/verify.h"

namespace orb::test {

/// Sets side i -> j to g and side j -> i to g^-1.
inline void set_pair(Tile& t, int i, int j, const Isometry& g) {
  t.sides[i] = {SideKind::Paired, j, g};
  t.sides[j] = {SideKind::Paired, i, g.inverse()};
}

inline Isometry iso(double a, double b, double c, double d, double e, double f) {
  Isometry g;
  g.A << a, b, c, d;
  g.t << e, f;
  return g;
}

inline std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += x + "\n";
  return s;
}

/// True if some failure contains `needle`.
inline bool has_failure(const GroupCheck& c, const std::string& needle) {
  for (const auto& f : c.failures)
    if (f.find(needle) != std::string::npos) return true;
  return false;
}

/// Exact field-by-field comparison (numbers with ==, so -0 == 0).
inline void expect_same_group(const WallpaperGroup& a, const WallpaperGroup& b) {
  EXPECT_EQ(a.iuc, b.iuc);
  EXPECT_EQ(a.conway, b.conway);
  EXPECT_EQ(a.paper_type, b.paper_type);
  EXPECT_EQ(a.description, b.description);
  EXPECT_EQ(a.topology, b.topology);
  ASSERT_EQ(a.roles.size(), b.roles.size());
  for (size_t i = 0; i < a.roles.size(); ++i) {
    EXPECT_EQ(a.roles[i].name, b.roles[i].name);
    EXPECT_EQ(a.roles[i].kind, b.roles[i].kind);
    EXPECT_EQ(a.roles[i].order, b.roles[i].order);
    EXPECT_EQ(a.roles[i].mark_index, b.roles[i].mark_index);
    EXPECT_EQ(a.roles[i].boundary_loop, b.roles[i].boundary_loop);
  }
  ASSERT_EQ(a.tiles.size(), b.tiles.size());
  for (size_t k = 0; k < a.tiles.size(); ++k) {
    const Tile &s = a.tiles[k], &t = b.tiles[k];
    EXPECT_EQ(s.name, t.name);
    ASSERT_EQ(s.vertices.size(), t.vertices.size());
    for (size_t i = 0; i < s.vertices.size(); ++i) {
      EXPECT_EQ(s.vertices[i].role, t.vertices[i].role);
      EXPECT_TRUE(s.vertices[i].pos == t.vertices[i].pos) << s.name << " vertex " << i;
    }
    ASSERT_EQ(s.sides.size(), t.sides.size());
    for (size_t i = 0; i < s.sides.size(); ++i) {
      EXPECT_EQ(s.sides[i].kind, t.sides[i].kind);
      EXPECT_EQ(s.sides[i].twin, t.sides[i].twin);
      EXPECT_TRUE(s.sides[i].g.A == t.sides[i].g.A) << s.name << " side " << i;
      EXPECT_TRUE(s.sides[i].g.t == t.sides[i].g.t) << s.name << " side " << i;
    }
    ASSERT_EQ(s.pins.size(), t.pins.size());
    for (size_t i = 0; i < s.pins.size(); ++i) {
      EXPECT_EQ(s.pins[i].role, t.pins[i].role);
      ASSERT_EQ(s.pins[i].directions.size(), t.pins[i].directions.size());
      for (size_t d = 0; d < s.pins[i].directions.size(); ++d)
        EXPECT_TRUE(s.pins[i].directions[d] == t.pins[i].directions[d]);
    }
    ASSERT_EQ(s.lattice.size(), t.lattice.size());
    for (size_t i = 0; i < s.lattice.size(); ++i) EXPECT_TRUE(s.lattice[i] == t.lattice[i]);
  }
  EXPECT_EQ(a.cut.path, b.cut.path);
  EXPECT_EQ(a.cut.loops, b.cut.loops);
  EXPECT_EQ(a.moduli, b.moduli);
  EXPECT_EQ(a.shape_fix, b.shape_fix);
  EXPECT_EQ(a.point_group_order, b.point_group_order);
}

}  // namespace orb::test
