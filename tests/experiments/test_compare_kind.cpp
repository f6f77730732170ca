// Kind "compare": compare.csv has the columns and one row per method whose numbers are
// the method folder's statistics; every method folder has its map, picture, histogram and PLY;
// the overlaid histograms share their bins; bad method lists are ConfigErrors naming the key.
#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include "orbifold/core/errors.h"
#include "orbifold/core/uv_obj.h"
#include "orbifold/experiments/experiment.h"
#include "test_helpers.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<std::string>> read_csv(const std::string& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

json read_json(const std::string& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return json::parse(in);
}

json compare_config() {
  return {{"kind", "compare"},
          {"name", "cmp"},
          {"mesh", {{"generator", "bumpy_blob"}, {"params", {{"subdivisions", 3}, {"amplitude", 0.3}}}}},
          {"group", "442"},
          {"methods", {"orbifold", "fixed-square", "fixed-circle"}},
          {"outputs", {{"image_width", 300}}}};
}

TEST(CompareKind, CsvColumnsRowsAndMethodFolders) {
  test::TempDir dir("orb_compare");
  const auto e = parse_experiment(compare_config(), {"cmp.json", ""});
  RunExperimentOptions ro;
  ro.progress = false;
  const ExperimentSummary s = run_experiment(*e, dir / "out", ro);
  ASSERT_EQ(s.runs.size(), 3u);
  const auto rows = read_csv(dir / "out/compare.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"method", "status", "seconds", "mean_K", "median_K", "p95_K", "max_K",
                                               "flips", "area_distortion_mean"}));
  std::map<std::string, double> mean_k;
  for (size_t i = 1; i < rows.size(); ++i) {
    const auto& r = rows[i];
    ASSERT_EQ(r.size(), 9u);
    const std::string m = r[0];
    EXPECT_EQ(r[1], "ok") << m;
    for (const char* f : {"embedding.obj", "tile.png", "conformal_histogram.png", "conformal_histogram.csv", "faces.ply",
                          "summary.json"})
      EXPECT_TRUE(fs::exists(dir / ("out/" + m + "/" + f))) << m << "/" << f;
    const json sj = read_json(dir / ("out/" + m + "/summary.json"));
    const json& K = sj["statistics"]["conformal"];
    EXPECT_NEAR(std::stod(r[3]), K["weighted_mean"].get<double>(), 1e-8 * K["weighted_mean"].get<double>()) << m;
    EXPECT_NEAR(std::stod(r[4]), K["median"].get<double>(), 1e-8 * K["median"].get<double>()) << m;
    EXPECT_NEAR(std::stod(r[6]), K["max"].get<double>(), 1e-8 * K["max"].get<double>()) << m;
    EXPECT_EQ(std::stoi(r[7]), 0) << m;
    mean_k[m] = std::stod(r[3]);
    // The map file is a layout orbifold measure reads, on the same faces for every method.
    const UvObj obj = read_uv_obj(dir / ("out/" + m + "/embedding.obj"));
    EXPECT_EQ(obj.Fuv.rows(), sj["faces"].get<int>()) << m;
  }
  EXPECT_GT(mean_k["fixed-square"], mean_k["orbifold"]);  // Fig 8
  EXPECT_GT(mean_k["fixed-circle"], mean_k["orbifold"]);
  // The overlaid histograms: one column per method, shared bins, every face counted once
  // (bins over [1, k_max) plus what lies above).
  const auto h = read_csv(dir / "out/histograms.csv");
  EXPECT_EQ(h[0], (std::vector<std::string>{"bin_lo", "bin_hi", "orbifold", "fixed-square", "fixed-circle"}));
  EXPECT_TRUE(fs::exists(dir / "out/histograms.png"));
  const json top = read_json(dir / "out/summary.json");
  EXPECT_EQ(top["methods"].size(), 3u);
  EXPECT_GT(top["away_faces"].get<int>(), 0);
  const json resolved = read_json(dir / "out/config.resolved.json");
  EXPECT_EQ(resolved["marks"].size(), 3u);  // the automatic marks as chosen
  EXPECT_EQ(resolved["methods"], compare_config()["methods"]);
}

// A method's own record survives the comparison: CETM's folder says how its Newton iteration
// ended (converged, angle error, iterations), not only the generic keys every method has.
TEST(CompareKind, CetmFolderKeepsItsOwnRecord) {
  test::TempDir dir("orb_compare_cetm");
  json j = compare_config();
  j["methods"] = {"orbifold", "cetm"};
  j["outputs"] = {{"png", false}};
  const auto e = parse_experiment(j, {"cmp.json", ""});
  RunExperimentOptions ro;
  ro.progress = false;
  const ExperimentSummary s = run_experiment(*e, dir / "out", ro);
  ASSERT_EQ(s.runs.size(), 2u);
  const json sj = read_json(dir / "out/cetm/summary.json");
  ASSERT_TRUE(sj.contains("cetm")) << sj.dump(1).substr(0, 2000);
  EXPECT_EQ(sj["cetm"]["minimizer"], "newton");
  EXPECT_TRUE(sj["cetm"]["converged"].get<bool>());
  EXPECT_LE(sj["cetm"]["max_angle_error"].get<double>(), 1e-10);
  EXPECT_GT(sj["cetm"]["iterations"].get<int>(), 0);
  EXPECT_TRUE(sj.contains("layout"));
  EXPECT_EQ(sj["group"], "442");
  EXPECT_EQ(sj["compare_method"], "cetm");
}

