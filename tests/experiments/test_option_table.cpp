// The option tables drive JSON, validation, resolved config, CLI flags and the README: checked
// over every entry (and every value of every enum entry).
#include <gtest/gtest.h>
#include <fstream>
#include <sstream>
#include "orbifold/core/errors.h"
#include "orbifold/experiments/embed_experiment.h"
#include "orbifold/embeddings/option_table.h"
#include "option_samples.h"

using namespace orb;
using nlohmann::json;

using namespace orb::test;
namespace {

/// A value of the wrong type for the entry.
template <class T>
json bad_value(const OptionSpec<T>& s) {
  if (s.type == "bool") return 3;
  if (s.type == "integer") return 1.5;
  if (s.type == "number") return "many";
  if (s.type == "2x2 matrix") return json::array({1, 2});
  return "no-such-value";
}

template <class T>
void check_table(const std::vector<OptionSpec<T>>& table, const std::string& name) {
  std::set<std::string> keys, flags;
  for (const auto& s : table) {
    SCOPED_TRACE(name + " " + s.key);
    EXPECT_TRUE(keys.insert(s.key).second) << "duplicate key";
    EXPECT_TRUE(flags.insert(s.first_flag()).second) << "duplicate flag";
    EXPECT_EQ(s.first_flag().rfind("--", 0), 0u);
    EXPECT_FALSE(s.help.empty());
    ASSERT_TRUE(s.read && s.write);
    EXPECT_EQ(s.is_flag(), s.type == "bool");
    if (s.is_flag()) {
      // A "--no-x" flag turns off an option that is on by default, "--x" turns on one that is off.
      const bool off = s.first_flag().rfind("--no-", 0) == 0;
      EXPECT_EQ(s.write(T{}), nlohmann::json(off)) << s.first_flag();
    }
    for (const json& v : sample_values(s)) {
      // JSON -> options -> JSON.
      T o;
      json j = json::object();
      json_set_key(j, s.key, v);
      read_options(table, j, "x", o);
      EXPECT_EQ(s.write(o), v) << v.dump();
      EXPECT_EQ(*json_at_key(write_options(table, o), s.key), v);
      // Only this entry changed.
      for (const auto& other : table)
        if (other.key != s.key) EXPECT_EQ(other.write(o), other.write(T{})) << other.key;
      // CLI text -> the same value.
      if (!s.is_flag()) {
        T c;
        s.read(s.parse_text(text_of(v)), c);
        EXPECT_EQ(s.write(c), v) << "from CLI text " << text_of(v);
      }
    }
    // A bad value names the key with its path.
    T o;
    json j = json::object();
    json_set_key(j, s.key, bad_value(s));
    try {
      read_options(table, j, "runs[3]", o);
      ADD_FAILURE() << "accepted " << bad_value(s).dump();
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("runs[3]." + s.key + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(OptionTable, EveryRunOptionRoundTripsAndNamesItsKey) { check_table(run_option_table(), "run"); }
TEST(OptionTable, EveryOutputOptionRoundTripsAndNamesItsKey) { check_table(output_option_table(), "outputs"); }

TEST(OptionTable, WritesEveryEmbedOptionsField) {
  // Each field of EmbedOptions and AmgOptions has its entry: changing any field changes the
  // written JSON (a field missing from the table would leave it equal).
  const json d = write_options(run_option_table(), EmbedOptions{});
  std::vector<std::function<void(EmbedOptions&)>> changes = {
      [](EmbedOptions& o) { o.weights = WeightType::Uniform; },
      [](EmbedOptions& o) { o.negative_weights = NegativeWeightPolicy::Floor; },
      [](EmbedOptions& o) { o.flip_fallback = false; },
      [](EmbedOptions& o) { o.solver = LinearSolver::ConjugateGradient; },
      [](EmbedOptions& o) { o.shape_fix = false; },
      [](EmbedOptions& o) { o.shape_fix_weights = ShapeFixWeights::Uniform; },
      [](EmbedOptions& o) { o.max_residual = 1e-3; },
      [](EmbedOptions& o) { o.cg_tolerance = 1e-6; },
      [](EmbedOptions& o) { o.amg_min_unknowns = 5; },
      [](EmbedOptions& o) { o.amg.strength = 0.2; },
      [](EmbedOptions& o) { o.amg.coarse_size = 100; },
      [](EmbedOptions& o) { o.amg.max_levels = 3; },
      [](EmbedOptions& o) { o.amg.jacobi_omega = 0.5; },
      [](EmbedOptions& o) { o.amg.sweeps = 2; },
      [](EmbedOptions& o) { o.amg.smoother_blocks = 4; },
      [](EmbedOptions& o) { o.split_boundary_chords = false; },
      [](EmbedOptions& o) { o.decouple = false; },
      [](EmbedOptions& o) { o.ordering = Ordering::AMD; },
      [](EmbedOptions& o) { o.memory_budget_mb = 10; },
      [](EmbedOptions& o) { o.cut_seed = 7; },
      [](EmbedOptions& o) { o.conditioning = true; },
      [](EmbedOptions& o) { o.tile_shape(1, 1) = 2; },
  };
  EXPECT_EQ(changes.size(), run_option_table().size()) << "a new option needs its line here and in the table";
  for (size_t i = 0; i < changes.size(); ++i) {
    EmbedOptions o;
    changes[i](o);
    EXPECT_NE(write_options(run_option_table(), o), d) << "change " << i << " is not in the table";
  }
}

TEST(OptionTable, ResolvedConfigListsEveryOptionOfEveryRun) {
  const json j = {{"cg_tolerance", 1e-10},
                  {"runs", {{{"name", "a"}}, {{"name", "b"}, {"amg", {{"sweeps", 3}}}, {"decouple", false}}}}};
  const ExperimentConfig c = parse_embed_experiment(j, {});
  const json r = resolved_json(c);
  for (const auto& run : r.at("runs"))
    for (const auto& s : run_option_table()) EXPECT_NE(json_at_key(run, s.key), nullptr) << s.key;
  for (const auto& s : output_option_table()) EXPECT_NE(json_at_key(r.at("outputs"), s.key), nullptr) << s.key;
  EXPECT_EQ(r["runs"][0]["cg_tolerance"], 1e-10);  // the top-level default reaches every run
  EXPECT_EQ(r["runs"][1]["amg"]["sweeps"], 3);
  EXPECT_EQ(r["runs"][1]["decouple"], false);
  EXPECT_EQ(r["runs"][0]["decouple"], true);
  // And it parses back to itself.
  EXPECT_EQ(resolved_json(parse_embed_experiment(r, {})), r);
}

TEST(OptionTable, UnknownNestedKeysNameTheirPath) {
  auto msg = [](const json& j) {
    try {
      parse_embed_experiment(j, {});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(msg({{"runs", {{{"amg", {{"sweep", 2}}}}}}}).find("runs[0].amg.sweep: unknown key"), std::string::npos);
  EXPECT_NE(msg({{"amg", 3}}).find("amg: expected an object"), std::string::npos);
  EXPECT_NE(msg({{"runs", {{{"amg", {{"sweeps", -1}}}}}}}).find("sweeps"), std::string::npos);
  EXPECT_NE(msg({{"outputs", {{"svg_face_budget", -1}}}}).find("svg_face_budget"), std::string::npos);
}

TEST(OptionTable, ReadmeListsEveryOption) {
  std::ifstream in(std::string(ORB_SOURCE_DIR) + "/README.md");
  ASSERT_TRUE(in) << "README.md";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string readme = ss.str();
  for (const auto& s : run_option_table()) {
    EXPECT_NE(readme.find("`" + s.key + "`"), std::string::npos) << "README does not list run option `" << s.key << "`";
    EXPECT_NE(readme.find(s.first_flag()), std::string::npos) << "README does not list flag " << s.first_flag();
  }
  for (const auto& s : output_option_table())
    EXPECT_NE(readme.find("`outputs." + s.key + "`"), std::string::npos) << "README does not list `outputs." << s.key << "`";
}

}  // namespace

