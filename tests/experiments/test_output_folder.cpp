// Output folders never lose a file orbifold did not write (OutputFolder and the CLI around it).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <nlohmann/json.hpp>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/option_table.h"
#include "orbifold/experiments/output_folder.h"
#include "option_samples.h"

using namespace orb;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
void put(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

/// Every file under a folder with its content (to compare a folder before and after).
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> m;
  if (!fs::exists(root)) return m;
  for (const auto& e : fs::recursive_directory_iterator(root))
    m[fs::relative(e.path(), root).generic_string()] = e.is_regular_file() ? slurp(e.path()) : "<dir>";
  return m;
}

class Scratch {
public:
  Scratch() {
    const auto* t = testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("orb_of_" + std::to_string(::getpid()) + "_" + t->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  ~Scratch() { fs::remove_all(dir_); }
  fs::path operator/(const std::string& n) const { return dir_ / n; }
  const fs::path& path() const { return dir_; }
  /// A folder of the user's: a paper and a subfolder.
  fs::path user_folder(const std::string& name) const {
    const fs::path p = dir_ / name;
    put(p / "thesis.tex", "\\documentclass{article}");
    put(p / "figures" / "old.pdf", "%PDF-1.4 mine");
    return p;
  }
  /// Nothing is left beside `out` (staging folders).
  void expect_no_staging(const fs::path& out) const {
    for (const auto& e : fs::directory_iterator(out.parent_path()))
      EXPECT_EQ(e.path().filename().string().find(out.filename().string() + ".partial-"), std::string::npos) << e.path();
  }

private:
  fs::path dir_;
};

std::map<std::string, std::string> user_files(const std::map<std::string, std::string>& m) {
  std::map<std::string, std::string> u;
  for (const auto& [k, v] : m)
    if (k == "thesis.tex" || k == "figures" || k == "figures/old.pdf") u[k] = v;
  return u;
}

TEST(OutputFolder, RefusesAFolderOfOtherFilesAndTouchesNothing) {
  const Scratch s;
  const fs::path out = s.user_folder("paper");
  const auto before = snapshot(out);
  try {
    OutputFolder f(out.string(), false);
    ADD_FAILURE() << "accepted a folder of other files";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("not empty"), std::string::npos) << m;
    EXPECT_NE(m.find("--force"), std::string::npos) << m;
  }
  EXPECT_EQ(snapshot(out), before);
  s.expect_no_staging(out);
  put(s / "file", "x");
  EXPECT_THROW(OutputFolder((s / "file").string(), true), InputError);  // not a folder
}

TEST(OutputFolder, ForceAddsOursBesideTheirsAndAReRunReplacesOnlyOurs) {
  const Scratch s;
  const fs::path out = s.user_folder("paper");
  const auto theirs = snapshot(out);
  {
    OutputFolder f(out.string(), true);
    put(fs::path(f.path()) / "summary.json", "one");
    put(fs::path(f.path()) / "run_a" / "tile.png", "png a");
    put(fs::path(f.path()) / "figures" / "new.png", "ours, in their folder");
    f.commit();
  }
  EXPECT_EQ(user_files(snapshot(out)), user_files(theirs));
  EXPECT_EQ(slurp(out / "run_a" / "tile.png"), "png a");
  const auto manifest = nlohmann::json::parse(slurp(out / kManifestName));
  EXPECT_EQ(manifest.at("files"), nlohmann::json({"figures/new.png", "run_a/tile.png", "summary.json"}));
  // A re-run over our own output needs no --force and says so; stale files of ours go, theirs stay.
  {
    OutputFolder f(out.string(), false);
    EXPECT_TRUE(f.replaces_previous_output());
    EXPECT_NE(f.notice().find("earlier orbifold output"), std::string::npos) << f.notice();
    put(fs::path(f.path()) / "summary.json", "two");
    put(fs::path(f.path()) / "run_b" / "tile.png", "png b");
    f.commit();
  }
  EXPECT_EQ(slurp(out / "summary.json"), "two");
  EXPECT_FALSE(fs::exists(out / "run_a")) << "our stale run folder is removed";
  EXPECT_FALSE(fs::exists(out / "figures" / "new.png"));
  EXPECT_EQ(slurp(out / "run_b" / "tile.png"), "png b");
  EXPECT_EQ(user_files(snapshot(out)), user_files(theirs));
  s.expect_no_staging(out);
}

TEST(OutputFolder, AFileOfTheirsWithOneOfOurNamesStopsTheCommitBeforeAnythingMoves) {
  const Scratch s;
  const fs::path out = s.user_folder("paper");
  put(out / "summary.json", "their summary");
  const auto before = snapshot(out);
  OutputFolder f(out.string(), true);
  put(fs::path(f.path()) / "a.txt", "ours");
  put(fs::path(f.path()) / "summary.json", "ours");
  try {
    f.commit();
    ADD_FAILURE() << "replaced a file orbifold did not write";
  } catch (const IOError& e) {
    EXPECT_NE(std::string(e.what()).find("summary.json"), std::string::npos) << e.what();
  }
  EXPECT_EQ(snapshot(out), before);
}

TEST(OutputFolder, NewAndEmptyFoldersAndAnUncommittedStage) {
  const Scratch s;
  {
    OutputFolder f((s / "new").string(), false);
    put(fs::path(f.path()) / "x.txt", "x");
  }  // no commit: nothing under the name
  EXPECT_FALSE(fs::exists(s / "new"));
  s.expect_no_staging(s / "new");
  fs::create_directories(s / "empty");
  OutputFolder f((s / "empty").string(), false);
  put(fs::path(f.path()) / "x.txt", "x");
  f.commit();
  EXPECT_EQ(slurp(s / "empty" / "x.txt"), "x");
  EXPECT_TRUE(fs::exists(s / "empty" / kManifestName));
}

// ----------------------------------------------------------------------------- the CLI

struct CliRun {
  int rc = -1;
  std::string out, err;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

CliRun cli(const Scratch& s, const std::vector<std::string>& args, const fs::path& cwd = {}) {
  std::string cmd = cwd.empty() ? "" : "cd " + quote(cwd.string()) + " && ";
  cmd += quote(ORB_CLI);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " > " + quote((s / "o.txt").string()) + " 2> " + quote((s / "e.txt").string());
  const int st = std::system(cmd.c_str());
  CliRun r;
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.out = slurp(s / "o.txt");
  r.err = slurp(s / "e.txt");
  fs::remove(s / "o.txt");
  fs::remove(s / "e.txt");
  return r;
}

std::string small_experiment(const Scratch& s) {
  const std::string p = (s / "exp.json").string();
  put(p, R"({"name": "small", "mesh": {"generator": "icosphere", "params": {"subdivisions": 1}},
             "outputs": {"png": false, "svg": false}, "runs": [{"name": "a"}, {"name": "b", "group": "333"}]})");
  return p;
}

TEST(OutputFolderCli, EmbedAndRunNeverLoseTheUsersFiles) {
  const Scratch s;
  const std::string mesh = (s / "ico.obj").string();
  write_mesh(mesh, make_icosphere(1));
  const std::string exp = small_experiment(s);
  const std::vector<std::vector<std::string>> commands = {
      {"embed", mesh, "--group", "442", "--no-png", "--no-svg", "--out"}, {"run", exp, "--out"}};
  for (const auto& base : commands) {
    SCOPED_TRACE(base[0]);
    const fs::path out = s.user_folder("paper_" + base[0]);
    const auto theirs = snapshot(out);
    auto args = base;
    args.push_back(out.string());
    // Refused: exit 2, one clear line, nothing touched.
    const CliRun no = cli(s, args);
    EXPECT_EQ(no.rc, 2) << no.err;
    EXPECT_NE(no.err.find("not empty"), std::string::npos) << no.err;
    EXPECT_NE(no.err.find(out.string()), std::string::npos) << no.err;
    EXPECT_EQ(snapshot(out), theirs);
    s.expect_no_staging(out);
    // --force: our files beside theirs.
    args.push_back("--force");
    const CliRun yes = cli(s, args);
    EXPECT_EQ(yes.rc, 0) << yes.err;
    EXPECT_EQ(user_files(snapshot(out)), user_files(theirs));
    EXPECT_TRUE(fs::exists(out / kManifestName));
    EXPECT_TRUE(fs::exists(out / (base[0] == "embed" ? "summary.json" : "a/summary.json")));
    // Again without --force: our own output is replaced, and stderr says so.
    args.pop_back();
    const CliRun again = cli(s, args);
    EXPECT_EQ(again.rc, 0) << again.err;
    EXPECT_NE(again.err.find("earlier orbifold output"), std::string::npos) << again.err;
    EXPECT_EQ(user_files(snapshot(out)), user_files(theirs));
    s.expect_no_staging(out);
  }
}

TEST(OutputFolderCli, TheDefaultOutputFolderFollowsTheSameRules) {
  const Scratch s;
  const std::string exp = small_experiment(s);
  const fs::path out = s / "results" / "small";
  put(out / "thesis.tex", "mine");
  const CliRun no = cli(s, {"run", exp}, s.path());
  EXPECT_EQ(no.rc, 2) << no.err;
  EXPECT_EQ(snapshot(out).size(), 1u);
  fs::remove(out / "thesis.tex");
  fs::remove(out);
  const CliRun first = cli(s, {"run", exp}, s.path());
  EXPECT_EQ(first.rc, 0) << first.err;
  // One progress line per run with its name and status.
  EXPECT_NE(first.err.find("[1/2] a: ok"), std::string::npos) << first.err;
  EXPECT_NE(first.err.find("[2/2] b: ok"), std::string::npos) << first.err;
  const CliRun second = cli(s, {"run", exp}, s.path());
  EXPECT_EQ(second.rc, 0) << second.err;
  EXPECT_NE(second.err.find("earlier orbifold output"), std::string::npos) << second.err;
}

TEST(OutputFolderCli, AFailedRunIsNamedAndTheOthersStillRun) {
  const Scratch s;
  const std::string exp = (s / "bad.json").string();
  put(exp, R"({"mesh": {"generator": "icosphere", "params": {"subdivisions": 1}},
               "outputs": {"png": false, "svg": false},
               "runs": [{"name": "good"}, {"name": "broken", "marks": [1, 2, 99999]}, {"name": "also_good", "group": "333"}]})");
  const CliRun r = cli(s, {"run", exp, "--out", (s / "res").string()});
  EXPECT_EQ(r.rc, 2) << r.err;
  EXPECT_NE(r.err.find("1 of 3 runs failed: broken"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(s / "res" / "also_good" / "embedding.obj"));
  const auto sum = nlohmann::json::parse(slurp(s / "res" / "broken" / "summary.json"));
  EXPECT_EQ(sum.at("status"), "error");
}

TEST(OutputFolderCli, SetOverridesTheDemoAndBadKeysExit2) {
  const Scratch s;
  const std::string demo = std::string(ORB_SOURCE_DIR) + "/experiments/demo.json";
  const fs::path out = s / "demo";
  // The demo itself, made small by overrides; runs.0.weights=mvc shows in the resolved config.
  const CliRun r = cli(s, {"run", demo, "--out", out.string(), "--set", "runs.0.weights=mvc", "--set",
                           "mesh.params.subdivisions=1", "--set", "outputs.png=false", "--set", "outputs.svg=false",
                           "--set", "outputs.tiling=false"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto resolved = nlohmann::json::parse(slurp(out / "config.resolved.json"));
  EXPECT_EQ(resolved["runs"][0]["weights"], "mvc");
  EXPECT_EQ(resolved["runs"][1]["weights"], "cotan");
  EXPECT_EQ(resolved["outputs"]["png"], false);
  EXPECT_EQ(resolved["mesh"]["params"]["subdivisions"], 1.0);
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "442_type1" / "summary.json"))["weights"], "mvc");
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"runs.9.weights=mvc", "runs has 5 entries"},
      {"runs.0.weights=mvx", "runs[0].weights"},
      {"runs.0.wieghts=mvc", "runs[0].wieghts: unknown key"},
      {"outputs.png=maybe", "outputs.png"},
      {"name.x=1", "name is string"},
  };
  for (const auto& [set, want] : bad) {
    const fs::path o = s / "bad_out";
    const CliRun b = cli(s, {"run", demo, "--out", o.string(), "--set", set});
    EXPECT_EQ(b.rc, 2) << set << ": " << b.err;
    EXPECT_NE(b.err.find(want), std::string::npos) << set << ": " << b.err;
    EXPECT_FALSE(fs::exists(o)) << set;
  }
}

