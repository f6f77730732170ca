// The run-time group registry (registry.h): verified on entry, found by its IUC name, listed after
// the built-in table, names never shadow a built-in group, removable.
#include <gtest/gtest.h>
#include "orbifold/core/errors.h"
#include "orbifold/groups/registry.h"
#include "group_fixtures.h"
#include "test_helpers.h"

using namespace orb;
using orb::test::message_of;

namespace {

TEST(GroupRegistry, RegisterFindListUnregister) {
  const size_t before = all_groups().size();
  EXPECT_EQ(before, builtin_groups().size() + registered_groups().size());
  const WallpaperGroup h = test::relabelled_copy(find_group("632"), "p6-test", "Q", Eigen::Vector2d(0.25, 3));
  const WallpaperGroup& r = register_group(h);
  EXPECT_EQ(&find_group("p6-test"), &r);
  EXPECT_EQ(&find_group("P6-TEST"), &r);  // names are case-insensitive, as for the built-in groups
  EXPECT_EQ(find_group("632").iuc, "p6");  // the built-in group keeps its symbol
  ASSERT_EQ(all_groups().size(), before + 1);
  EXPECT_EQ(all_groups().back(), &r);
  EXPECT_EQ(r.marks().front().name, "Qc6");
  EXPECT_EQ(r.tiles[0].vertices[0].pos, find_group("632").tiles[0].vertices[0].pos + Eigen::Vector2d(0.25, 3));
  // The unknown-name message lists the registered groups too.
  const std::string msg = message_of<InputError>([] { find_group("p7"); });
  EXPECT_NE(msg.find("p6-test (registered)"), std::string::npos) << msg;
  EXPECT_TRUE(unregister_group("p6-test"));
  EXPECT_FALSE(unregister_group("p6-test"));
  EXPECT_EQ(all_groups().size(), before);
  EXPECT_THROW(find_group("p6-test"), InputError);
}

TEST(GroupRegistry, RefusesTakenNamesAndInvalidGroups) {
  for (const char* taken : {"p4", "P4", "442", "type1", "iv"}) {
    const WallpaperGroup h = test::relabelled_copy(find_group("333"), taken, "Z", Eigen::Vector2d(1, 0));
    const std::string msg = message_of<ConfigError>([&] { register_group(h); });
    EXPECT_NE(msg.find("already names a group"), std::string::npos) << taken << ": " << msg;
  }
  WallpaperGroup twice = test::relabelled_copy(find_group("333"), "p3-twice", "Z", Eigen::Vector2d(1, 0));
  register_group(twice);
  EXPECT_NE(message_of<ConfigError>([&] { register_group(twice); }).find("already names a group"), std::string::npos);
  EXPECT_TRUE(unregister_group("p3-twice"));
  // A broken side map fails verification: ConfigError naming the group, nothing registered.
  WallpaperGroup bad = test::relabelled_copy(find_group("333"), "p3-bad", "Z", Eigen::Vector2d(0, 0));
  bad.tiles[0].sides[0].g.t += Eigen::Vector2d(0.1, 0);
  const size_t n = registered_groups().size();
  EXPECT_NE(message_of<ConfigError>([&] { register_group(bad); }).find("p3-bad"), std::string::npos);
  EXPECT_EQ(registered_groups().size(), n);
  EXPECT_FALSE(unregister_group("p4"));  // built-in groups cannot be removed
  EXPECT_NO_THROW(find_group("p4"));
}

}  // namespace

#include "orbifold/groups/mark_label.h"

namespace {

// Every mark of every group is labelled by one rule: its list position, role name, kind, order.
TEST(MarkLabel, OneRuleForEveryGroup) {
  for (const WallpaperGroup& g : builtin_groups()) {
    const auto marks = g.marks();
    for (size_t k = 0; k < marks.size(); ++k) {
      const std::string want = std::to_string(k + 1) + " " + marks[k].name + ": " + to_string(marks[k].kind) + " " +
                               std::to_string(marks[k].order);
      EXPECT_EQ(mark_label(marks[k]), want) << g.conway;
    }
    for (const Role& r : g.roles)
      if (r.kind == RoleKind::Base || r.kind == RoleKind::BoundaryPoint) EXPECT_EQ(mark_label(r), r.name);
  }
  EXPECT_EQ(mark_label(find_group("442").marks()[2]), "3 c3: cone 2");
  EXPECT_EQ(mark_label(find_group("*442").marks()[1]), "2 C4b: corner 4");
}

}  // namespace
