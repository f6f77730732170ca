// The progress reporter (core/progress.h) with a fake clock: which lines go out, when, and none
// with quiet or for a command that ends within the delay.
#include <gtest/gtest.h>
#include <limits>
#include <string>
#include <vector>
#include "orbifold/core/errors.h"
#include "orbifold/core/progress.h"

namespace {

struct Fake {
  double now = 100.0;  // the reporter measures from its construction
  std::vector<std::string> out;
  orb::ProgressReporter make(orb::ProgressOptions o = {}) {
    return orb::ProgressReporter(
        o, [this](const std::string& t) { out.push_back(t); }, [this] { return now; });
  }
};

TEST(Progress, OneLinePerStageOnceTheDelayHasPassed) {
  Fake f;
  auto p = f.make();
  p.stage("read");
  f.now += 0.5;
  p.stage("solve");
  EXPECT_TRUE(f.out.empty()) << "0.5 s into the command: nothing yet";
  f.now += 3.0;
  p.stage("write");
  // The delay passed during the solve: the read line and the solve line go out together.
  ASSERT_EQ(f.out.size(), 2u);
  EXPECT_EQ(f.out[0], "orbifold: read 0.50 s (elapsed 0.50 s)\n");
  EXPECT_EQ(f.out[1], "orbifold: solve 3.00 s (elapsed 3.50 s)\n");
  f.now += 0.25;
  p.finish("(solve 3.00 s)");
  ASSERT_EQ(f.out.size(), 4u);
  EXPECT_EQ(f.out[2], "orbifold: write 0.25 s (elapsed 3.75 s)\n");
  EXPECT_EQ(f.out[3], "orbifold: total 3.75 s (solve 3.00 s)\n");
  const auto st = p.stages();
  ASSERT_EQ(st.size(), 3u);
  EXPECT_EQ(st[2].name, "write");
  EXPECT_DOUBLE_EQ(st[1].start, 0.5);
  EXPECT_DOUBLE_EQ(st[1].seconds, 3.0);
  EXPECT_TRUE(p.printed());
}

TEST(Progress, ShortCommandPrintsNothing) {
  Fake f;
  auto p = f.make();
  p.stage("read");
  f.now += 0.7;
  p.stage("solve");
  p.fraction(0.5);
  f.now += 1.2;
  p.finish("(solve 1.2 s)");
  EXPECT_TRUE(f.out.empty());
  EXPECT_FALSE(p.printed());
  EXPECT_EQ(p.stages().size(), 2u) << "the stages are still recorded";
}

TEST(Progress, QuietEmitsNothingEvenForLongCommands) {
  Fake f;
  orb::ProgressOptions o;
  o.quiet = true;
  o.terminal = true;
  auto p = f.make(o);
  p.stage("draw");
  for (int i = 1; i <= 10; ++i) {
    f.now += 1.0;
    p.fraction(i / 10.0);
  }
  p.finish("(solve 0 s)");
  EXPECT_TRUE(f.out.empty());
  EXPECT_FALSE(p.printed());
  EXPECT_EQ(p.stages().size(), 1u);
}

TEST(Progress, TerminalRedrawsTheRunningStageWithItsPercentage) {
  Fake f;
  orb::ProgressOptions o;
  o.terminal = true;
  o.redraw_s = 0.5;
  auto p = f.make(o);
  p.stage("draw");
  f.now += 2.5;
  p.fraction(0.45);
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_EQ(f.out[0], "\rorbifold: draw  45% (elapsed 2.50 s)\x1b[K");
  f.now += 0.1;
  p.fraction(0.5);  // within redraw_s: no redraw
  EXPECT_EQ(f.out.size(), 1u);
  f.now += 0.5;
  p.fraction(2.0);  // clamped
  ASSERT_EQ(f.out.size(), 2u);
  EXPECT_NE(f.out[1].find("100%"), std::string::npos) << f.out[1];
  p.finish();
  ASSERT_EQ(f.out.size(), 4u);
  EXPECT_EQ(f.out[2], "\rorbifold: draw 3.10 s (elapsed 3.10 s)\x1b[K\n");
  EXPECT_EQ(f.out[3], "\rorbifold: total 3.10 s\x1b[K\n");
}

TEST(Progress, NotATerminalMeansNoRedrawsOnlyStageLines) {
  Fake f;
  auto p = f.make();
  p.stage("draw");
  for (int i = 1; i <= 30; ++i) {
    f.now += 0.2;
    p.fraction(i / 30.0);
  }
  EXPECT_TRUE(f.out.empty()) << "no partial lines in a log";
  p.end_stage();
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_EQ(f.out[0].rfind("orbifold: draw 6.00 s", 0), 0u) << f.out[0];
}

TEST(Progress, ScopeRoutesLibraryReportsAndRestoresThePrevious) {
  orb::progress_stage("nobody listens");  // no reporter: nothing happens
  orb::progress_fraction(0.5);
  Fake f, g;
  auto outer = f.make();
  auto inner = g.make();
  {
    orb::ProgressScope a(&outer);
    orb::progress_stage("cut");
    {
      orb::ProgressScope b(&inner);
      orb::progress_stage("weights");
      orb::progress_end_stage();
    }
    orb::progress_stage("assemble");
    orb::progress_end_stage();
  }
  orb::progress_stage("after");  // outer no longer installed
  ASSERT_EQ(outer.stages().size(), 2u);
  EXPECT_EQ(outer.stages()[0].name, "cut");
  EXPECT_EQ(outer.stages()[1].name, "assemble");
  ASSERT_EQ(inner.stages().size(), 1u);
  EXPECT_EQ(inner.stages()[0].name, "weights");
}

TEST(Progress, DetailFollowsThePercentageAndEndsUpInTheStageLine) {
  Fake f;
  orb::ProgressOptions o;
  o.terminal = true;
  o.redraw_s = 0;
  auto p = f.make(o);
  p.stage("solve");
  f.now += 2.5;
  p.detail("AMG-CG iteration 3");  // no fraction yet: the detail alone
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_EQ(f.out[0], "\rorbifold: solve AMG-CG iteration 3 (elapsed 2.50 s)\x1b[K");
  p.fraction(0.25);
  ASSERT_EQ(f.out.size(), 2u);
  EXPECT_EQ(f.out[1], "\rorbifold: solve  25% AMG-CG iteration 3 (elapsed 2.50 s)\x1b[K");
  p.detail("12 CG iterations");
  f.now += 0.5;
  p.stage("write");  // a new stage starts without the old detail
  ASSERT_EQ(f.out.size(), 4u);
  EXPECT_EQ(f.out[3], "\rorbifold: solve 3.00 s, 12 CG iterations (elapsed 3.00 s)\x1b[K\n");
  p.fraction(0.5);
  EXPECT_EQ(f.out.back(), "\rorbifold: write  50% (elapsed 3.00 s)\x1b[K");
  p.finish();
  const auto st = p.stages();
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(st[0].detail, "12 CG iterations");
  EXPECT_EQ(st[1].detail, "");
}

TEST(Progress, DetailWithoutARunningStageIsIgnoredAndLinesWithoutATerminalCarryIt) {
  Fake f;
  orb::ProgressOptions o;
  o.delay_s = 0;
  auto p = f.make(o);
  p.detail("nothing running");
  EXPECT_TRUE(f.out.empty());
  p.stage("factor");
  p.detail("1200 unknowns");
  EXPECT_TRUE(f.out.empty()) << "not a terminal: no redraw";
  f.now += 1.0;
  p.end_stage();
  ASSERT_EQ(f.out.size(), 1u);
  EXPECT_EQ(f.out[0], "orbifold: factor 1.00 s, 1200 unknowns (elapsed 1.00 s)\n");
}

TEST(Progress, InvalidOptionsThrow) {
  orb::ProgressOptions o;
  o.delay_s = -1;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("delay_s"), std::string::npos);
  EXPECT_THROW(orb::ProgressReporter r(o), orb::InputError);
  o = {};
  o.redraw_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(o.valid());
}

}  // namespace
