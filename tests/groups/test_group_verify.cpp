// verify_group over every built-in tile, and the negative controls of the wallpaper reference.
#include <gtest/gtest.h>

#include <cmath>

#include "groups/group_test_util.h"
#include "orbifold/core/errors.h"
#include "orbifold/groups/group.h"
#include "orbifold/groups/verify.h"

namespace orb {
namespace {

using test::has_failure;
using test::iso;
using test::joined;
using test::set_pair;
const double S3 = std::sqrt(3.0);
const double kPi = 3.14159265358979323846;

// ------------------------------------------------------------------ every built-in tile passes

struct TileCase {
  int group, tile;
};
std::vector<TileCase> all_tiles() {
  std::vector<TileCase> v;
  const auto& G = builtin_groups();
  for (size_t g = 0; g < G.size(); ++g)
    for (size_t t = 0; t < G[g].tiles.size(); ++t) v.push_back({static_cast<int>(g), static_cast<int>(t)});
  return v;
}
std::string case_name(const testing::TestParamInfo<TileCase>& info) {
  std::string s = builtin_groups()[info.param.group].iuc + "_tile" + std::to_string(info.param.tile);
  return s;
}

/// The group with only the given tile (as primary).
WallpaperGroup with_tile(const WallpaperGroup& g, const Tile& t) {
  WallpaperGroup h = g;
  h.tiles = {t};
  return h;
}

class EveryTile : public testing::TestWithParam<TileCase> {};

TEST_P(EveryTile, PassesVerification) {
  const WallpaperGroup& g = builtin_groups()[GetParam().group];
  const Tile& t = g.tiles[GetParam().tile];
  WallpaperGroup h = with_tile(g, t);
  if (GetParam().tile > 0) h.tiles.insert(h.tiles.begin(), g.tiles[0]);  // alternative stays alternative
  const GroupCheck c = verify_group(h);
  EXPECT_TRUE(c.ok) << joined(c.failures);
  EXPECT_TRUE(c.failures.empty());
  // the summary note names the tile, its point group order and the rebuilt Conway symbol
  bool noted = false;
  for (const auto& n : c.notes)
    noted |= n.find("tile '" + t.name + "'") != std::string::npos &&
             n.find("|PG| " + std::to_string(g.point_group_order)) != std::string::npos &&
             n.find("Conway '" + g.conway + "'") != std::string::npos;
  EXPECT_TRUE(noted) << joined(c.notes);
}

TEST_P(EveryTile, MirrorImagePassesVerification) {
  const WallpaperGroup& g = builtin_groups()[GetParam().group];
  const Tile m = g.tiles[GetParam().tile].mirrored();
  const GroupCheck c = verify_group(with_tile(g, m));
  if (GetParam().tile == 0) {
    EXPECT_TRUE(c.ok) << joined(c.failures);
  } else {  // an alternative tile as primary may differ from the cut spec; nothing else may fail
    for (const auto& f : c.failures) EXPECT_NE(f.find("cut spec"), std::string::npos) << f;
  }
}

TEST_P(EveryTile, OtherModulusPassesVerification) {
  // D commuting with the point group: D G D^-1 (vertices D v, maps A x + D t) is the same group type
  // (for rigid groups the aspect-ratio change D = diag(1.7, 1) commutes with nothing and must be rejected)
  const WallpaperGroup& g = builtin_groups()[GetParam().group];
  Eigen::Matrix2d D;
  if (g.shape_fix == ShapeFix::Affine) D << 1.3, 0.4, 0.2, 0.9;
  else D << 1.7, 0, 0, 1;
  Tile t = g.tiles[GetParam().tile];
  for (auto& v : t.vertices) v.pos = D * v.pos;
  for (auto& s : t.sides) s.g.t = D * s.g.t;
  for (auto& b : t.lattice) b = D * b;
  for (auto& p : t.pins)
    for (auto& d : p.directions) d = D * d;
  WallpaperGroup h = with_tile(g, t);
  if (GetParam().tile > 0) h.tiles.insert(h.tiles.begin(), g.tiles[0]);
  const GroupCheck c = verify_group(h);
  if (g.moduli > 0) {
    EXPECT_TRUE(c.ok) << joined(c.failures);
  } else {
    EXPECT_FALSE(c.ok);
    EXPECT_TRUE(has_failure(c, "tile '" + t.name + "'")) << joined(c.failures);
  }
}

INSTANTIATE_TEST_SUITE_P(Builtin, EveryTile, testing::ValuesIn(all_tiles()), case_name);

TEST(Verify, AllSeventeenTogether) {
  int tiles = 0;
  for (const WallpaperGroup& g : builtin_groups()) {
    EXPECT_NO_THROW(require_valid(g)) << g.iuc;
    tiles += static_cast<int>(g.tiles.size());
  }
  EXPECT_EQ(tiles, 19);  // 17 + xx-B + 22x-B
}

TEST(Verify, AlternativeTilesAreNotedAsOtherCutPatterns) {
  const GroupCheck c = verify_group(find_group("22x"));
  ASSERT_TRUE(c.ok);
  bool noted = false;
  for (const auto& n : c.notes) noted |= n.find("tile '22x-B': alternative cut pattern") != std::string::npos;
  EXPECT_TRUE(noted) << joined(c.notes);
}

TEST(Verify, PaperTypeConeAnglesAreNoted) {
  const GroupCheck c = verify_group(find_group("442"));
  bool noted = false;
  for (const auto& n : c.notes) noted |= n.find("cone angles 0.5*pi, 1*pi, 0.5*pi") != std::string::npos;
  EXPECT_TRUE(noted) << joined(c.notes);
}

// ------------------------------------------------------------------ negative controls (reference 6.1.7)

WallpaperGroup copy(const char* name) { return find_group(name); }

TEST(VerifyRejects, FlippedRotationSenseIn442) {
  WallpaperGroup g = copy("442");
  set_pair(g.tiles[0], 1, 2, Isometry::rotation(kPi / 2, Eigen::Vector2d(1, 1)));  // +90 instead of -90
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "tile '442': side 1 -> 2: g maps endpoint (1,0) to (2,1), expected (0,1)")) << joined(c.failures);
  EXPECT_THROW(require_valid(g), ConfigError);
}

