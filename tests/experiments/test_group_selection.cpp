// An embed experiment selects its groups from the table ("groups": "all" or {"topology": T}), so
// a new group (a table entry or a registered one) is run by the shipped all_groups_* configs with
// no edit: a throw-away registered group is picked up, embedded and written like the others.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <set>
#include "group_fixtures.h"
#include "orbifold/core/errors.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/groups/registry.h"
#include "test_helpers.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const char* const kThrowAway = "p4m-selection-test";

/// Registers a relabelled *442 (a disk group) for the lifetime of the object.
struct ThrowAwayGroup {
  ThrowAwayGroup() {
    unregister_group(kThrowAway);
    g = &register_group(test::relabelled_copy(find_group("*442"), kThrowAway, "Y", Eigen::Vector2d(-0.5, 1.5)));
  }
  ~ThrowAwayGroup() { unregister_group(kThrowAway); }
  const WallpaperGroup* g = nullptr;
};

std::vector<std::string> groups_of(const json& resolved) {
  std::vector<std::string> v;
  for (const auto& r : resolved.at("runs")) v.push_back(r.at("group"));
  return v;
}

TEST(GroupSelection, TopologyPicksEveryBuiltInAndRegisteredGroup) {
  const ThrowAwayGroup extra;
  for (const SurfaceType t : all_surface_types()) {
    size_t want = 0;
    for (const WallpaperGroup* g : all_groups()) want += g->topology == t;
    if (want == 0) continue;
    const json j = {{"groups", {{"topology", to_string(t)}}}, {"weights", "mvc"}};
    const json resolved = parse_experiment(j, {})->resolved_json();
    ASSERT_EQ(resolved.at("runs").size(), want) << to_string(t);
    std::set<std::string> names;
    for (const auto& r : resolved.at("runs")) {
      EXPECT_TRUE(names.insert(r.at("name").get<std::string>()).second) << r.dump();
      EXPECT_EQ(find_group(r.at("group")).topology, t) << r.dump();
      EXPECT_EQ(r.at("weights"), "mvc");  // the top-level settings apply to every run
      EXPECT_EQ(r.at("marks"), "auto");
    }
  }
  // The registered copy of *442 is run under its IUC name (the symbol finds the built-in group).
  const json disk = parse_experiment({{"groups", {{"topology", "disk"}}}}, {})->resolved_json();
  const auto gs = groups_of(disk);
  EXPECT_NE(std::find(gs.begin(), gs.end(), kThrowAway), gs.end());
  EXPECT_NE(std::find(gs.begin(), gs.end(), "*442"), gs.end());
  // "all": every group once, in all_groups() order.
  const json all = parse_experiment({{"groups", "all"}}, {})->resolved_json();
  ASSERT_EQ(all.at("runs").size(), all_groups().size());
  for (size_t i = 0; i < all_groups().size(); ++i) EXPECT_EQ(&find_group(groups_of(all)[i]), all_groups()[i]) << i;
}

TEST(GroupSelection, ShippedAllGroupsConfigRunsARegisteredGroup) {
  const ThrowAwayGroup extra;
  auto e = load_experiment(std::string(ORB_SOURCE_DIR) + "/experiments/configs/all_groups_disk.json",
                           {"mesh.params.rings=5", "outputs.png=false", "outputs.svg=false", "outputs.tiling=false"});
  const json resolved = e->resolved_json();
  size_t disk_groups = 0;
  for (const WallpaperGroup& g : builtin_groups()) disk_groups += g.topology == SurfaceType::Disk;
  ASSERT_EQ(resolved.at("runs").size(), disk_groups + 1);
  const test::TempDir dir("orb_group_selection", false);
  const ExperimentSummary sum = run_experiment(*e, dir.path().string(), {false, false});
  ASSERT_EQ(sum.runs.size(), disk_groups + 1);
  EXPECT_EQ(sum.usable_runs(), static_cast<int>(disk_groups + 1)) << testing::PrintToString(sum.failed_runs());
  // The throw-away group's run folder holds a usable embedding of that group.
  std::ifstream in(dir / (std::string(kThrowAway) + "/summary.json"));
  ASSERT_TRUE(in) << "no run folder for the registered group";
  const json s = json::parse(in);
  EXPECT_EQ(s.at("status"), "ok");
  EXPECT_EQ(s.at("flipped_faces"), 0);
  EXPECT_TRUE(fs::exists(dir / (std::string(kThrowAway) + "/embedding.obj")));
}

TEST(GroupSelection, BadSelectionsNameTheKey) {
  auto error_of = [](const json& j) {
    return test::message_of<ConfigError>([&] { parse_experiment(j, {"g.json", ""}); });
  };
  std::string m = error_of({{"groups", "most"}});
  EXPECT_NE(m.find("g.json: groups: expected \"all\" or {\"topology\": "), std::string::npos) << m;
  m = error_of({{"groups", {{"topology", "klein"}}}});
  EXPECT_NE(m.find("groups.topology: unknown topology 'klein' (valid: sphere, disk"), std::string::npos) << m;
  m = error_of({{"groups", "all"}, {"runs", {{{"name", "a"}}}}});
  EXPECT_NE(m.find("groups: give either \"groups\" or \"runs\""), std::string::npos) << m;
  m = error_of({{"groups", "all"}, {"group", "442"}});
  EXPECT_NE(m.find("groups: give either \"groups\" or \"group\""), std::string::npos) << m;
  m = error_of({{"groups", {{"topology", "other"}}}});
  EXPECT_NE(m.find("groups.topology: no group has topology 'other'"), std::string::npos) << m;
}

}  // namespace
