// Kind "refinement" and `orbifold study refine`: levels.csv with the columns, one row per
// level, convergence.png, summary.json slopes, a folder per level; bad keys named.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include "orbifold/core/errors.h"
#include "orbifold/experiments/experiment.h"
#include "test_helpers.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> lines_of(const std::string& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  std::vector<std::string> out;
  std::string l;
  while (std::getline(in, l)) out.push_back(l);
  return out;
}

json read_json(const std::string& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return json::parse(in);
}

TEST(RefinementKind, LevelsCsvPlotSummaryAndLevelFolders) {
  test::TempDir dir("orb_refine");
  const json j = {{"kind", "refinement"},
                  {"name", "r"},
                  {"mesh", {{"generator", "icosphere"}, {"params", {{"subdivisions", 1}}}}},
                  {"group", "442"},
                  {"levels", 2},
                  {"subdivision", "midpoint"},
                  {"outputs", {{"image_width", 300}}}};
  const auto e = parse_experiment(j, {"r.json", ""});
  RunExperimentOptions ro;
  ro.progress = false;
  const ExperimentSummary s = run_experiment(*e, dir / "out", ro);
  ASSERT_EQ(s.runs.size(), 3u);
  EXPECT_EQ(s.exit_code(), 0);
  const auto rows = lines_of(dir / "out/levels.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], "level,vertices,faces,h,mean_K,median_K,p95_K,max_K,mean_K_away,map_change_L2,map_change_Linf,seconds");
  EXPECT_EQ(rows[1].substr(0, 9), "0,42,80,0");
  EXPECT_EQ(rows[3].substr(0, 12), "2,642,1280,0");
  EXPECT_TRUE(fs::exists(dir / "out/convergence.png"));
  for (int l = 0; l < 3; ++l)
    for (const char* f : {"tile.png", "conformal_histogram.png", "faces.ply", "embedding.obj", "summary.json"})
      EXPECT_TRUE(fs::exists(dir / ("out/level" + std::to_string(l) + "/" + f))) << l << f;
  const json sum = read_json(dir / "out/summary.json");
  EXPECT_EQ(sum["levels"].size(), 3u);
  EXPECT_TRUE(sum["slopes"].contains("map_change_L2"));
  EXPECT_EQ(read_json(dir / "out/config.resolved.json")["subdivision"], "midpoint");
}

TEST(RefinementKind, BadKeysAreNamed) {
  json j = {{"kind", "refinement"}, {"levels", 0}};
  std::string msg = test::message_of<ConfigError>([&] { parse_experiment(j, {"r.json", ""}); });
  EXPECT_NE(msg.find("levels must be in [1, 8]"), std::string::npos) << msg;
  j = {{"kind", "refinement"}, {"subdivision", "butterfly"}};
  msg = test::message_of<ConfigError>([&] { parse_experiment(j, {"r.json", ""}); });
  EXPECT_NE(msg.find("subdivision: unknown subdivision 'butterfly' (valid: midpoint, loop)"), std::string::npos) << msg;
  j = {{"kind", "refinement"}, {"methods", {"orbifold"}}};
  EXPECT_THROW(parse_experiment(j, {"r.json", ""}), ConfigError);
}

TEST(StudyRefineVerb, WritesLevelsCsv) {
  test::TempDir dir("orb_refine_cli");
  const std::string cli = std::string(ORB_CLI);
  auto run = [&](const std::string& args) {
    const int st = std::system((cli + " " + args + " > /dev/null 2> " + (dir / "err.txt")).c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  ASSERT_EQ(run("generate icosphere -p subdivisions=1 --out " + (dir / "s.obj")), 0);
  EXPECT_EQ(run("study refine " + (dir / "s.obj") + " --group 333 --levels 1 --subdivision loop --no-png --out " + (dir / "r")), 0);
  EXPECT_EQ(lines_of(dir / "r/levels.csv").size(), 3u);
  EXPECT_FALSE(fs::exists(dir / "r/convergence.png"));
  EXPECT_EQ(run("study refine " + (dir / "s.obj") + " --subdivision sqrt3 --out " + (dir / "bad")), 2);
  EXPECT_FALSE(fs::exists(dir / "bad"));
}

}  // namespace
