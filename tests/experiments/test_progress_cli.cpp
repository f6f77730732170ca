// Progress on stderr from the CLI (core/progress.h through the verbs): the stage lines of embed
// and the total line naming the embedding inside the wall time; --quiet prints none; run prints
// one line per run and the experiment's total. ORB_PROGRESS_DELAY=0 stands for a long command.
#include <gtest/gtest.h>
#include <regex>
#include <sys/wait.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "test_helpers.h"

namespace {
namespace fs = std::filesystem;

struct CliResult {
  int rc = -1;
  std::string err;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

CliResult cli(const orb::test::TempDir& d, const std::string& env, const std::vector<std::string>& args) {
  std::string cmd = env + " " + quote(ORB_CLI);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " > /dev/null 2> " + quote(d / "err.txt");
  const int st = std::system(cmd.c_str());
  CliResult r;
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::ifstream in(d / "err.txt");
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  return r;
}

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  for (std::string l; std::getline(ss, l);) v.push_back(l);
  return v;
}

TEST(ProgressCli, EmbedPrintsEveryStageThenTheTotal) {
  const orb::test::TempDir d("progress_cli");
  const std::string mesh = d / "ico.obj";
  orb::write_mesh(mesh, orb::make_icosphere(2));
  const CliResult r = cli(d, "ORB_PROGRESS_DELAY=0", {"embed", mesh, "--group", "442", "--no-svg", "--out", d / "out"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_FALSE(lines.empty());
  // The stages in pipeline order, each a line "orbifold: NAME S s (elapsed S s)", or with the
  // stage's detail "orbifold: NAME S s, DETAIL (elapsed S s)" (factor: the unknowns, solve:
  // the CG iterations or "direct").
  // The cones are chosen inside embed(), after its mesh check (kSuggestedMarks).
  const std::vector<std::string> order = {"read",   "check mesh", "check",   "cones",     "cut",
                                          "weights", "assemble",  "factor",  "solve",     "shape fix",
                                          "measure", "draw tile", "write obj", "write summary", "commit"};
  size_t at = 0;
  for (const std::string& stage : order) {
    const std::string head = "orbifold: " + stage + " ";
    while (at < lines.size() && lines[at].rfind(head, 0) != 0) ++at;
    ASSERT_LT(at, lines.size()) << "no line for stage '" << stage << "' in order in:\n" << r.err;
    EXPECT_TRUE(std::regex_match(lines[at], std::regex("orbifold: .+ [0-9.]+ s(, [^(]+)? \\(elapsed [0-9.]+ s\\)")))
        << lines[at];
    if (stage == "factor") EXPECT_TRUE(std::regex_search(lines[at], std::regex(" s, [0-9]+ unknowns \\("))) << lines[at];
    if (stage == "solve") EXPECT_TRUE(std::regex_search(lines[at], std::regex(" s, ([0-9]+ CG iterations|direct) \\("))) << lines[at];
  }
  EXPECT_EQ(lines.back().rfind("orbifold: total ", 0), 0u) << r.err;
  EXPECT_NE(lines.back().find("wall (embedding "), std::string::npos) << lines.back();
  EXPECT_NE(lines.back().find("factor+solve"), std::string::npos) << lines.back();
}

TEST(ProgressCli, QuietSilencesProgress) {
  const orb::test::TempDir d("progress_cli");
  const std::string mesh = d / "ico.obj";
  orb::write_mesh(mesh, orb::make_icosphere(2));
  const CliResult r = cli(d, "ORB_PROGRESS_DELAY=0", {"embed", mesh, "--no-svg", "--quiet", "--out", d / "out"});
  ASSERT_EQ(r.rc, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const std::string exp = d / "exp.json";
  std::ofstream(exp) << R"({"name": "small", "mesh": {"generator": "icosphere", "params": {"subdivisions": 1}},
      "outputs": {"png": false, "svg": false}, "runs": [{"name": "a"}, {"name": "b", "group": "333"}]})";
  const CliResult q = cli(d, "", {"run", exp, "--quiet", "--out", d / "exp_q"});
  ASSERT_EQ(q.rc, 0) << q.err;
  EXPECT_EQ(q.err, "");
}

TEST(ProgressCli, RunPrintsOneLinePerRunAndTheTotal) {
  const orb::test::TempDir d("progress_cli");
  const std::string exp = d / "exp.json";
  std::ofstream(exp) << R"({"name": "small", "mesh": {"generator": "icosphere", "params": {"subdivisions": 1}},
      "outputs": {"png": false, "svg": false}, "runs": [{"name": "a"}, {"name": "b", "group": "333"}]})";
  const CliResult r = cli(d, "", {"run", exp, "--out", d / "exp"});
  ASSERT_EQ(r.rc, 0) << r.err;
  const auto lines = lines_of(r.err);
  ASSERT_GE(lines.size(), 3u) << r.err;
  EXPECT_EQ(lines[lines.size() - 3].rfind("orbifold: [1/2] a: ok (", 0), 0u) << r.err;
  EXPECT_EQ(lines[lines.size() - 2].rfind("orbifold: [2/2] b: ok (", 0), 0u) << r.err;
  EXPECT_EQ(lines.back().rfind("orbifold: experiment small: 2 runs, 2 usable, total ", 0), 0u) << r.err;
}

}  // namespace