TEST(VerifyRejects, TranslationInsteadOfGlideInXxIsATorus) {
  WallpaperGroup g = copy("xx");
  set_pair(g.tiles[0], 0, 2, Isometry::translation(Eigen::Vector2d(0, 0.5)));
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "tile 'xx-A': underlying surface from the tile is torus")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "declares klein bottle")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "Conway symbol rebuilt from the tile is 'o'")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "point group (distinct linear parts) has order 1, declared 2")) << joined(c.failures);
  EXPECT_FALSE(has_failure(c, "xx-B"));  // the other tile is still fine
}

TEST(VerifyRejects, TranslationInsteadOfGlideInStarXIsAnAnnulus) {
  WallpaperGroup g = copy("*x");
  set_pair(g.tiles[0], 0, 2, Isometry::translation(Eigen::Vector2d(0, 1)));
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "underlying surface from the tile is annulus")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "declares mobius band")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "Conway symbol rebuilt from the tile is '**'")) << joined(c.failures);
}

TEST(VerifyRejects, DoubledGlideVector) {
  WallpaperGroup g = copy("xx");
  set_pair(g.tiles[0], 0, 2, Isometry::glide(Eigen::Vector2d(0.5, 0), Eigen::Vector2d(0, 1), 1.0));
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "tile 'xx-A': side 0 -> 2: g maps endpoint (0,0) to (1,1), expected (1,0.5) (det -1"))
      << joined(c.failures);
}

TEST(VerifyRejects, ReflectionInsteadOfTranslationIn22Star) {
  WallpaperGroup g = copy("22*");
  set_pair(g.tiles[0], 1, 4, Isometry::reflection(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1)));
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "tile '22*': side 1 -> 4: g maps endpoint (1,0) to (-1,0), expected (-1,0.5)"))
      << joined(c.failures);
}

TEST(VerifyRejects, TranslationInsteadOfHalfTurnIn632) {
  WallpaperGroup g = copy("632");
  set_pair(g.tiles[0], 1, 2, Isometry::translation(Eigen::Vector2d(-0.5, S3 / 2)));
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "tile '632': side 1 -> 2: g maps endpoint (0.75,0.433013) to (0.25,1.29904), expected (0.75,0.433013)"))
      << joined(c.failures);
}

