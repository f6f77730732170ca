// compute_surface_map reports its point location as stages of its own (a captured reporter):
// "locate a -> b", "locate b -> a", then "map measures", after the two embeddings' stages, each
// location saying how many vertices it located.
#include <gtest/gtest.h>
#include <string>
#include <vector>
#include "orbifold/analysis/surface_map.h"
#include "orbifold/core/progress.h"
#include "orbifold/embeddings/auto_marks.h"
#include "../test_support.h"

using namespace orb;

TEST(MapProgress, PointLocationIsItsOwnStage) {
  const WallpaperGroup& g = find_group("442");
  const TriMesh m = test::mesh_of(g.topology, 4);
  const std::vector<int> marks = suggest_marks(m, g);
  std::vector<std::string> out;
  ProgressOptions o;
  o.delay_s = 0;
  ProgressReporter rep(o, [&](const std::string& t) { out.push_back(t); });
  SurfaceMapResult r;
  {
    const ProgressScope scope(&rep);
    r = compute_surface_map(m, m, g, marks, marks);
  }
  ASSERT_EQ(r.status, MapStatus::Ok) << r.message;
  const std::vector<ProgressStage> st = rep.stages();
  std::vector<std::string> names;
  for (const ProgressStage& s : st) names.push_back(s.name);
  ASSERT_GE(names.size(), 5u);
  // The last three stages, in order, after the embeddings' (which end with "measure").
  const size_t n = names.size();
  EXPECT_EQ(names[n - 3], "locate a -> b");
  EXPECT_EQ(names[n - 2], "locate b -> a");
  EXPECT_EQ(names[n - 1], "map measures");
  EXPECT_EQ(names[n - 4], "measure");
  const std::string all = std::to_string(m.num_vertices());
  EXPECT_EQ(st[n - 3].detail, all + " of " + all + " vertices located");
  EXPECT_EQ(st[n - 2].detail, all + " of " + all + " vertices located");
  // One line per stage (not a terminal), the location lines among them.
  bool located = false;
  for (const std::string& line : out) located |= line.rfind("orbifold: locate a -> b ", 0) == 0;
  EXPECT_TRUE(located);
}
