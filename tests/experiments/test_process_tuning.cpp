// The environment the executables' start-up re-exec sets (apps/process_tuning.h): the allocator
// tunables appended to the user's, OMP_WAIT_POLICY=passive only when the user did not set it, and
// nothing once tuned (so the re-executed process does not exec again).
#include <gtest/gtest.h>
#include "orbifold/apps/process_tuning.h"

using namespace orb;

namespace {
const EnvSetting* find(const std::vector<EnvSetting>& v, const std::string& name) {
  for (const auto& e : v)
    if (e.name == name) return &e;
  return nullptr;
}
}  // namespace

TEST(ProcessTuning, FreshProcessGetsTunablesAndPassiveOpenMPWaiting) {
  const std::vector<EnvSetting> s = tuned_environment(nullptr, nullptr);
  ASSERT_EQ(s.size(), 2u);
  const EnvSetting* t = find(s, "GLIBC_TUNABLES");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->value.rfind("glibc.malloc.hugetlb=1:", 0), 0u) << t->value;
  EXPECT_NE(t->value.find("glibc.malloc.trim_threshold="), std::string::npos);
  EXPECT_NE(t->value.find("glibc.malloc.arena_max=1"), std::string::npos);
  const EnvSetting* w = find(s, "OMP_WAIT_POLICY");
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->value, "passive");
}

TEST(ProcessTuning, KeepsTheUsersWaitPolicyAndTunables) {
  const std::vector<EnvSetting> s = tuned_environment("glibc.malloc.arena_max=2", "active");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].name, "GLIBC_TUNABLES");
  EXPECT_EQ(s[0].value.rfind("glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1", 0), 0u) << s[0].value;
  EXPECT_EQ(s[0].value.find("arena_max=1"), std::string::npos) << s[0].value;  // the user's arena count stands
  EXPECT_EQ(find(s, "OMP_WAIT_POLICY"), nullptr);
}

TEST(ProcessTuning, NothingToDoOnceTuned) {
  const std::vector<EnvSetting> fresh = tuned_environment(nullptr, nullptr);
  const EnvSetting* t = find(fresh, "GLIBC_TUNABLES");
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(tuned_environment(t->value.c_str(), "passive").empty());
  EXPECT_TRUE(tuned_environment(t->value.c_str(), nullptr).empty());  // the user's own hugetlb choice stands
}
