// The solve stage's progress (core/progress.h through a captured reporter): AMG-CG reports its
// iterations and a percentage while it runs, and the finished lines name the unknowns of the
// factor stage and the iterations (or a direct solve) of the solve stage.
#include <gtest/gtest.h>
#include <regex>
#include <string>
#include <vector>
#include "orbifold/core/generators.h"
#include "orbifold/core/progress.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "orbifold/groups/group.h"

namespace {

using namespace orb;

struct Captured {
  std::vector<std::string> out;
  ProgressReporter make(bool terminal) {
    ProgressOptions o;
    o.terminal = terminal;
    o.delay_s = 0;
    o.redraw_s = 0;
    return ProgressReporter(o, [this](const std::string& t) { out.push_back(t); });
  }
};

const ProgressStage* find_stage(const std::vector<ProgressStage>& st, const std::string& name) {
  for (const ProgressStage& s : st)
    if (s.name == name) return &s;
  return nullptr;
}

EmbedResult embed_with(LinearSolver solver, ProgressReporter& rep) {
  const TriMesh m = make_icosphere(4, 0.1, 3);
  const WallpaperGroup& g = find_group("442");
  EmbedOptions eo;
  eo.solver = solver;
  const std::vector<int> marks = suggest_marks(m, g);
  const ProgressScope scope(&rep);
  EmbedResult r = embed(m, g, marks, eo);
  rep.finish();
  return r;
}

}  // namespace

TEST(SolveProgress, AmgCgReportsItsIterationsAndAPercentage) {
  Captured c;
  ProgressReporter rep = c.make(true);
  const EmbedResult r = embed_with(LinearSolver::AmgCG, rep);
  ASSERT_TRUE(r.usable()) << r.message;
  ASSERT_GT(r.solver_iterations, 1);
  const std::vector<ProgressStage> st = rep.stages();
  const ProgressStage* factor = find_stage(st, "factor");
  const ProgressStage* solve = find_stage(st, "solve");
  ASSERT_NE(factor, nullptr);
  ASSERT_NE(solve, nullptr);
  // 442 is a rotation group: one complex unknown per vertex not pinned.
  EXPECT_TRUE(std::regex_match(factor->detail, std::regex("[0-9]+ unknowns"))) << factor->detail;
  EXPECT_EQ(solve->detail, std::to_string(r.solver_iterations) + " CG iterations");
  // The redraws of the running solve: iteration k with a percentage, k counting up to the
  // result's count; the last one at 100% (the residual target reached).
  int last_k = 0;
  std::string last_line;
  const std::regex redraw("\rorbifold: solve +([0-9]+)% AMG-CG iteration ([0-9]+) \\(elapsed .*");
  for (const std::string& line : c.out) {
    std::smatch m;
    if (!std::regex_match(line, m, redraw)) continue;
    // Each iteration redraws for its percentage and for its count (the first of the two still
    // shows the previous count); a second solve would count from 1 again.
    const int k = std::stoi(m[2]);
    EXPECT_TRUE(k == last_k || k == last_k + 1 || k == 1) << line << " after iteration " << last_k;
    last_k = k;
    last_line = line;
  }
  EXPECT_EQ(last_k, r.solver_iterations);
  EXPECT_NE(last_line.find("100%"), std::string::npos) << last_line;
  // The finished solve line carries the count.
  bool solve_line = false;
  for (const std::string& line : c.out)
    solve_line |= std::regex_search(line, std::regex("orbifold: solve [0-9.]+ s, " + std::to_string(r.solver_iterations) +
                                                     " CG iterations \\(elapsed"));
  EXPECT_TRUE(solve_line);
}

TEST(SolveProgress, OneLinePerStageWhenNotATerminal) {
  Captured c;
  ProgressReporter rep = c.make(false);
  const EmbedResult r = embed_with(LinearSolver::Cholmod, rep);
  ASSERT_TRUE(r.usable()) << r.message;
  // No redraws; the solve line says the solve was direct, the factor line the unknowns.
  bool factor_line = false, solve_line = false;
  for (const std::string& line : c.out) {
    EXPECT_EQ(line.find('\r'), std::string::npos) << line;
    EXPECT_EQ(line.back(), '\n');
    factor_line |= std::regex_match(line, std::regex("orbifold: factor [0-9.]+ s, [0-9]+ unknowns \\(elapsed .*\n"));
    solve_line |= std::regex_match(line, std::regex("orbifold: solve [0-9.]+ s, direct \\(elapsed .*\n"));
  }
  EXPECT_TRUE(factor_line);
  EXPECT_TRUE(solve_line);
}