TEST(VerifyRejects, ThreeStarThreeDeclaredAsStar333) {
  WallpaperGroup g = copy("3*3");
  g.conway = "*333";
  g.iuc = "p3m1";
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "tile '3*3': Conway symbol rebuilt from the tile is '3*3', but the group is declared '*333'"))
      << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "give the Conway symbol '3*3'")) << joined(c.failures);
}

TEST(VerifyRejects, Star333RolesOnThreeStarThreeTile) {
  // the 3*3 tile under the *333 roles: the cone is read off where *333 has only corners
  WallpaperGroup g = copy("*333");
  Tile t = find_group("3*3").tiles[0];
  t.vertices[0].role = t.vertices[1].role = "C1";
  t.vertices[2].role = "C2";
  g.tiles = {t};
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "makes it a cone of order 3, but role 'C2' is declared corner of order 3")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "declared role 'C3' (corner of order 3) is not a vertex of the tile")) << joined(c.failures);
}

TEST(VerifyRejects, FiveFoldRotation) {
  const double c72 = std::cos(2 * kPi / 5), s72 = std::sin(2 * kPi / 5);
  WallpaperGroup g;
  g.iuc = "p5";
  g.conway = "5*";
  g.topology = SurfaceType::Disk;
  g.roles = {{"c", RoleKind::Cone, 5, 0, -1}, {"C", RoleKind::BoundaryPoint, 1, -1, -1}};
  Tile t;
  t.name = "five";
  t.vertices = {{"c", Eigen::Vector2d(0, 0)}, {"C", Eigen::Vector2d(1, 0)}, {"C", Eigen::Vector2d(c72, s72)}};
  t.sides.resize(3);
  set_pair(t, 0, 2, Isometry::rotation(2 * kPi / 5, Eigen::Vector2d::Zero()));
  t.sides[1] = {SideKind::Mirror, -1, Isometry::reflection(t.vertices[1].pos, t.vertices[2].pos - t.vertices[1].pos)};
  g.tiles = {t};
  g.cut = {{"c", "C"}, 0};
  g.point_group_order = 10;
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "tile 'five': the side maps do not generate a discrete group")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "orbifold Euler characteristic 0.2, not 0 (not a wallpaper orbifold)")) << joined(c.failures);
}

// ------------------------------------------------------------------ more specific failures

TEST(VerifyRejects, TwinWhoseMapIsNotTheInverse) {
  WallpaperGroup g = copy("442");
  g.tiles[0].sides[3].g = g.tiles[0].sides[0].g;  // should be the inverse
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "side 0 -> 3: the twin's g is not the inverse of this side's g")) << joined(c.failures);
}

TEST(VerifyRejects, AsymmetricTwins) {
  WallpaperGroup g = copy("442");
  g.tiles[0].sides[3].twin = 2;
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "side 0 -> 3: the twin's twin is 2, not 0")) << joined(c.failures);
}

TEST(VerifyRejects, NonOrthogonalMap) {
  WallpaperGroup g = copy("o");
  set_pair(g.tiles[0], 1, 3, iso(1, 0.1, 0, 1, -1, 0));
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "tile 'o': side 1: g.A = [[1,0.1],[0,1]] is not orthogonal")) << joined(c.failures);
}

TEST(VerifyRejects, MirrorMapThatIsNotTheSidesReflection) {
  WallpaperGroup g = copy("*2222");
  g.tiles[0].sides[1].g = iso(-1, 0, 0, 1, 0, 0);  // reflection in x = 0, side 1 lies on x = 1
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "side 1 (mirror): g is not the reflection in the side's line: it maps endpoint (1,0) to (-1,0)"))
      << joined(c.failures);
}

TEST(VerifyRejects, ClockwiseAndNonConvexTiles) {
  WallpaperGroup g = copy("*442");
  std::swap(g.tiles[0].vertices[1], g.tiles[0].vertices[2]);
  EXPECT_TRUE(has_failure(verify_group(g), "vertices are not listed counter-clockwise")) << joined(verify_group(g).failures);
  WallpaperGroup h = copy("442");
  h.tiles[0].vertices[2].pos = Eigen::Vector2d(0.4, 0.4);
  EXPECT_TRUE(has_failure(verify_group(h), "not convex at vertex 2 ('c2')")) << joined(verify_group(h).failures);
}

