// Every enum <-> name table of the libraries (core/name_table.h), over every value: the names
// are unique and non-empty, name -> value -> name round-trips, all_values lists the table in
// order, an unknown name is an InputError naming the table and every valid name; and no public
// header declares an enum without a table here.
#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include "orbifold/analysis/cetm_options.h"
#include "orbifold/analysis/distortion_measures.h"
#include "orbifold/analysis/render3d.h"
#include "orbifold/analysis/symmetric_pattern.h"
#include "orbifold/core/linear_solver.h"
#include "orbifold/core/name_table.h"
#include "orbifold/core/orient2d.h"
#include "orbifold/core/report.h"
#include "orbifold/core/sparse_solve.h"
#include "orbifold/core/subdivision.h"
#include "orbifold/core/weights.h"
#include "orbifold/embeddings/orbifold_cut.h"
#include "orbifold/embeddings/parameterization.h"
#include "orbifold/embeddings/shape_fix.h"
#include "orbifold/embeddings/tutte_fixed_boundary.h"
#include "orbifold/groups/group.h"
#include "test_helpers.h"

using namespace orb;
namespace fs = std::filesystem;

namespace {

/// Checks the table of E; `parse` is the enum's public *_from_string (nullptr if it has none).
template <class E>
void check_table(std::set<std::string>& checked, const std::string& enum_name, E (*parse)(const std::string&)) {
  SCOPED_TRACE(enum_name);
  checked.insert(enum_name.substr(enum_name.rfind(':') + 1));
  const NameTable<E>& t = name_table<E>();
  ASSERT_GT(t.size(), 0u);
  EXPECT_GT(std::string(t.what()).size(), 0u);
  std::set<std::string> names;
  std::set<int> values;
  std::vector<E> in_order;
  for (const NameEntry<E>& e : t) {
    const std::string n = e.name;
    EXPECT_FALSE(n.empty());
    EXPECT_TRUE(names.insert(n).second) << "duplicate name " << n;
    EXPECT_TRUE(values.insert(static_cast<int>(e.value)).second) << "value listed twice: " << n;
    EXPECT_EQ(to_string(e.value), n);  // the public to_string is the table's
    EXPECT_EQ(std::string(name_of(e.value)), n);
    EXPECT_EQ(value_of<E>(n), e.value);
    if (parse) EXPECT_EQ(parse(n), e.value);
    in_order.push_back(e.value);
  }
  EXPECT_EQ(all_values<E>(), in_order);
  const std::string bad = "no-such-" + enum_name;
  const std::string err = test::message_of<InputError>([&] { value_of<E>(bad); });
  EXPECT_NE(err.find(std::string("unknown ") + t.what() + " '" + bad + "'"), std::string::npos) << err;
  EXPECT_NE(err.find("(valid: " + t.names() + ")"), std::string::npos) << err;
  for (const std::string& n : names) EXPECT_NE(err.find(n), std::string::npos) << err;
  if (parse) EXPECT_EQ(test::message_of<InputError>([&] { parse(bad); }), err);
}

/// Checks every table; returns the enum names checked.
std::set<std::string> check_every_table() {
  std::set<std::string> c;
  check_table<WeightType>(c, "WeightType", nullptr);  // its parser also takes aliases, checked below
  check_table<NegativeWeightPolicy>(c, "NegativeWeightPolicy", negative_policy_from_string);
  check_table<LinearSolver>(c, "LinearSolver", linear_solver_from_string);
  check_table<Ordering>(c, "Ordering", ordering_from_string);
  check_table<LinearSystem::Form>(c, "LinearSystem::Form", nullptr);
  check_table<TriangleOrientation>(c, "TriangleOrientation", nullptr);
  check_table<SurfaceType>(c, "SurfaceType", surface_type_from_string);
  check_table<RoleKind>(c, "RoleKind", role_kind_from_string);
  check_table<SideKind>(c, "SideKind", side_kind_from_string);
  check_table<ShapeFix>(c, "ShapeFix", shape_fix_from_string);
  check_table<ShapeFixWeights>(c, "ShapeFixWeights", shape_fix_weights_from_string);
  check_table<BoundaryShape>(c, "BoundaryShape", boundary_shape_from_string);
  check_table<MapStatus>(c, "MapStatus", nullptr);
  check_table<UpAxis>(c, "UpAxis", up_axis_from_string);
  check_table<VertexKind>(c, "VertexKind", nullptr);
  check_table<PatternKind>(c, "PatternKind", pattern_kind_from_string);
  check_table<Subdivision>(c, "Subdivision", subdivision_from_string);
  check_table<CetmMinimizer>(c, "CetmMinimizer", cetm_minimizer_from_string);
  return c;
}

}  // namespace

TEST(NameTables, EveryTableOverEveryValue) {
  EXPECT_EQ(check_every_table().size(), 18u);

  // The public list functions are the tables.
  EXPECT_EQ(all_weight_types(), all_values<WeightType>());
  EXPECT_EQ(all_linear_solvers(), all_values<LinearSolver>());
  EXPECT_EQ(all_role_kinds(), all_values<RoleKind>());
  EXPECT_EQ(all_map_statuses(), all_values<MapStatus>());
  EXPECT_EQ(all_subdivisions(), all_values<Subdivision>());
  EXPECT_EQ(all_cetm_minimizers(), all_values<CetmMinimizer>());
  // Weights: the table's names plus the aliases; an unknown name lists the table.
  for (WeightType w : all_weight_types()) EXPECT_EQ(weight_type_from_string(to_string(w)), w);
  EXPECT_EQ(weight_type_from_string("cotangent"), WeightType::Cotan);
  EXPECT_EQ(weight_type_from_string("mean-value"), WeightType::MeanValue);
  const std::string err = test::message_of<InputError>([] { weight_type_from_string("harmonic"); });
  EXPECT_NE(err.find("unknown weights 'harmonic' (valid: uniform, cotan, mvc)"), std::string::npos) << err;
}

TEST(NameTables, MissingValueIsABug) {
  // A value outside the table is an internal error naming the table, never a crash or "".
  const std::string err =
      test::message_of<InternalError>([] { name_of(static_cast<ShapeFixWeights>(97)); });
  EXPECT_NE(err.find("shape-fix weights"), std::string::npos) << err;
}

TEST(NameTables, EveryPublicEnumHasACheckedTable) {
  // Every `enum class X` of a library header must have a table checked above.
  const std::set<std::string> checked = check_every_table();
  const std::regex decl(R"(enum\s+class\s+(\w+))");
  int headers = 0;
  for (const char* layer : {"core", "groups", "embeddings", "analysis", "experiments"}) {
    const fs::path inc = fs::path(ORB_SOURCE_DIR) / layer / "include";
    if (!fs::exists(inc)) continue;
    for (const auto& e : fs::recursive_directory_iterator(inc)) {
      if (e.path().extension() != ".h") continue;
      ++headers;
      std::ifstream in(e.path());
      std::stringstream ss;
      ss << in.rdbuf();
      const std::string text = ss.str();
      for (std::sregex_iterator it(text.begin(), text.end(), decl), end; it != end; ++it)
        EXPECT_TRUE(checked.count((*it)[1])) << e.path().filename() << ": enum " << (*it)[1]
                                                      << " has no name table checked in test_name_tables.cpp";
    }
  }
  EXPECT_GT(headers, 20);
}
