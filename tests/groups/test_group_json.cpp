// Group JSON: expressions, round trip of every built-in group, strict errors, group files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "groups/group_test_util.h"
#include "test_helpers.h"
#include "orbifold/core/errors.h"
#include "orbifold/groups/group.h"
#include "orbifold/groups/group_json.h"
#include "orbifold/groups/verify.h"

namespace orb {
namespace {

using nlohmann::json;
using test::joined;
const double S3 = std::sqrt(3.0);

// ------------------------------------------------------------------ expressions

TEST(NumberExpression, Values) {
  EXPECT_EQ(eval_number_expression("sqrt(3)/2"), S3 / 2);
  EXPECT_EQ(eval_number_expression("-1/2"), -0.5);
  EXPECT_EQ(eval_number_expression(" 3 / 4 "), 0.75);
  EXPECT_EQ(eval_number_expression("-sqrt(3)/2"), -S3 / 2);
  EXPECT_EQ(eval_number_expression("3*sqrt(3)/2"), 3 * S3 / 2);
  EXPECT_DOUBLE_EQ(eval_number_expression("2*(1+pi)"), 2 * (1 + 3.14159265358979323846));
  EXPECT_EQ(eval_number_expression("1e-3"), 1e-3);
  EXPECT_EQ(eval_number_expression("2.5E2"), 250.0);
  EXPECT_EQ(eval_number_expression(".5"), 0.5);
  EXPECT_EQ(eval_number_expression("1-2-3"), -4.0);   // left associative
  EXPECT_EQ(eval_number_expression("8/4/2"), 1.0);
  EXPECT_EQ(eval_number_expression("1+2*3"), 7.0);    // precedence
  EXPECT_EQ(eval_number_expression("--2"), 2.0);
  EXPECT_EQ(eval_number_expression("sqrt(3)/2 - 1/2"), S3 / 2 - 0.5);
  EXPECT_EQ(eval_number_expression("sqrt( 2 * 2 )"), 2.0);
}

TEST(NumberExpression, Errors) {
  struct Bad {
    const char* text;
    const char* why;
  };
  for (const Bad& b : {Bad{"", "empty expression"}, Bad{"1/0", "division by zero"},
                       Bad{"sqrt(-1)", "sqrt of a negative number"}, Bad{"2*", "expected a number"},
                       Bad{"abc", "expected a number, 'pi', 'sqrt(' or '('"}, Bad{"1 2", "unexpected '2'"},
                       Bad{"(1", "expected ')'"}, Bad{"sqrt 3", "expected '(' after sqrt"},
                       Bad{"1e400", "number out of range"}, Bad{"1e300*1e300", "result is not finite"}, Bad{"0x10", "unexpected 'x'"}, Bad{"nan", "expected a number"}}) {
    try {
      eval_number_expression(b.text);
      ADD_FAILURE() << "accepted '" << b.text << "'";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(std::string("'") + b.text + "'"), std::string::npos) << m;
      EXPECT_NE(m.find(b.why), std::string::npos) << m;
      EXPECT_NE(m.find("at position"), std::string::npos) << m;
    }
  }
}

// ------------------------------------------------------------------ round trip

class JsonRoundTrip : public testing::TestWithParam<int> {};

TEST_P(JsonRoundTrip, ExportImportIsIdentity) {
  const WallpaperGroup& g = builtin_groups()[GetParam()];
  const json j = group_to_json(g);
  const WallpaperGroup h = group_from_json(j, "roundtrip");
  test::expect_same_group(g, h);
  EXPECT_EQ(group_to_json(h), j);
  // through text as well
  const WallpaperGroup k = group_from_json(json::parse(j.dump(2)), "roundtrip-text");
  test::expect_same_group(g, k);
  const GroupCheck c = verify_group(k);
  EXPECT_TRUE(c.ok) << joined(c.failures);
}

INSTANTIATE_TEST_SUITE_P(Builtin, JsonRoundTrip, testing::Range(0, 17), [](const testing::TestParamInfo<int>& i) {
  return builtin_groups()[i.param].iuc;
});

TEST(GroupJson, ExportWritesReadableExpressions) {
  const json j = group_to_json(find_group("333"));
  const json& t = j["tiles"][0];
  EXPECT_EQ(t["vertices"][1]["pos"], json::array({"1/2", "-sqrt(3)/2"}));
  EXPECT_EQ(t["sides"][1]["g"]["t"], json::array({"3/2", "sqrt(3)/2"}));
  EXPECT_EQ(t["sides"][0]["g"]["A"][0][0], "-1/2");
  EXPECT_EQ(t["sides"][2]["g"]["t"], json::array({"3/2", "-sqrt(3)/2"}));  // the twin's map, g^-1
  EXPECT_EQ(t["vertices"][2]["pos"], json::array({1, 0}));
  EXPECT_EQ(j["topology"], "sphere");
  EXPECT_EQ(j["roles"][0], (json{{"name", "c1"}, {"kind", "cone"}, {"order", 3}, {"mark_index", 0}}));
  EXPECT_EQ(group_to_json(find_group("pm"))["roles"][1]["boundary_loop"], 1);
  EXPECT_FALSE(group_to_json(find_group("pm"))["tiles"][0]["sides"][1].contains("twin"));  // mirror side
  EXPECT_EQ(group_to_json(find_group("xx"))["topology"], "klein bottle");
  // a value that is no simple expression is written as a plain number and read back exactly
  WallpaperGroup g = find_group("o");
  g.tiles[0].vertices[0].pos.x() = 0.1234567890123;
  const json k = group_to_json(g);
  EXPECT_TRUE(k["tiles"][0]["vertices"][0]["pos"][0].is_number_float());
  EXPECT_EQ(group_from_json(k, "").tiles[0].vertices[0].pos.x(), 0.1234567890123);
}

// ------------------------------------------------------------------ strict reading

std::string error_of(const json& j) {
  try {
    group_from_json(j, "test.json");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

json base442() { return group_to_json(find_group("442")); }

TEST(GroupJsonErrors, UnknownKeyNamesThePath) {
  json j = base442();
  j["tiles"][0]["sides"][2]["foo"] = 1;
  EXPECT_EQ(error_of(j), "test.json: tiles[0].sides[2].foo: unknown key (allowed here: kind, twin, g)");
  j = base442();
  j["colour"] = "red";
  EXPECT_NE(error_of(j).find("test.json: colour: unknown key"), std::string::npos) << error_of(j);
  j = base442();
  j["cut"]["loop"] = 1;
  EXPECT_NE(error_of(j).find("cut.loop: unknown key (allowed here: path, loops)"), std::string::npos) << error_of(j);
}

TEST(GroupJsonErrors, WrongTypeNamesThePath) {
  json j = base442();
  j["tiles"][0]["sides"][2]["g"]["A"] = "rotation";
  EXPECT_EQ(error_of(j), "test.json: tiles[0].sides[2].g.A: expected 2x2 array of numbers");
  j = base442();
  j["tiles"][0]["sides"][2]["g"]["A"][1] = json::array({0});
  EXPECT_EQ(error_of(j), "test.json: tiles[0].sides[2].g.A: expected 2x2 array of numbers");
  j = base442();
  j["tiles"][0]["sides"][2]["g"]["A"][0][1] = true;
  EXPECT_EQ(error_of(j), "test.json: tiles[0].sides[2].g.A: expected 2x2 array of numbers");
  j = base442();
  j["tiles"][0]["vertices"][1]["pos"] = json::array({1, 2, 3});
  EXPECT_EQ(error_of(j), "test.json: tiles[0].vertices[1].pos: expected an array of 2 numbers");
  j = base442();
  j["tiles"][0]["sides"][0]["twin"] = 1.5;
  EXPECT_EQ(error_of(j), "test.json: tiles[0].sides[0].twin: expected an integer, got number");
  j = base442();
  j["roles"][0]["order"] = "4";
  EXPECT_EQ(error_of(j), "test.json: roles[0].order: expected an integer, got string");
  j = base442();
  j["roles"] = json::object();
  EXPECT_EQ(error_of(j), "test.json: roles: expected an array of roles, got object");
  j = base442();
  j["iuc"] = 4;
  EXPECT_EQ(error_of(j), "test.json: iuc: expected a string, got number");
  EXPECT_EQ(error_of(json::array()), "test.json: (top level): expected an object, got array");
}

TEST(GroupJsonErrors, MissingKeyNamesThePath) {
  json j = base442();
  j["tiles"][0]["sides"][1].erase("twin");
  EXPECT_EQ(error_of(j), "test.json: tiles[0].sides[1].twin: missing required key");
  j = base442();
  j.erase("conway");
  EXPECT_EQ(error_of(j), "test.json: conway: missing required key");
  j = base442();
  j["tiles"][0]["sides"][3]["g"].erase("t");
  EXPECT_EQ(error_of(j), "test.json: tiles[0].sides[3].g.t: missing required key");
  j = base442();
  j["roles"][2].erase("kind");
  EXPECT_EQ(error_of(j), "test.json: roles[2].kind: missing required key");
}

TEST(GroupJsonErrors, BadValues) {
  json j = base442();
  j["tiles"][0]["vertices"][1]["pos"][0] = "sqrt(3";
  EXPECT_EQ(error_of(j), "test.json: tiles[0].vertices[1].pos[0]: cannot evaluate 'sqrt(3': expected ')' at position 7");
  j = base442();
  j["topology"] = "klein";
  EXPECT_NE(error_of(j).find("test.json: topology: unknown topology 'klein' (valid: "), std::string::npos) << error_of(j);
  j = base442();
  j["tiles"][0]["sides"][0]["kind"] = "glued";
  EXPECT_NE(error_of(j).find("tiles[0].sides[0].kind: unknown side kind 'glued' (valid: paired, mirror)"), std::string::npos);
  j = group_to_json(find_group("*442"));
  j["tiles"][0]["sides"][0]["twin"] = -1;
  EXPECT_EQ(error_of(j), "test.json: tiles[0].sides[0].twin: a mirror side has no twin");
  j = base442();
  j["tiles"][0]["lattice"] = json::array({json::array({2, 0})});
  EXPECT_EQ(error_of(j), "test.json: tiles[0].lattice: expected an array of 2 basis vectors (or empty)");
}

TEST(GroupJson, OptionalKeysAndExpressionStrings) {
  json j = base442();
  j.erase("description");
  j.erase("paper_type");
  j["tiles"][0].erase("pins");
  j["tiles"][0].erase("lattice");
  j["cut"].erase("loops");
  j["tiles"][0]["vertices"][2]["pos"] = json::array({"2/2", "sqrt(1)"});
  const WallpaperGroup g = group_from_json(j, "");
  EXPECT_EQ(g.paper_type, 0);
  EXPECT_TRUE(g.description.empty());
  EXPECT_TRUE(g.tiles[0].lattice.empty());
  EXPECT_EQ(g.tiles[0].vertices[2].pos, Eigen::Vector2d(1, 1));
  EXPECT_TRUE(verify_group(g).ok) << joined(verify_group(g).failures);
}

// ------------------------------------------------------------------ files

/// Writes `text` to `name` in the test's folder (removed with it).
std::string temp_file(const test::TempDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(GroupFile, HandWritten442AlternativeTilePasses) {
  const std::string path = std::string(ORB_SOURCE_DIR) + "/groups/data/442_alt_tile.json";
  const WallpaperGroup g = load_group_file(path);
  EXPECT_EQ(g.conway, "442");
  EXPECT_EQ(g.iuc, "p4");
  EXPECT_EQ(g.marks_string(), find_group("442").marks_string());
  ASSERT_EQ(g.tiles.size(), 1u);
  const Tile& t = g.tiles[0];
  EXPECT_EQ(t.name, "442-triangle");
  EXPECT_NEAR(t.area(), find_group("442").tiles[0].area(), 1e-12);  // a fundamental domain again
  EXPECT_EQ(t.vertices[1].pos, Eigen::Vector2d(S3 / 2, 0.5));
  // genuinely a different tile: a triangle with a straight angle at the half-turn centre
  EXPECT_NE(t.vertices[1].pos, find_group("442").tiles[0].vertices[1].pos);
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(c.ok) << joined(c.failures);
}

TEST(GroupFile, FailingGroupIsRejectedWithItsFailures) {
  const test::TempDir dir("orb_group_json");
  json j = base442();
  j["tiles"][0]["sides"][1]["g"] = json{{"A", {{0, -1}, {1, 0}}}, {"t", {2, 0}}};  // +90 about (1,1)
  j["tiles"][0]["sides"][2]["g"] = json{{"A", {{0, 1}, {-1, 0}}}, {"t", {0, 2}}};
  const std::string path = temp_file(dir, "orb_bad_442.json", j.dump());
  try {
    load_group_file(path);
    FAIL();
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path + ": group 442 (p4) fails verification: "), std::string::npos) << m;
    EXPECT_NE(m.find("side 1 -> 2: g maps endpoint (1,0) to (2,1), expected (0,1)"), std::string::npos) << m;
  }
}

TEST(GroupFile, BadJsonAndMissingFile) {
  const test::TempDir dir("orb_group_json");
  const std::string path = temp_file(dir, "orb_broken.json", "{\"iuc\": \"p4\",\n \"conway\": }");
  try {
    load_group_file(path);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": invalid JSON (byte "), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_group_file(dir / "orb_no_such_group.json"), IOError);
  // group_from_json errors carry the file name
  const std::string p2 = temp_file(dir, "orb_unknown_key.json", "{\"iuc\": \"p4\", \"colour\": 1}");
  try {
    load_group_file(p2);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(p2 + ": colour: unknown key"), std::string::npos) << e.what();
  }
}

TEST(GroupFile, ExportedBuiltinLoadsAgain) {
  const test::TempDir dir("orb_group_json");
  const std::string path = temp_file(dir, "orb_export_22x.json", group_to_json(find_group("22x")).dump(2));
  const WallpaperGroup g = load_group_file(path);
  test::expect_same_group(find_group("22x"), g);
}

}  // namespace
}  // namespace orb
