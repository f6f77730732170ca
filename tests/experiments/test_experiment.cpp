// Experiment files: defaults in code, strict keys with paths, resolved config and provenance saved.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include "orbifold/core/errors.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/version.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

std::string config_error(const json& j) {
  try {
    parse_embed_experiment(j, {"test.json", ""});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Experiment, DefaultsAreValidAndComplete) {
  const ExperimentConfig c = parse_embed_experiment(json::object(), {"x.json", ""});
  ASSERT_EQ(c.runs.size(), 1u);
  EXPECT_EQ(c.runs[0].group, "442");
  EXPECT_EQ(c.name, "x");
  std::string why;
  EXPECT_TRUE(c.runs[0].embed.valid(&why)) << why;
  EXPECT_TRUE(c.outputs.valid(&why)) << why;
  // The resolved config parses back to itself.
  const json r = resolved_json(c);
  EXPECT_EQ(resolved_json(parse_embed_experiment(r, {"x.json", ""})), r);
}

TEST(Experiment, UnknownKeysAndWrongTypesNameTheKeyPath) {
  EXPECT_NE(config_error({{"mesh", {{"generatr", "disk"}}}}).find("mesh.generatr: unknown key"), std::string::npos);
  EXPECT_NE(config_error({{"wieghts", "cotan"}}).find("wieghts: unknown key"), std::string::npos);
  EXPECT_NE(config_error({{"weights", 3}}).find("weights: expected a string"), std::string::npos);
  EXPECT_NE(config_error({{"weights", "cotangentz"}}).find("weights"), std::string::npos);
  EXPECT_NE(config_error({{"runs", {{{"group", "442"}}, {{"marks", {1, "a", 3}}}}}}).find("runs[1].marks[1]"), std::string::npos);
  EXPECT_NE(config_error({{"runs", {{{"colour", 1}}}}}).find("runs[0].colour: unknown key"), std::string::npos);
  EXPECT_NE(config_error({{"group", "443"}}).find("group"), std::string::npos);
  EXPECT_NE(config_error({{"outputs", {{"image_width", 3}}}}).find("image_width"), std::string::npos);
  EXPECT_NE(config_error({{"mesh", {{"generator", "cube"}}}}).find("unknown generator 'cube'"), std::string::npos);
  EXPECT_NE(config_error({{"mesh", {{"generator", "disk"}, {"params", {{"ringz", 3}}}}}}).find("mesh.params.ringz"), std::string::npos);
  EXPECT_NE(config_error({{"tile_shape", {1, 2}}}).find("tile_shape"), std::string::npos);
  EXPECT_NE(config_error({{"weights", "mvc"}, {"solver", "cholmod"}}).find("symmetric"), std::string::npos);
  EXPECT_NE(config_error(json::array()).find("expected an object"), std::string::npos);
}

TEST(Experiment, RunWritesResolvedConfigRevisionAndTimings) {
  const fs::path dir = fs::temp_directory_path() / ("orb_exp_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const json j = {{"name", "t"},
                  {"mesh", {{"generator", "icosphere"}, {"params", {{"subdivisions", 2}}}}},
                  {"outputs", {{"svg", false}, {"image_width", 200}}},
                  {"runs", {{{"name", "a"}, {"group", "442"}}, {{"name", "b"}, {"group", "2222"}, {"weights", "mvc"}}}}};
  const ExperimentConfig c = parse_embed_experiment(j, {"t.json", ""});
  const ExperimentSummary s = run_experiment(*make_embed_experiment(c), dir.string(), {false, false});
  EXPECT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.usable_runs(), 2);
  EXPECT_EQ(s.exit_code(), 0);
  for (const char* f : {"config.resolved.json", "meta.json", "a/summary.json", "a/tile.png", "a/embedding.obj", "b/summary.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  json meta = json::parse(std::ifstream(dir / "meta.json"));
  EXPECT_EQ(meta.at("git_revision").get<std::string>(), git_revision());
  EXPECT_GT(meta.at("total_s").get<double>(), 0.0);
  json resolved = json::parse(std::ifstream(dir / "config.resolved.json"));
  // Automatic marks are recorded as the vertices actually used.
  EXPECT_TRUE(resolved.at("runs")[0].at("marks").is_array());
  EXPECT_EQ(resolved.at("runs")[1].at("weights"), "mvc");
  json sum = json::parse(std::ifstream(dir / "b/summary.json"));
  EXPECT_EQ(sum.at("status"), "ok");
  EXPECT_LT(sum.at("residuals").at("harmonic").get<double>(), 1e-9);
  fs::remove_all(dir);
}

TEST(Experiment, AnUnreadableMeshLeavesNoOutputFolder) {
  // Nothing can run without the mesh: the experiment throws and nothing is left under the name.
  const fs::path dir = fs::temp_directory_path() / ("orb_fail_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const json j = {{"mesh", {{"file", "no_such_mesh.obj"}}}, {"runs", {{{"name", "ok"}}}}};
  auto e = parse_experiment(j, {"f.json", fs::temp_directory_path().string()});
  EXPECT_THROW(run_experiment(*e, dir.string(), {false, false}), IOError);
  EXPECT_FALSE(fs::exists(dir));
  for (const auto& entry : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(entry.path().filename().string().find("orb_fail_" + std::to_string(::getpid()) + ".partial"), std::string::npos);
}

TEST(Experiment, ShippedConfigsParse) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(std::string(ORB_SOURCE_DIR) + "/experiments")) {
    if (e.path().extension() != ".json") continue;
    EXPECT_NO_THROW(load_experiment(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GE(n, 1);
}

// Issue 10.6: fig15's *2222 run is the paper's square tile (no shape fix, identity tile shape);
// the default rectangle is a second run.
TEST(Experiment, Fig15RunsStarTwoOnThePapersSquare) {
  const auto e = load_experiment(std::string(ORB_SOURCE_DIR) + "/experiments/paper/fig15_disk_orbifolds.json");
  const json j = e->resolved_json();
  int square = 0, rectangle = 0;
  for (const json& r : j.at("runs")) {
    if (r.at("group") != "*2222") continue;
    const json& ts = r.at("tile_shape");
    const bool identity = ts == json({{1.0, 0.0}, {0.0, 1.0}});
    if (r.at("shape_fix") == false && identity) ++square;
    if (r.at("shape_fix") == true) ++rectangle;
  }
  EXPECT_EQ(square, 1) << j.dump();
  EXPECT_EQ(rectangle, 1) << j.dump();
}

// Every figure file of the paper folder loads and carries a paper block for the results page: the
// figure it reproduces and per number what the paper states and where ours is read ("file:key.path").
TEST(Experiment, EveryPaperFigureFileLoadsAndSaysWhatThePaperStates) {
  const fs::path dir = fs::path(ORB_SOURCE_DIR) / "experiments/paper";
  const std::regex name("fig0*([0-9]+)_.*\\.json");
  int figures = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    SCOPED_TRACE(file);
    ++figures;
    EXPECT_NO_THROW(load_experiment(entry.path().string()));
    std::ifstream in(entry.path());
    const json j = json::parse(in);
    ASSERT_TRUE(j.contains("paper") && j["paper"].is_object());
    EXPECT_EQ(j["paper"].value("figure", ""), "Fig. " + m[1].str());
    ASSERT_TRUE(j["paper"].contains("numbers"));
    ASSERT_GT(j["paper"]["numbers"].size(), 0u);
    for (const json& n : j["paper"]["numbers"]) {
      EXPECT_TRUE(n.contains("what") && n.contains("paper")) << n.dump();
      ASSERT_TRUE(n.contains("ours")) << n.dump();
      const std::string ours = n["ours"].get<std::string>();
      EXPECT_NE(ours.find(".json:"), std::string::npos) << ours;
    }
  }
  EXPECT_EQ(figures, 15);  // Figs 1-15
}

}  // namespace