TEST(CompareKind, BadMethodListsNameTheKey) {
  json j = compare_config();
  j["methods"] = {"orbifold", "bff"};
  std::string msg = test::message_of<ConfigError>([&] { parse_experiment(j, {"c.json", ""}); });
  EXPECT_NE(msg.find("methods[1]: unknown method 'bff' (valid: orbifold, fixed-square"), std::string::npos) << msg;
  j["methods"] = {"orbifold", "orbifold"};
  msg = test::message_of<ConfigError>([&] { parse_experiment(j, {"c.json", ""}); });
  EXPECT_NE(msg.find("listed twice"), std::string::npos) << msg;
  j["methods"] = json::array();
  EXPECT_THROW(parse_experiment(j, {"c.json", ""}), ConfigError);
  j = compare_config();
  j["away_radius"] = -1;
  EXPECT_THROW(parse_experiment(j, {"c.json", ""}), ConfigError);
  j = compare_config();
  j["histogram"] = {{"bins", 0}};
  EXPECT_THROW(parse_experiment(j, {"c.json", ""}), ConfigError);
  j = compare_config();
  j["levels"] = 3;  // a refinement key
  msg = test::message_of<ConfigError>([&] { parse_experiment(j, {"c.json", ""}); });
  EXPECT_NE(msg.find("levels: unknown key"), std::string::npos) << msg;
}

// A group without cones (xx: no marks): every face is away from the marks, and CETM, which
// refuses xx, gets an error row while the other methods still run (before: the whole experiment
// failed with "distance from marks: no mark given").
TEST(CompareKind, GroupWithoutConesRunsWithAnErrorRowForCetm) {
  test::TempDir dir("orb_compare_xx");
  json j = compare_config();
  j["mesh"] = {{"generator", "klein_bottle"}, {"params", {{"n", 24}, {"m", 12}}}};
  j["group"] = "xx";
  j["methods"] = {"orbifold", "cetm", "fixed-circle"};
  j["outputs"] = {{"png", false}};
  const auto e = parse_experiment(j, {"cmp.json", ""});
  RunExperimentOptions ro;
  ro.progress = false;
  const ExperimentSummary s = run_experiment(*e, dir / "out", ro);
  ASSERT_EQ(s.runs.size(), 3u);
  const auto rows = read_csv(dir / "out/compare.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[1][0], "orbifold");
  EXPECT_EQ(rows[1][1], "ok");
  EXPECT_EQ(rows[2][0], "cetm");
  EXPECT_EQ(rows[2][1], "error");
  for (size_t c = 2; c < rows[2].size(); ++c) EXPECT_EQ(rows[2][c], "") << c;
  EXPECT_EQ(rows[3][0], "fixed-circle");
  EXPECT_EQ(rows[3][1], "ok");
  const json sum = read_json(dir / "out/summary.json");
  EXPECT_TRUE(sum["marks"].empty());
  EXPECT_EQ(sum["away_faces"], 24 * 12 * 2);  // all faces of the Klein bottle
  const std::string msg = sum["methods"][1]["message"];
  EXPECT_NE(msg.find("CETM does not support group xx"), std::string::npos) << msg;
}

}  // namespace

namespace {

TEST(CompareVerb, WritesTheKindsFolderAndNamesBadMethods) {
  test::TempDir dir("orb_compare_cli");
  std::string err;
  ASSERT_EQ(test::run_cli("generate bumpy_blob -p subdivisions=2 --out " + (dir / "m.obj"), dir / "stderr.txt", &err),
            0)
      << err;
  EXPECT_EQ(test::run_cli("compare " + (dir / "m.obj") +
                              " --group 333 --methods orbifold,fixed-circle --no-png --out " + (dir / "c"),
                          dir / "stderr.txt", &err),
            0)
      << err;
  const auto rows = read_csv(dir / "c/compare.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1][0], "orbifold");
  EXPECT_EQ(rows[2][0], "fixed-circle");
  EXPECT_FALSE(fs::exists(dir / "c/histograms.png"));
  EXPECT_TRUE(fs::exists(dir / "c/histograms.csv"));
  EXPECT_EQ(read_json(dir / "c/config.resolved.json")["kind"], "compare");
  EXPECT_EQ(test::run_cli("compare " + (dir / "m.obj") + " --methods orbifold,bff --out " + (dir / "d"),
                          dir / "stderr.txt", &err),
            2);
  EXPECT_NE(err.find("unknown method 'bff'"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(dir / "d"));
}

}  // namespace