TEST(OutputFolderCli, EveryRunOptionFlagReachesTheSolver) {
  // Each table flag on the command line shows in summary.json's "options" with its value.
  const Scratch s;
  const std::string mesh = (s / "ico.obj").string();
  write_mesh(mesh, make_icosphere(1));
  // Every entry of the table, with a value other than its default (flags: their own value).
  int i = 0;
  for (const auto& spec : run_option_table()) {
    const nlohmann::json v = orb::test::first_sample(spec);
    ASSERT_FALSE(v.is_null()) << spec.key;
    std::vector<std::string> args = {"embed", mesh, "--group", "2222", "--no-png", "--no-svg", "--no-obj",
                                     "--out", (s / ("o" + std::to_string(i++))).string(), spec.first_flag()};
    if (!spec.is_flag()) args.push_back(orb::test::text_of(v));
    const CliRun r = cli(s, args);
    ASSERT_EQ(r.rc, 0) << spec.first_flag() << ": " << r.err;
    const auto sum = nlohmann::json::parse(slurp(s / ("o" + std::to_string(i - 1)) / "summary.json"));
    const nlohmann::json* got = json_at_key(sum.at("options"), spec.key);
    ASSERT_NE(got, nullptr) << spec.key;
    EXPECT_EQ(*got, v) << spec.first_flag();
  }
  // A bad value exits 2 naming the flag and the key; a mistyped number is a command-line error.
  const CliRun bad = cli(s, {"embed", mesh, "--amg-sweeps", "-4", "--out", (s / "x").string()});
  EXPECT_EQ(bad.rc, 2) << bad.err;
  EXPECT_NE(bad.err.find("sweeps"), std::string::npos) << bad.err;
  const CliRun typo = cli(s, {"embed", mesh, "--amg-strength", "strong", "--out", (s / "x").string()});
  EXPECT_EQ(typo.rc, 1) << typo.err;
}

}  // namespace

namespace {
TEST(OutputFolderCli, DotAndTrailingSlashStageBesideTheFolder) {
  const Scratch s;
  const std::string mesh = (s / "ico.obj").string();
  write_mesh(mesh, make_icosphere(1));
  fs::create_directories(s / "here");
  const CliRun dot = cli(s, {"embed", mesh, "--no-png", "--no-svg", "--out", "."}, s / "here");
  EXPECT_EQ(dot.rc, 0) << dot.err;
  EXPECT_TRUE(fs::exists(s / "here" / "summary.json"));
  EXPECT_TRUE(fs::exists(s / "here" / kManifestName));
  for (const auto& e : fs::directory_iterator(s / "here"))
    EXPECT_EQ(e.path().filename().string().find("partial"), std::string::npos) << e.path();
  const CliRun slash = cli(s, {"embed", mesh, "--no-png", "--no-svg", "--out", (s / "there").string() + "/"});
  EXPECT_EQ(slash.rc, 0) << slash.err;
  EXPECT_TRUE(fs::exists(s / "there" / "summary.json"));
  s.expect_no_staging(s / "there");
}
}  // namespace