TEST(VerifyRejects, WrongDeclaredConeOrder) {
  WallpaperGroup g = copy("442");
  g.roles[2].order = 4;  // c3 is a half-turn centre
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "stabiliser of order 2 without reflections makes it a cone of order 2, but role 'c3' is declared cone of order 4"))
      << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "orbifold Euler characteristic -0.25, not 0")) << joined(c.failures);
}

TEST(VerifyRejects, RoleOnTwoDifferentPoints) {
  WallpaperGroup g = copy("333");
  g.tiles[0].vertices[2].role = "c1";  // c2 relabelled as c1
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "role 'c1' names two different points")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "declared role 'c2' (cone of order 3) is not a vertex of the tile")) << joined(c.failures);
}

TEST(VerifyRejects, WrongPins) {
  WallpaperGroup g = copy("pm");
  g.tiles[0].pins.clear();
  EXPECT_TRUE(has_failure(verify_group(g), "pins: translations commuting with the group form a 1-dimensional subspace"))
      << joined(verify_group(g).failures);
  g.tiles[0].pins = {{"p", {Eigen::Vector2d(1, 0)}}};
  EXPECT_TRUE(has_failure(verify_group(g), "pins: direction (1,0) is not fixed by the point group element [[-1,0],[0,1]]"))
      << joined(verify_group(g).failures);
  WallpaperGroup h = copy("442");
  h.tiles[0].pins = {{"c1", {Eigen::Vector2d(1, 0)}}};
  const GroupCheck c = verify_group(h);
  EXPECT_TRUE(has_failure(c, "pin on role 'c1', a cone (already fixed)")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "0-dimensional subspace, but 1 pin directions are declared")) << joined(c.failures);
}

TEST(VerifyRejects, WrongLatticeModuliShapeFixPointGroup) {
  WallpaperGroup g = copy("*x");
  g.tiles[0].lattice = {Eigen::Vector2d(2, 0), Eigen::Vector2d(0, 2)};  // the rectangular sublattice
  g.moduli = 0;
  g.point_group_order = 4;
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "declared lattice (2,0), (0,2) is not a basis of the group's translations")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "moduli: the point group leaves 1 real shape parameters free, declared 0")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "shape_fix 'diagonal' does not fit 0 moduli")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "point group (distinct linear parts) has order 2, declared 4")) << joined(c.failures);
}

TEST(VerifyRejects, DiagonalShapeFixNeedsAxisParallelMirrors) {
  WallpaperGroup g = copy("*2222");
  Tile& t = g.tiles[0];
  const Isometry r = Isometry::rotation(kPi / 6, Eigen::Vector2d::Zero());  // rotate the whole tile by 30 degrees
  for (auto& v : t.vertices) v.pos = r(v.pos);
  for (auto& s : t.sides) s.g = r * s.g * r.inverse();
  t.lattice.clear();
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "shape_fix 'diagonal' needs mirror/glide axes parallel to the coordinate axes")) << joined(c.failures);
  EXPECT_EQ(c.failures.size(), 1u) << joined(c.failures);
}

TEST(VerifyRejects, CutSpecThatDoesNotMatchThePrimaryTile) {
  WallpaperGroup g = copy("442");
  g.cut.path = {"c3", "c1", "c2"};
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "side pairs join roles {c1-c3, c2-c3}, the cut spec (path {c3,c1,c2}, 0 loops) gives {c1-c2, c1-c3}"))
      << joined(c.failures);
  WallpaperGroup h = copy("442");
  h.cut.path = {"c1", "c9"};
  EXPECT_TRUE(has_failure(verify_group(h), "cut path names undeclared role 'c9'"));
}

