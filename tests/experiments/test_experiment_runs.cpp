// Every run of an experiment is attempted; a failed run leaves its error in its own summary.
#include <gtest/gtest.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include "orbifold/core/errors.h"
#include "orbifold/experiments/embed_experiment.h"

using namespace orb;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

TEST(ExperimentRuns, EveryRunIsAttemptedAndFailuresAreNamed) {
  const fs::path dir = fs::temp_directory_path() / ("orb_runs_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const json j = {{"mesh", {{"generator", "icosphere"}, {"params", {{"subdivisions", 1}}}}},
                  {"outputs", {{"png", false}, {"svg", false}}},
                  {"runs",
                   {{{"name", "first"}},
                    {{"name", "bad_marks"}, {"marks", {1, 2, 99999}}},
                    {{"name", "wrong_topology"}, {"group", "o"}},             // o needs a torus
                    {{"name", "no_memory"}, {"memory_budget_mb", 1e-9}},      // the solver refuses
                    {{"name", "last"}, {"group", "333"}}}}};
  auto e = parse_experiment(j, {"r.json", ""});
  const ExperimentSummary s = run_experiment(*e, dir.string(), {false, false});
  ASSERT_EQ(s.runs.size(), 5u);
  EXPECT_EQ(s.usable_runs(), 2);
  EXPECT_EQ(s.failed_runs(), (std::vector<std::string>{"bad_marks", "wrong_topology", "no_memory"}));
  EXPECT_EQ(s.runs[1].exit_code, 2);
  EXPECT_EQ(s.runs[2].exit_code, 2);
  EXPECT_EQ(s.runs[3].exit_code, 3);
  EXPECT_EQ(s.exit_code(), 3);
  auto summary = [&](const std::string& run) { return json::parse(std::ifstream(dir / run / "summary.json")); };
  for (const char* ok : {"first", "last"}) {
    EXPECT_EQ(summary(ok).at("status"), "ok") << ok;
    EXPECT_TRUE(fs::exists(dir / ok / "embedding.obj")) << ok;
  }
  const json bad = summary("bad_marks");
  EXPECT_EQ(bad.at("status"), "error");
  EXPECT_EQ(bad.at("exit_code"), 2);
  EXPECT_NE(bad.at("message").get<std::string>().find("99999"), std::string::npos) << bad.dump();
  EXPECT_NE(summary("wrong_topology").at("message").get<std::string>().find("torus"), std::string::npos);
  EXPECT_EQ(summary("no_memory").at("error"), "solver");
  // A failed run's folder holds its summary only.
  int files = 0;
  for (const auto& f : fs::directory_iterator(dir / "bad_marks")) files += f.is_regular_file();
  EXPECT_EQ(files, 1);
  const json meta = json::parse(std::ifstream(dir / "meta.json"));
  EXPECT_EQ(meta.at("failed_runs"), json::array({"bad_marks", "wrong_topology", "no_memory"}));
  EXPECT_EQ(meta.at("runs").size(), 5u);
  fs::remove_all(dir);
}

}  // namespace
