// Adding a group needs no edit of any test: a throw-away group, written as a JSON file, loaded and
// registered before main, meets the invariant kit through the same parameterized matrix
// (EmbedInvariants in test_embed.cpp) as the built-in groups.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>
#include "orbifold/groups/group_json.h"
#include "orbifold/groups/registry.h"
#include "test_support.h"

using namespace orb;

namespace {

const char* const kThrowAway = "p4m-relabelled";

// Registered during static initialization: gtest expands ValuesIn(group_cases()) in main, after it.
// ctest runs test processes in parallel, so the JSON file is per process; nothing may throw here
// (an exception before main aborts the process): an error is kept and reported by the tests.
std::string registration_error;
const bool registered = [] {
  try {
    const WallpaperGroup h = test::relabelled_copy(find_group("*442"), kThrowAway, "X", Eigen::Vector2d(2.5, -1.25));
    const auto path = std::filesystem::temp_directory_path() /
                      ("orb_test_throw_away_group_" + std::to_string(::getpid()) + ".json");
    std::ofstream(path) << group_to_json(h).dump(2);
    const WallpaperGroup loaded = load_group_file(path.string());
    std::filesystem::remove(path);
    register_group(loaded);
    return true;
  } catch (const std::exception& e) {
    registration_error = e.what();
    return false;
  }
}();

TEST(ThrowAwayGroup, IsRegisteredAndFoundByName) {
  ASSERT_TRUE(registered) << registration_error;
  const WallpaperGroup& g = find_group(kThrowAway);
  EXPECT_EQ(g.conway, "*442");
  EXPECT_EQ(g.marks().front().name, "XC4a");
  // The Conway symbol still finds the built-in group.
  const WallpaperGroup& by_symbol = find_group("*442");
  EXPECT_GE(&by_symbol, builtin_groups().data());
  EXPECT_LT(&by_symbol, builtin_groups().data() + builtin_groups().size());
}

// The kit ran on it: the parameterized suite holds one test per family of its topology and
// weight type, named after the group, like every built-in group.
TEST(ThrowAwayGroup, IsRunByTheParameterizedKit) {
  ASSERT_TRUE(registered) << registration_error;
  const WallpaperGroup& g = find_group(kThrowAway);
  std::set<std::string> want;
  for (const test::MeshFamily& f : test::mesh_families())
    if (f.topology == g.topology)
      for (WeightType w : all_weight_types()) want.insert(test::test_name(std::string(kThrowAway) + "_" + f.name + "_" + to_string(w)));
  ASSERT_GE(want.size(), 2 * all_weight_types().size());  // the disk and the notched disk
  const testing::UnitTest& u = *testing::UnitTest::GetInstance();
  for (int i = 0; i < u.total_test_suite_count(); ++i) {
    const testing::TestSuite& s = *u.GetTestSuite(i);
    if (std::string(s.name()) != "Table/EmbedInvariants") continue;
    for (int j = 0; j < s.total_test_count(); ++j) {
      const std::string n = s.GetTestInfo(j)->name();
      want.erase(n.substr(n.find('/') + 1));
    }
  }
  EXPECT_TRUE(want.empty()) << "missing from Table/EmbedInvariants: " << *want.begin();
}

}  // namespace