TEST(VerifyRejects, BadGroupLevelData) {
  WallpaperGroup g = copy("*442");
  g.roles[1].mark_index = 0;
  g.paper_type = 1;
  g.topology = SurfaceType::Other;
  const GroupCheck c = verify_group(g);
  EXPECT_TRUE(has_failure(c, "mark_index of the cones/corners must be 0..2 once each, got 0,0,2")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "paper type 1 is the group 442, not *442")) << joined(c.failures);
  EXPECT_TRUE(has_failure(c, "is not the quotient of a wallpaper group")) << joined(c.failures);
  WallpaperGroup h = copy("pm");
  h.roles[0].boundary_loop = 1;  // p and q on the same declared loop, but different mirror curves
  EXPECT_TRUE(has_failure(verify_group(h), "boundary points declared on loop 1 lie on different boundary curves"))
      << joined(verify_group(h).failures);
  WallpaperGroup e = copy("o");
  e.tiles[0].sides.pop_back();
  EXPECT_TRUE(has_failure(verify_group(e), "tile 'o': has 4 vertices but 3 sides"));
  e.tiles.clear();
  EXPECT_TRUE(has_failure(verify_group(e), "group has no tiles"));
}

TEST(VerifyRejects, OverlappingImagesWithConsistentEndpoints) {
  // A rhombus of two equilateral triangles paired by 60-degree rotations about c1 and c2: endpoints
  // and far sides are consistent, but the tile is twice a fundamental domain of the group the maps
  // generate (p6), so its images overlap.
  WallpaperGroup g = copy("442");
  Tile& t = g.tiles[0];
  const Eigen::Vector2d c3(1, 0), c3p(0.5, S3 / 2);  // 60 degrees apart instead of 90
  t.vertices = {{"c1", {0, 0}}, {"c3", c3}, {"c2", c3 + c3p}, {"c3", c3p}};
  set_pair(t, 0, 3, Isometry::rotation(kPi / 3, Eigen::Vector2d::Zero()));
  set_pair(t, 1, 2, Isometry::rotation(-kPi / 3, c3 + c3p));
  const GroupCheck c = verify_group(g);
  EXPECT_FALSE(c.ok);
  EXPECT_TRUE(has_failure(c, "tile '442': tiling test") || has_failure(c, "not generate a discrete group")) << joined(c.failures);
}

// ------------------------------------------------------------------ group_elements_near

TEST(GroupElementsNear, CoversTheDiskOnceAndStartsWithIdentity) {
  const Tile& t = find_group("*632").tiles[0];
  const auto E = group_elements_near(t, 3.0);
  ASSERT_FALSE(E.empty());
  EXPECT_LT(E[0].distance(Isometry::identity()), 1e-15);
  // area bound: images within 3 + diam of the centroid
  const double diam = 2.0 / S3, area = t.area();
  EXPECT_LT(E.size(), kPi * std::pow(3.0 + 2 * diam, 2) / area);
  EXPECT_GT(E.size(), kPi * 3.0 * 3.0 / area);  // the disk of radius 3 is covered
  for (size_t i = 0; i < E.size(); ++i)
    for (size_t j = i + 1; j < E.size(); ++j) ASSERT_GT(E[i].distance(E[j]), 1e-6) << "duplicate element";
  // every element is one of the 12 linear parts of p6m
  for (const Isometry& g : E) EXPECT_NEAR(std::abs(g.det()), 1.0, 1e-12);
  // unit square: translations (a,b) with |(a,b)| <= 0.1 + sqrt(2)
  EXPECT_EQ(group_elements_near(find_group("o").tiles[0], 0.1).size(), 9u);
}

TEST(GroupElementsNear, RejectsNonDiscreteData) {
  Tile t;
  t.name = "five";
  const double c72 = std::cos(2 * kPi / 5), s72 = std::sin(2 * kPi / 5);
  t.vertices = {{"c", {0, 0}}, {"C", {1, 0}}, {"C", {c72, s72}}};
  t.sides.resize(3);
  set_pair(t, 0, 2, Isometry::rotation(2 * kPi / 5, Eigen::Vector2d::Zero()));
  t.sides[1] = {SideKind::Mirror, -1, Isometry::reflection(t.vertices[1].pos, t.vertices[2].pos - t.vertices[1].pos)};
  EXPECT_THROW(group_elements_near(t, 5.0), ConfigError);
  Tile bad = find_group("442").tiles[0];
  bad.sides.pop_back();
  EXPECT_THROW(group_elements_near(bad, 1.0), ConfigError);
}

}  // namespace
}  // namespace orb
