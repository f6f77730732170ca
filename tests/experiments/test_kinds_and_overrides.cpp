// The experiment-kind registry and `--set` overrides.
#include <gtest/gtest.h>
#include <set>
#include "orbifold/core/errors.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/experiments/experiment.h"

using namespace orb;
using nlohmann::json;

namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(ExperimentKinds, RegistryNamesAreUniqueAndFound) {
  std::set<std::string> names;
  ASSERT_FALSE(experiment_kinds().empty());
  for (const auto& k : experiment_kinds()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_FALSE(k.description.empty()) << k.name;
    EXPECT_EQ(&find_experiment_kind(k.name), &k);
    // Every kind reports its own name once parsed (with the keys a kind has no default for).
    json cfg = {{"kind", k.name}};
    if (k.name == "sweep") cfg["inputs"] = "meshes/";  // a sweep has no default dataset
    EXPECT_EQ(k.parse(cfg, {})->kind(), k.name);
  }
  EXPECT_TRUE(names.count("embed"));
}

TEST(ExperimentKinds, DefaultIsEmbedAndUnknownKindListsTheKnownOnes) {
  EXPECT_EQ(parse_experiment(json::object(), {})->kind(), "embed");
  const std::string m = error_of([] { parse_experiment({{"kind", "refinment"}}, {"x.json", ""}); });
  EXPECT_NE(m.find("x.json: kind: unknown experiment kind 'refinment'"), std::string::npos) << m;
  for (const auto& k : experiment_kinds()) EXPECT_NE(m.find(k.name), std::string::npos) << m;
  EXPECT_NE(error_of([] { parse_experiment({{"kind", 3}}, {}); }).find("kind: expected a string"), std::string::npos);
  // The resolved config names its kind and parses back to the same kind.
  EXPECT_EQ(parse_experiment(json::object(), {})->resolved_json().at("kind"), "embed");
}

TEST(ExperimentOverrides, SetByPathWithTypedValues) {
  json j = {{"name", "d"}, {"outputs", {{"png", true}}}, {"runs", {{{"name", "a"}}, {{"name", "b"}, {"group", "333"}}}}};
  apply_override(j, "runs.0.weights=mvc");
  apply_override(j, "outputs.png=false");
  apply_override(j, "runs.1.group=442");     // stays the text "442"
  apply_override(j, "runs.1.marks=[1,2,3]");
  apply_override(j, "amg.strength=0.2");     // creates the object
  apply_override(j, "cg_tolerance=1e-9");
  apply_override(j, "mesh.params.subdivisions=2");
  EXPECT_EQ(j["runs"][0]["weights"], "mvc");
  EXPECT_EQ(j["outputs"]["png"], false);
  EXPECT_EQ(j["runs"][1]["group"], "442");
  EXPECT_EQ(j["runs"][1]["marks"], json::array({1, 2, 3}));
  EXPECT_EQ(j["amg"]["strength"], 0.2);
  EXPECT_EQ(j["cg_tolerance"], 1e-9);
  EXPECT_EQ(j["mesh"]["params"]["subdivisions"], 2);
  const ExperimentConfig c = parse_embed_experiment(j, {});
  EXPECT_EQ(c.runs[0].embed.weights, WeightType::MeanValue);
  EXPECT_EQ(c.runs[1].group, "442");
  EXPECT_FALSE(c.outputs.png);
  EXPECT_EQ(c.runs[0].embed.amg.strength, 0.2);
}

TEST(ExperimentOverrides, BadPathsAndValuesNameTheKey) {
  json j = {{"runs", {{{"name", "a"}}, {{"name", "b"}}}}, {"outputs", {{"png", true}}}};
  EXPECT_NE(error_of([&] { apply_override(j, "runs.2.weights=mvc"); }).find("runs has 2 entries"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_override(j, "runs.x.weights=mvc"); }).find("'x' is not an index"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_override(j, "outputs.png.x=1"); }).find("outputs.png is boolean"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_override(j, "weights"); }).find("expected key=value"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_override(j, "runs..x=1"); }).find("empty key"), std::string::npos);
  // Syntactically fine, but the experiment refuses the key or the value, naming it.
  json k = j;
  apply_override(k, "runs.1.wieghts=mvc");
  EXPECT_NE(error_of([&] { parse_experiment(k, {}); }).find("runs[1].wieghts: unknown key"), std::string::npos);
  k = j;
  apply_override(k, "runs.0.weights=mvx");
  EXPECT_NE(error_of([&] { parse_experiment(k, {}); }).find("runs[0].weights"), std::string::npos);
  k = j;
  apply_override(k, "outputs.png=yes");
  EXPECT_NE(error_of([&] { parse_experiment(k, {}); }).find("outputs.png: expected true or false"), std::string::npos);
}

}  // namespace
