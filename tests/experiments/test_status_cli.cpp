// The map status through the CLI: collapsed faces are a warning (exit 0, one stderr line naming the
// region and the hint, summary.json's status and findings), an extreme tile shape is refused
// before any work (exit 2, no output folder).
#include <gtest/gtest.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include "mesh_fixtures.h"
#include "orbifold/core/io.h"
#include "test_helpers.h"

using nlohmann::json;
namespace fs = std::filesystem;
using orb::test::run_cli;
using orb::test::shell_quote;

namespace {

}  // namespace

// Issue 10.4 through the CLI (before: "0 flipped and N degenerate faces: not a bijective map", exit 4).
TEST(StatusCli, CollapsedProtrusionIsAWarningWithExitZero) {
  const orb::test::TempDir t("orb_status");
  orb::write_obj(t / "capsule.obj", orb::test::capsule(32));
  std::string err;
  const int code = run_cli("embed " + shell_quote(t / "capsule.obj") +
                               " --group 442 --cones 24,28,32 --no-png --no-svg --out " + shell_quote(t / "out"),
                           t / "err", &err);
  EXPECT_EQ(code, 0) << err;
  EXPECT_NE(err.find("orbifold: warning (collapsed-faces): "), std::string::npos) << err;
  EXPECT_NE(err.find("--cones auto"), std::string::npos) << err;
  EXPECT_NE(err.find("nearest mark"), std::string::npos) << err;
  std::ifstream in(t / "out/summary.json");
  ASSERT_TRUE(in.good());
  const json s = json::parse(in);
  EXPECT_EQ(s.at("status"), "collapsed-faces");
  EXPECT_EQ(s.at("usable"), true);
  EXPECT_EQ(s.at("flipped_faces"), 0);
  EXPECT_GT(s.at("collapsed_faces").get<int>(), 0);
  const json& f = s.at("findings").at(0);
  EXPECT_EQ(f.at("kind"), "collapsed-faces");
  EXPECT_EQ(f.at("faces"), s.at("collapsed_faces"));
  const json& reg = f.at("regions").at(0);
  EXPECT_GT(reg.at("box").at("min").at(2).get<double>(), 15.0) << "the far half of the tube";
  EXPECT_GE(reg.at("nearest_mark").at("mark").get<int>(), 0);
  EXPECT_EQ(s.at("message"), f.at("message"));
}

// Issue 10.9 (before: non-finite UVs, "picture: uv row 0 is not finite", exit 2 from the writer).
TEST(StatusCli, ExtremeTileShapeIsRefusedBeforeAnyWork) {
  const orb::test::TempDir t("orb_status");
  orb::write_obj(t / "ico.obj", orb::make_icosphere(2));
  std::string err;
  EXPECT_EQ(run_cli("embed " + shell_quote(t / "ico.obj") + " --group 2222 --tile-shape 1e10,0,0,1e-10 --out " +
                        shell_quote(t / "o"),
                    t / "err", &err),
            2);
  EXPECT_NE(err.find("tile_shape stretches the tile by 1e+20"), std::string::npos) << err;
  EXPECT_EQ(err.find('\n'), err.size() - 1) << "one line: " << err;
  EXPECT_FALSE(fs::exists(t / "o"));
}
