// `orbifold cetm`: CETM beside the orbifold embedding on the same cut disk, from the command line.
#include <gtest/gtest.h>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/core/uv_obj.h"
#include "test_helpers.h"

using namespace orb;

using orb::test::run_cli;

TEST(CetmCli, WritesBothMapsOnTheSameCutAndTheComparison) {
  test::TempDir dir("orb_cetm_cli");
  const TriMesh m = make_bumpy_blob(3, 0.3, 2);
  write_obj(dir / "blob.obj", m);
  std::string err;
  ASSERT_EQ(run_cli("cetm " + (dir / "blob.obj") + " --group 442 --out " + (dir / "out"), dir / "err.txt", &err), 0)
      << err;
  std::ifstream in(dir / "out/summary.json");
  const nlohmann::json s = nlohmann::json::parse(in);
  EXPECT_TRUE(s["cetm"]["cetm"]["converged"].get<bool>());
  EXPECT_LE(s["cetm"]["cetm"]["max_angle_error"].get<double>(), 1e-10);
  EXPECT_EQ(s["cetm"]["status"], "ok");
  EXPECT_EQ(s["orbifold"]["status"], "ok");
  EXPECT_GE(s["cetm"]["distortion"]["area_weighted_mean"].get<double>(), 1.0);
  // Both layouts are of the same cut disk: the same faces over the same cut vertices.
  const UvObj c = read_uv_obj(dir / "out/cetm/embedding.obj");
  const UvObj o = read_uv_obj(dir / "out/orbifold/embedding.obj");
  EXPECT_EQ(c.F, o.F);
  EXPECT_EQ(c.F.rows(), m.num_faces());
  std::ifstream csv(dir / "out/compare.csv");
  std::string header, l1, l2;
  std::getline(csv, header);
  std::getline(csv, l1);
  std::getline(csv, l2);
  EXPECT_EQ(header.rfind("method,status,seconds,iterations,mean_K", 0), 0u) << header;
  EXPECT_EQ(l1.rfind("orbifold,ok,", 0), 0u) << l1;
  EXPECT_EQ(l2.rfind("cetm-newton,ok,", 0), 0u) << l2;
}

TEST(CetmCli, BadSolverAndUnsupportedGroupAreExit2WithoutOutput) {
  test::TempDir dir("orb_cetm_cli_bad");
  write_obj(dir / "blob.obj", make_bumpy_blob(2, 0.3, 1));
  std::string err;
  EXPECT_EQ(run_cli("cetm " + (dir / "blob.obj") + " --cetm-solver lbfgs --out " + (dir / "o1"), dir / "e", &err), 2);
  EXPECT_NE(err.find("lbfgs"), std::string::npos) << err;
  EXPECT_EQ(run_cli("cetm " + (dir / "blob.obj") + " --group xx --out " + (dir / "o2"), dir / "e", &err), 2);
  EXPECT_NE(err.find("glide"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(dir / "o1"));
  EXPECT_FALSE(std::filesystem::exists(dir / "o2"));
}
