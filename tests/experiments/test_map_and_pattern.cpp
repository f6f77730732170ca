// Kinds "map" and "pattern" and their verbs: the files the issue asks for, read back and checked
// against the mathematics (locations reproduce the images, the texture is group invariant).
#include <gtest/gtest.h>
#include <fstream>
#include <sstream>
#include "orbifold/analysis/symmetric_pattern.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/experiments/experiment.h"
#include "orbifold/experiments/pattern_outputs.h"
#include "../test_helpers.h"

namespace fs = std::filesystem;
using orb::test::run_cli;
using orb::test::shell_quote;
using nlohmann::json;
using namespace orb;

namespace {

json read_json(const std::string& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  return json::parse(in);
}

std::vector<std::string> lines_of(const std::string& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(MapKind, WritesLocationsThatReproduceTheMovedMesh) {
  const test::TempDir t("orb_map_kind");
  const TriMesh a = make_icosphere(3, 0.1, 1), b = make_bumpy_blob(3, 0.3, 2);
  write_mesh(t / "a.obj", a);
  write_mesh(t / "b.obj", b);
  const json j = {{"kind", "map"},
                  {"outputs", {{"image_width", 600}}},
                  {"maps", {{{"name", "ab"}, {"a", {{"file", "a.obj"}}}, {"b", {{"file", "b.obj"}}}, {"group", "442"}},
                            {{"name", "bad"}, {"a", {{"file", "a.obj"}}}, {"b", {{"file", "b.obj"}}}, {"group", "442"},
                             {"marks_a", {0, 1}}}}}};
  auto e = parse_experiment(j, {"m.json", t / ""});
  EXPECT_EQ(e->kind(), "map");
  EXPECT_EQ(parse_experiment(e->resolved_json(), {"m.json", t / ""})->resolved_json(), e->resolved_json());
  const ExperimentSummary s = run_experiment(*e, t / "out", {false, false});
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.runs[0].status, "ok") << s.runs[0].message;
  EXPECT_EQ(s.runs[1].exit_code, 2);  // two marks for 442 on A, three on B
  const json sum = read_json(t / "out/ab/summary.json");
  EXPECT_EQ(sum.at("a_to_b").at("located_exactly_once").get<int>(), a.num_vertices());
  EXPECT_EQ(sum.at("b_to_a").at("located_exactly_once").get<int>(), b.num_vertices());
  EXPECT_LT(sum.at("marks").at("max_error").get<double>(), 1e-9);
  EXPECT_TRUE(fs::exists(t / "out/ab/transfer.png"));
  // a_to_b.txt: face and barycentric coordinates on B; they reproduce a_to_b.obj's positions.
  const std::vector<std::string> loc = lines_of(t / "out/ab/a_to_b.txt");
  ASSERT_EQ(static_cast<int>(loc.size()), a.num_vertices());
  const TriMesh moved = read_mesh(t / "out/ab/a_to_b.obj");
  ASSERT_EQ(moved.num_vertices(), a.num_vertices());
  ASSERT_EQ(moved.num_faces(), a.num_faces());
  for (int v = 0; v < a.num_vertices(); ++v) {
    std::istringstream in(loc[static_cast<size_t>(v)]);
    int f;
    double l0, l1, l2;
    ASSERT_TRUE(static_cast<bool>(in >> f >> l0 >> l1 >> l2));
    ASSERT_GE(f, 0);
    ASSERT_LT(f, b.num_faces());
    EXPECT_NEAR(l0 + l1 + l2, 1.0, 1e-12);
    const Eigen::RowVector3d x = l0 * b.V.row(b.F(f, 0)) + l1 * b.V.row(b.F(f, 1)) + l2 * b.V.row(b.F(f, 2));
    EXPECT_LT((x - moved.V.row(v)).norm(), 1e-9);
  }
  EXPECT_EQ(static_cast<int>(lines_of(t / "out/ab/b_to_a.txt").size()), b.num_vertices());
  // Without maps there is nothing to run.
  auto empty = parse_experiment({{"kind", "map"}}, {"m.json", t / ""});
  EXPECT_THROW(run_experiment(*empty, t / "out2", {false, false}), ConfigError);
  EXPECT_THROW(parse_experiment({{"kind", "map"}, {"maps", {{{"a", {{"file", "a.obj"}}}}}}}, {"m.json", t / ""}), ConfigError);
}

TEST(MapVerb, IdentityOnTheSameMeshAndBadMarksExit2) {
  const test::TempDir t("orb_map_verb");
  const TriMesh a = make_bumpy_blob(2, 0.3, 4);
  write_mesh(t / "a.obj", a);
  ASSERT_EQ(run_cli("map " + shell_quote(t / "a.obj") + " " + shell_quote(t / "a.obj") +
                        " --group 442 --cones-a 0,5,9 --cones-b 0,5,9 --no-png --out " + shell_quote(t / "o"),
                    t / "err"),
            0);
  const json sum = read_json(t / "o/summary.json");
  EXPECT_EQ(sum.at("status"), "ok");
  EXPECT_LT(sum.at("round_trip").at("a_b_a").at("max").get<double>(), 1e-9);
  const TriMesh moved = read_mesh(t / "o/a_to_b.obj");
  EXPECT_LT((moved.V - a.V).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_EQ(run_cli("map " + shell_quote(t / "a.obj") + " " + shell_quote(t / "a.obj") +
                        " --group 442 --cones-a 0,5 --cones-b 0,5,9 --out " + shell_quote(t / "o2"),
                    t / "err"),
            2);
  EXPECT_FALSE(fs::exists(t / "o2"));
}

TEST(PatternKind, TexturedObjAndAnInvariantTexture) {
  const test::TempDir t("orb_pattern_kind");
  write_mesh(t / "m.obj", make_bumpy_blob(3, 0.3, 1));
  const json j = {{"kind", "pattern"},
                  {"mesh", {{"file", "m.obj"}}},
                  {"texture_size", 128},
                  {"outputs", {{"image_width", 300}}},
                  {"patterns", {{{"name", "sq"}, {"group", "442"}, {"pattern", "squares"}, {"scale", 2}},
                                {{"name", "hex"}, {"group", "632"}, {"pattern", "hexagons"}, {"scale", 2}}}}};
  auto e = parse_experiment(j, {"p.json", t / ""});
  EXPECT_EQ(parse_experiment(e->resolved_json(), {"p.json", t / ""})->resolved_json(), e->resolved_json());
  const ExperimentSummary s = run_experiment(*e, t / "out", {false, false});
  ASSERT_EQ(s.runs.size(), 2u);
  for (const char* name : {"sq", "hex"}) {
    const std::string d = t / (std::string("out/") + name);
    for (const char* f : {"pattern.obj", "pattern.mtl", "texture.png", "render.png", "summary.json"})
      EXPECT_TRUE(fs::exists(d + "/" + f)) << d << "/" << f;
    const json sum = read_json(d + "/summary.json");
    EXPECT_EQ(sum.at("status"), "ok");
    EXPECT_LT(sum.at("invariance").at("pattern_max_difference").get<double>(), 1e-9) << name;
    EXPECT_LT(sum.at("invariance").at("texture_mean_difference").get<double>(), 0.05) << name;
    const Image tex = read_png(d + "/texture.png");
    EXPECT_EQ(tex.width, 128);
    // One texture coordinate per cut vertex, one face per mesh face.
    std::ifstream in(d + "/pattern.obj");
    int v = 0, vt = 0, f = 0;
    for (std::string l; std::getline(in, l);) {
      if (l.rfind("v ", 0) == 0) ++v;
      if (l.rfind("vt ", 0) == 0) ++vt;
      if (l.rfind("f ", 0) == 0) ++f;
    }
    EXPECT_EQ(v, vt);
    EXPECT_EQ(f, 2 * 642 - 4);
  }
  EXPECT_THROW(parse_experiment({{"kind", "pattern"}, {"pattern", "zigzag"}}, {"p.json", t / ""}), ConfigError);
  EXPECT_THROW(parse_experiment({{"kind", "pattern"}, {"patterns", {{{"scale", 0}}}}}, {"p.json", t / ""}), ConfigError);
}

TEST(QuadsKind, WritesAClosedQuadMeshThatReadsBack) {
  const test::TempDir t("orb_quads_kind");
  write_mesh(t / "m.obj", make_bumpy_blob(3, 0.3, 6));
  const json j = {{"kind", "quads"}, {"mesh", {{"file", "m.obj"}}},
                  {"runs", {{{"name", "q2222"}, {"group", "2222"}, {"resolution", 4}},
                            {{"name", "q333"}, {"group", "333"}, {"resolution", 4}}}}};
  auto e = parse_experiment(j, {"q.json", t / ""});
  EXPECT_EQ(parse_experiment(e->resolved_json(), {"q.json", t / ""})->resolved_json(), e->resolved_json());
  const ExperimentSummary s = run_experiment(*e, t / "out", {false, false});
  ASSERT_EQ(s.runs.size(), 2u);
  EXPECT_EQ(s.runs[0].status, "ok") << s.runs[0].message;
  EXPECT_EQ(s.runs[1].exit_code, 2);  // 333 has no square grid
  const json sum = read_json(t / "out/q2222/summary.json");
  EXPECT_EQ(sum.at("quads").at("euler_characteristic").get<int>(), 2);
  EXPECT_TRUE(fs::exists(t / "out/q2222/quads.png"));
  const PolyMesh p = read_poly_mesh(t / "out/q2222/quads.obj");
  ASSERT_EQ(p.num_faces(), sum.at("quads").at("quads").get<int>());
  for (int f = 0; f < p.num_faces(); ++f) ASSERT_EQ(p.face_size(f), 4);
  EXPECT_EQ(p.V.rows(), sum.at("quads").at("vertices").get<int>());
  EXPECT_EQ(p.num_faces(), 2 * 16);  // the 2222 tile has area 2: 2 N^2 cells
}
