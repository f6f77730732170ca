// Orbifold-Tutte embeddings: the mathematics of the result, per group and weight type.
#include <gtest/gtest.h>
#include <set>
#include "orbifold/core/errors.h"
#include "orbifold/core/generators.h"
#include "orbifold/core/io.h"
#include "orbifold/embeddings/auto_marks.h"
#include "orbifold/embeddings/embed.h"
#include "test_support.h"

using namespace orb;

namespace {

TriMesh mesh_for(const WallpaperGroup& g) { return test::mesh_of(g.topology, 7); }

struct Case {
  std::string group;
  WeightType w;
};
std::string case_name(const testing::TestParamInfo<Case>& i) {
  std::string n = i.param.group + "_" + to_string(i.param.w);
  for (auto& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = c == '*' ? 's' : 'x';
  return n;
}

class EmbedInvariants : public testing::TestWithParam<Case> {};

TEST_P(EmbedInvariants, GeneratedMeshSatisfiesEveryEquationFamily) {
  const WallpaperGroup& g = find_group(GetParam().group);
  const TriMesh m = mesh_for(g);
  const auto marks = suggest_marks(m, g);
  EmbedOptions opt;
  opt.weights = GetParam().w;
  const EmbedResult r = embed(m, g, marks, opt);
  test::InvariantTolerances tol;
  // Positive weights (uniform, mean-value) guarantee a bijection; cotan weights need not.
  tol.expect_no_flips = GetParam().w != WeightType::Cotan;
  test::expect_orbifold_invariants(m, g, r, GetParam().w, tol);
  if (tol.expect_no_flips) EXPECT_EQ(r.status, EmbedStatus::Ok) << r.message;
  EXPECT_LT(r.residuals.harmonic, 1e-9);
  EXPECT_LT(r.residuals.twin, 1e-9);
}

std::vector<Case> paper_cases() {
  std::vector<Case> v;
  for (const char* g : {"442", "333", "632", "2222", "*2222", "*442"})
    for (WeightType w : all_weight_types()) v.push_back({g, w});
  return v;
}
INSTANTIATE_TEST_SUITE_P(PaperGroups, EmbedInvariants, testing::ValuesIn(paper_cases()), case_name);

std::vector<Case> other_cases() {
  std::vector<Case> v;
  for (const char* g : {"22*", "2*22", "4*2", "*333", "3*3", "*632", "**", "o", "xx", "*x", "22x"})
    for (WeightType w : all_weight_types()) v.push_back({g, w});
  return v;
}
INSTANTIATE_TEST_SUITE_P(OtherGroups, EmbedInvariants, testing::ValuesIn(other_cases()), case_name);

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
