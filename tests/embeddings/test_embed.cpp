// Orbifold-Tutte embeddings: the mathematics of the result, per group and weight type.
#include <gtest/gtest.h>
#include <set>
#include "orbifold/core/report.h"
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "test_support.h"

using namespace orb;

namespace {

// Every kit group (built-in table, groups/data/*.json, registered groups) x every mesh family of
// its topology (test/group_fixtures.h) x every weight type: no group is named here.
class EmbedInvariants : public testing::TestWithParam<test::GroupCase> {};

TEST_P(EmbedInvariants, GeneratedMeshSatisfiesEveryEquationFamily) {
  const test::GroupCase& c = GetParam();
  ASSERT_TRUE(c.group.group) << c.group.label << ": " << c.group.load_error;
  const test::MeshFamily* fam = test::find_family(c.family);
  ASSERT_TRUE(fam) << c.group.label << ": no mesh family of topology " << to_string(c.group.group->topology)
                   << " in tests/group_fixtures.h";
  const WallpaperGroup& g = *c.group.group;
  const TriMesh m = fam->make(7);
  const auto marks = suggest_marks(m, g);
  ASSERT_EQ(marks.size(), g.marks().size());
  EmbedOptions opt;
  opt.weights = c.weights;
  const EmbedResult r = embed(m, g, marks, opt);
  if (fam->boundary_chords) EXPECT_GT(r.added_vertices, 0) << "the chord splitter did not run";
  test::InvariantTolerances tol;
  // Positive weights (uniform, mean-value) guarantee a bijection; cotan weights need not.
  tol.expect_no_flips = c.weights != WeightType::Cotan;
  test::expect_orbifold_invariants(m, g, r, c.weights, tol);
  if (tol.expect_no_flips) EXPECT_EQ(r.status, EmbedStatus::Ok) << r.message;
  EXPECT_LT(r.residuals.harmonic, 1e-9);
  EXPECT_LT(r.residuals.twin, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Table, EmbedInvariants, testing::ValuesIn(test::group_cases()),
                         [](const testing::TestParamInfo<test::GroupCase>& i) { return test::case_name(i.param); });

// The matrix is derived from the table: its size is the sum over the groups of (families of the
// group's topology) x (weight types), and every group has at least one family.
TEST(EmbedInvariantsMatrix, CoversEveryGroupOnEveryFamilyOfItsTopology) {
  const auto cases = test::group_cases();
  size_t want = 0;
  for (const test::KitGroup& g : test::kit_groups()) {
    ASSERT_TRUE(g.group) << g.label << ": " << g.load_error;
    size_t fams = 0;
    for (const test::MeshFamily& f : test::mesh_families()) fams += f.topology == g.group->topology;
    EXPECT_GE(fams, 1u) << g.label << " (" << to_string(g.group->topology) << ") has no mesh family";
    want += fams * all_weight_types().size();
  }
  EXPECT_EQ(cases.size(), want);
  std::set<std::string> labels;
  for (const auto& c : cases) labels.insert(c.group.label);
  for (const WallpaperGroup& g : builtin_groups()) EXPECT_TRUE(labels.count(g.conway)) << g.conway;
  // Every topology of the table has a family without and, where it has a boundary, one with chords.
  for (const WallpaperGroup& g : builtin_groups()) {
    bool plain = false, chords = false;
    for (const test::MeshFamily& f : test::mesh_families())
      if (f.topology == g.topology) (f.boundary_chords ? chords : plain) = true;
    EXPECT_TRUE(plain) << to_string(g.topology);
    const TriMesh m = test::mesh_of(g.topology, 1);
    const bool has_boundary = make_report(m).boundary_loops > 0;
    EXPECT_EQ(chords, has_boundary) << to_string(g.topology);
  }
}

// The fixture families are what they claim: the topology of their name, and chords where said.
TEST(MeshFamilies, HaveTheirTopologyAndTheirChords) {
  for (const test::MeshFamily& f : test::mesh_families()) {
    const TriMesh m = f.make(3);
    const MeshReport rep = make_report(m);
    EXPECT_EQ(rep.surface, f.topology) << f.name;
    EXPECT_TRUE(rep.clean()) << f.name;
    if (f.boundary_chords) EXPECT_GT(test::count_boundary_chords(m), 0) << f.name;
  }
}

}  // namespace

namespace {
// The Klein bottle admits two cut words (a b a b^-1 and a a b b); the cutter's first cycle is
// two-sided or one-sided depending on the mesh, and the matcher must recognise which tile fits.
TEST(KleinBottle, BothCutPatternsAreDetectedAndEmbedExactly) {
  std::set<std::string> seen;
  for (auto [n, m] : {std::pair{30, 12}, std::pair{12, 30}}) {
    const TriMesh mesh = make_klein_bottle(n, m, 0.0, 1);
    const WallpaperGroup& g = find_group("xx");
    EmbedOptions o;
    o.weights = WeightType::MeanValue;
    const EmbedResult r = embed(mesh, g, {}, o);
    seen.insert(r.cut.tile.name);
    test::expect_orbifold_invariants(mesh, g, r, o.weights);
    EXPECT_EQ(r.status, EmbedStatus::Ok) << r.message;
  }
  EXPECT_EQ(seen, (std::set<std::string>{"xx-A", "xx-B"}));
}
}  // namespace
