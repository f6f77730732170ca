// `orbifold run FOLDER` and the results page: every file parsed before anything runs, one
// subfolder per experiment, the page shows every PNG present (and only files that exist), the
// paper's numbers next to ours read from the outputs, errors per experiment; lookups and the
// paper block's checks.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include "orbifold/core/errors.h"
#include "orbifold/experiments/experiment_folder.h"
#include "orbifold/experiments/results_page.h"
#include "test_helpers.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

void write(const fs::path& p, const json& j) { std::ofstream(p) << j.dump(2); }

json small(const std::string& name, const std::string& group, const json& paper) {
  json j = {{"name", name},
            {"description", "test experiment " + name + ". Second sentence."},
            {"mesh", {{"generator", "icosphere"}, {"params", {{"subdivisions", 2}}}}},
            {"outputs", {{"svg", false}, {"image_width", 120}, {"tiling", true}}},
            {"runs", {{{"name", "a"}, {"group", group}}}}};
  if (!paper.is_null()) j["paper"] = paper;
  return j;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

RunExperimentOptions quiet() {
  RunExperimentOptions o;
  o.progress = false;
  return o;
}

}  // namespace

TEST(ResultsPage, FolderRunWritesEveryExperimentAndAPageOfItsPictures) {
  const test::TempDir d("orb_page");
  fs::create_directories(d.path() / "cfg");
  write(d.path() / "cfg" / "b_second.json",
        small("b_second", "442",
              {{"figure", "Fig. 9"},
               {"title", "the second"},
               {"mesh", "generated icosphere"},
               {"numbers",
                {{{"what", "flipped faces"}, {"paper", 0}, {"ours", "a/summary.json:flipped_faces"}},
                 {{"what", "cone angle"}, {"paper", 90}, {"ours", "a/summary.json:tile_angles_deg.c1"}, {"note", "why"}},
                 {{"what", "absent"}, {"paper", "x"}, {"ours", "a/summary.json:no.such.key"}}}}}));
  write(d.path() / "cfg" / "a_first.json", small("a_first", "2222", nullptr));
  std::ofstream(d.path() / "cfg" / "notes.txt") << "not an experiment";
  const std::string out = d / "out";
  const FolderRunSummary s = run_experiment_folder((d.path() / "cfg").string(), out, quiet());
  ASSERT_EQ(s.experiments.size(), 2u);
  EXPECT_EQ(s.experiments[0].name, "a_first");  // file-name order
  EXPECT_EQ(s.experiments[1].name, "b_second");
  EXPECT_EQ(s.exit_code(), 0);
  for (const char* e : {"a_first", "b_second"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / e / "meta.json"));
    EXPECT_TRUE(fs::exists(fs::path(out) / e / "a" / "render.png"));
  }
  // meta.json carries the paper block; config.resolved.json too, and parses back.
  const json meta = json::parse(std::ifstream(fs::path(out) / "b_second" / "meta.json"));
  EXPECT_EQ(meta.at("paper").at("figure"), "Fig. 9");

  const std::string html = slurp(fs::path(out) / "index.html");
  // Every image on the page exists, and every PNG in the output is on the page.
  std::set<std::string> on_page;
  const std::regex img("<img src=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), img); it != std::sregex_iterator(); ++it)
    on_page.insert((*it)[1].str());
  std::set<std::string> pngs;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().extension() == ".png") pngs.insert(fs::relative(e.path(), out).generic_string());
  EXPECT_EQ(on_page, pngs);
  EXPECT_GE(pngs.size(), 8u);  // render, render_uv, tile, tiling per experiment
  std::regex href("href=\"([^\"#]+)\"");
  for (auto it = std::sregex_iterator(html.begin(), html.end(), href); it != std::sregex_iterator(); ++it)
    EXPECT_TRUE(fs::exists(fs::path(out) / (*it)[1].str())) << (*it)[1].str();
  // Our numbers from the outputs, next to the paper's; a missing key says so.
  const json summary = json::parse(std::ifstream(fs::path(out) / "b_second" / "a" / "summary.json"));
  EXPECT_NE(html.find("<td>flipped faces</td><td>0</td><td>" + std::to_string(summary["flipped_faces"].get<int>()) + "</td>"),
            std::string::npos);
  EXPECT_NE(html.find("<td>cone angle</td><td>90</td><td>90</td><td class=\"note\">why</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("missing: a/summary.json:no.such.key"), std::string::npos);
  EXPECT_NE(html.find("id=\"sec-fig--9\""), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);  // static: nothing from the network
  EXPECT_EQ(html.find("https://"), std::string::npos);
}

TEST(ResultsPage, BadFileRefusedBeforeAnythingRuns) {
  const test::TempDir d("orb_page_bad");
  fs::create_directories(d.path() / "cfg");
  write(d.path() / "cfg" / "a.json", small("a", "442", nullptr));
  write(d.path() / "cfg" / "b.json", small("b", "442", {{"figure", "F"}, {"numbrs", json::array()}}));
  const std::string out = d / "out";
  const std::string m = test::message_of<ConfigError>([&] { run_experiment_folder((d.path() / "cfg").string(), out, quiet()); });
  EXPECT_NE(m.find("b.json"), std::string::npos) << m;
  EXPECT_NE(m.find("paper.numbrs: unknown key"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(out));
  // Two files naming the same experiment.
  write(d.path() / "cfg" / "b.json", small("a", "442", nullptr));
  const std::string m2 = test::message_of<ConfigError>([&] { run_experiment_folder((d.path() / "cfg").string(), out, quiet()); });
  EXPECT_NE(m2.find("experiment name 'a'"), std::string::npos) << m2;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_THROW(experiment_files((d.path() / "none").string()), IOError);
  fs::create_directories(d.path() / "empty");
  EXPECT_THROW(experiment_files((d.path() / "empty").string()), IOError);
}

TEST(ResultsPage, ExperimentThatCannotRunIsAnErrorOnThePageAndTheOthersGoOn) {
  const test::TempDir d("orb_page_err");
  fs::create_directories(d.path() / "cfg");
  json bad = small("broken", "442", {{"figure", "Fig. 1"}});
  bad["mesh"] = {{"file", "no_such_mesh.obj"}};
  write(d.path() / "cfg" / "a.json", bad);
  write(d.path() / "cfg" / "b.json", small("fine", "442", nullptr));
  const std::string out = d / "out";
  const FolderRunSummary s = run_experiment_folder((d.path() / "cfg").string(), out, quiet());
  ASSERT_EQ(s.experiments.size(), 2u);
  EXPECT_EQ(s.experiments[0].exit_code(), 2);
  EXPECT_NE(s.experiments[0].error.find("no_such_mesh.obj"), std::string::npos);
  EXPECT_EQ(s.experiments[1].exit_code(), 0);
  EXPECT_EQ(s.exit_code(), 2);
  const std::string html = slurp(fs::path(out) / "index.html");
  EXPECT_NE(html.find("did not run"), std::string::npos);
  EXPECT_TRUE(fs::exists(fs::path(out) / "fine" / "a" / "tile.png"));
}

TEST(ResultsPage, LookupFollowsKeyPathsListsAndDottedKeys) {
  const test::TempDir d("orb_page_lookup");
  fs::create_directories(d.path() / "r");
  write(d.path() / "r" / "s.json", {{"a", {{"b", 2.5}}}, {"l", {1, {{"x", "y"}}}}, {"amg.strength", 0.08}});
  const std::string e = d.path().string();
  EXPECT_EQ(lookup_output_value(e, "r/s.json:a.b"), 2.5);
  EXPECT_EQ(lookup_output_value(e, "r/s.json:l.1.x"), "y");
  EXPECT_EQ(lookup_output_value(e, "r/s.json:amg.strength"), 0.08);
  EXPECT_TRUE(lookup_output_value(e, "r/s.json:a.c").is_null());
  EXPECT_TRUE(lookup_output_value(e, "r/s.json:l.5").is_null());
  EXPECT_TRUE(lookup_output_value(e, "r/none.json:a").is_null());
  EXPECT_TRUE(lookup_output_value(e, "../r/s.json:a.b").is_null());
  EXPECT_TRUE(lookup_output_value(e, "no colon").is_null());
}

TEST(ResultsPage, PaperBlockChecksNameTheKey) {
  auto msg = [](const json& p) { return test::message_of<ConfigError>([&] { check_paper_block(p); }); };
  EXPECT_NE(msg(json::array()).find("expected an object"), std::string::npos);
  EXPECT_NE(msg({{"title", "t"}}).find("missing \"figure\""), std::string::npos);
  EXPECT_NE(msg({{"figure", 2}}).find("paper.figure: expected a string"), std::string::npos);
  EXPECT_NE(msg({{"figure", "F"}, {"numbers", {{{"paper", 1}}}}}).find("paper.numbers[0]: missing \"what\""), std::string::npos);
  EXPECT_NE(msg({{"figure", "F"}, {"numbers", {{{"what", "w"}, {"paper", {1}}}}}}).find("paper.numbers[0].paper"),
            std::string::npos);
  EXPECT_NE(msg({{"figure", "F"}, {"numbers", {{{"what", "w"}, {"ours", "../x.json:a"}}}}}).find("paper.numbers[0].ours"),
            std::string::npos);
  EXPECT_NE(msg({{"figure", "F"}, {"numbers", {{{"what", "w"}, {"ours", "x.json"}}}}}).find("FILE:key.path"), std::string::npos);
  EXPECT_NO_THROW(check_paper_block({{"figure", "F"}, {"title", "t"}, {"mesh", "m"},
                                     {"numbers", {{{"what", "w"}, {"paper", "1.1"}, {"ours", "r/s.json:a"}, {"note", "n"}}}}}));
}

TEST(ResultsPage, CliRunsAFolderWithAProgressLinePerRun) {
  const test::TempDir d("orb_page_cli");
  fs::create_directories(d.path() / "cfg");
  json a = small("one", "442", {{"figure", "Fig. 1"}});
  a["runs"] = {{{"name", "r1"}, {"group", "442"}}, {{"name", "r2"}, {"group", "2222"}}};
  write(d.path() / "cfg" / "one.json", a);
  write(d.path() / "cfg" / "two.json", small("two", "333", nullptr));
  const std::string err = d / "err.txt", out = d / "out";
  const std::string cmd = "'" + std::string(ORB_CLI) + "' run '" + (d.path() / "cfg").string() + "' --out '" + out +
                          "' --set outputs.tiling=false > /dev/null 2> '" + err + "'";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 0) << slurp(err);
  const std::string e = slurp(err);
  for (const char* line : {"experiment [1/2] one", "[1/2] r1: ok", "[2/2] r2: ok", "experiment [2/2] two", "[1/1] a: ok",
                           "index.html"})
    EXPECT_NE(e.find(line), std::string::npos) << line << "\n" << e;
  EXPECT_TRUE(fs::exists(fs::path(out) / "index.html"));
  EXPECT_FALSE(fs::exists(fs::path(out) / "one" / "r1" / "tiling.png"));  // --set reached every file
  EXPECT_TRUE(fs::exists(fs::path(out) / "one" / "r1" / "tile.png"));
}
