// The 17 wallpaper groups as data. Every number below is the reference data of the project's
// wallpaper notes (section 4: tiles, side maps, lattices); verify_group re-checks all of it and the
// tests run it over every entry. Side lists: each pair is given on one side with its map g
// (g maps this side onto the twin, g(T) adjacent to T across the twin); the twin gets g^-1.
#include <cmath>

#include "orbifold/groups/group.h"

namespace orb {

namespace {

const double S3 = std::sqrt(3.0);

Isometry iso(double a, double b, double c, double d, double e, double f) {
  Isometry g;
  g.A << a, b, c, d;
  g.t << e, f;
  return g;
}

Role cone(const char* name, int order, int mark) { return {name, RoleKind::Cone, order, mark, -1}; }
Role corner(const char* name, int order, int mark) { return {name, RoleKind::Corner, order, mark, -1}; }
Role base(const char* name) { return {name, RoleKind::Base, 1, -1, -1}; }
Role bpoint(const char* name, int loop) { return {name, RoleKind::BoundaryPoint, 1, -1, loop}; }

TileVertex V(const char* role, double x, double y) { return {role, Eigen::Vector2d(x, y)}; }

// g^-1 = (A^T, -A^T t) computed in floating point can be one ulp off the exact value (e.g. -sqrt(3)/2
// from -A^T t). Snap such values to p/q or p*sqrt(3)/q (q | 12), computed the way the group JSON
// reader evaluates "p/q" and "p*sqrt(3)/q", so that twin maps are as exact as the listed ones.
double snap_exact(double v) {
  for (int q : {1, 2, 3, 4, 6, 12}) {
    const double p = std::round(v * q);
    if (std::abs(p - v * q) < 1e-12) return p / q;
    const double r = std::round(v * q / S3);
    if (r != 0 && std::abs(r - v * q / S3) < 1e-12) return (r * S3) / q;
  }
  return v;
}

Isometry exact_inverse(const Isometry& g) {
  Isometry h = g.inverse();
  for (int k = 0; k < 4; ++k) h.A(k / 2, k % 2) = snap_exact(h.A(k / 2, k % 2));
  for (int k = 0; k < 2; ++k) h.t(k) = snap_exact(h.t(k));
  return h;
}

struct PairSpec {
  int side, twin;
  Isometry g;
};
struct MirrorSpec {
  int side;
  Isometry g;
};

Tile make_tile(const char* name, std::vector<TileVertex> verts, const std::vector<PairSpec>& pairs,
               const std::vector<MirrorSpec>& mirrors, std::vector<Pin> pins,
               std::vector<Eigen::Vector2d> lattice) {
  Tile t;
  t.name = name;
  t.vertices = std::move(verts);
  t.sides.resize(t.vertices.size());
  for (const PairSpec& p : pairs) {
    t.sides[p.side] = {SideKind::Paired, p.twin, p.g};
    t.sides[p.twin] = {SideKind::Paired, p.side, exact_inverse(p.g)};
  }
  for (const MirrorSpec& m : mirrors) t.sides[m.side] = {SideKind::Mirror, -1, m.g};
  t.pins = std::move(pins);
  t.lattice = std::move(lattice);
  return t;
}

using P = Eigen::Vector2d;

std::vector<WallpaperGroup> make_table() {
  std::vector<WallpaperGroup> G;
  auto add = [&](const char* iuc, const char* conway, int paper, const char* desc, SurfaceType topo,
                 std::vector<Role> roles, std::vector<Tile> tiles, CutSpec cut, int moduli, ShapeFix fix,
                 int pg) {
    WallpaperGroup g;
    g.iuc = iuc;
    g.conway = conway;
    g.paper_type = paper;
    g.description = desc;
    g.topology = topo;
    g.roles = std::move(roles);
    g.tiles = std::move(tiles);
    g.cut = std::move(cut);
    g.moduli = moduli;
    g.shape_fix = fix;
    g.point_group_order = pg;
    G.push_back(std::move(g));
  };
  const Isometry refl_x0 = iso(-1, 0, 0, 1, 0, 0);  // x -> reflection in x = 0
  const Isometry refl_y0 = iso(1, 0, 0, -1, 0, 0);  // reflection in y = 0

  // 4.1 p1 -- o (torus)
  add("p1", "o", 0, "torus; no singular points; unit-square tile, all corners the base vertex b",
      SurfaceType::Torus, {base("b")},
      {make_tile("o", {V("b", 0, 0), V("b", 1, 0), V("b", 1, 1), V("b", 0, 1)},
                 {{0, 2, iso(1, 0, 0, 1, 0, 1)}, {1, 3, iso(1, 0, 0, 1, -1, 0)}}, {},
                 {{"b", {P(1, 0), P(0, 1)}}}, {P(1, 0), P(0, 1)})},
      {{}, 2}, 2, ShapeFix::Affine, 1);

  // 4.2 p2 -- 2222 (sphere, four pi-cones), paper type (iv)
  add("p2", "2222", 4, "sphere with four cones of order 2 (Aigerman-Lipman type iv, 'parallelogram')",
      SurfaceType::Sphere, {cone("P1", 2, 0), cone("P2", 2, 1), cone("P3", 2, 2), cone("P4", 2, 3)},
      {make_tile("2222",
                 {V("P1", 1, 0), V("P2", 2, 0), V("P3", 2, 1), V("P4", 1, 1), V("P3", 0, 1), V("P2", 0, 0)},
                 {{0, 5, iso(-1, 0, 0, -1, 2, 0)}, {1, 4, iso(1, 0, 0, 1, -2, 0)}, {2, 3, iso(-1, 0, 0, -1, 2, 2)}},
                 {}, {}, {P(2, 0), P(0, 2)})},
      {{"P1", "P2", "P3", "P4"}, 0}, 2, ShapeFix::Affine, 2);

  // 4.3 p3 -- 333 (sphere, three 2pi/3-cones), paper type (ii)
  add("p3", "333", 2, "sphere with three cones of order 3 (Aigerman-Lipman type ii, 'diamond')",
      SurfaceType::Sphere, {cone("c1", 3, 0), cone("c2", 3, 1), cone("c3", 3, 2)},
      {make_tile("333", {V("c1", 0, 0), V("c3", 0.5, -S3 / 2), V("c2", 1, 0), V("c3", 0.5, S3 / 2)},
                 {{0, 3, iso(-0.5, -S3 / 2, S3 / 2, -0.5, 0, 0)},
                  {1, 2, iso(-0.5, S3 / 2, -S3 / 2, -0.5, 1.5, S3 / 2)}},
                 {}, {}, {P(1.5, S3 / 2), P(0, S3)})},
      {{"c1", "c3", "c2"}, 0}, 0, ShapeFix::None, 3);

  // 4.4 p4 -- 442 (sphere), paper type (i)
  add("p4", "442", 1, "sphere with cones of orders 4, 4, 2 (Aigerman-Lipman type i, 'square')",
      SurfaceType::Sphere, {cone("c1", 4, 0), cone("c2", 4, 1), cone("c3", 2, 2)},
      {make_tile("442", {V("c1", 0, 0), V("c3", 1, 0), V("c2", 1, 1), V("c3", 0, 1)},
                 {{0, 3, iso(0, -1, 1, 0, 0, 0)}, {1, 2, iso(0, 1, -1, 0, 0, 2)}}, {}, {},
                 {P(2, 0), P(0, 2)})},
      {{"c1", "c3", "c2"}, 0}, 0, ShapeFix::None, 4);

  // 4.5 p6 -- 632 (sphere), paper type (iii)
  add("p6", "632", 3, "sphere with cones of orders 6, 3, 2 (Aigerman-Lipman type iii, 'triangle')",
      SurfaceType::Sphere, {cone("c6", 6, 0), cone("c3", 3, 1), cone("c2", 2, 2)},
      {make_tile("632", {V("c6", 0, 0), V("c3", 1, 0), V("c2", 0.75, S3 / 4), V("c3", 0.5, S3 / 2)},
                 {{0, 3, iso(0.5, -S3 / 2, S3 / 2, 0.5, 0, 0)}, {1, 2, iso(-1, 0, 0, -1, 1.5, S3 / 2)}}, {},
                 {}, {P(1.5, S3 / 2), P(-1.5, S3 / 2)})},
      {{"c6", "c3", "c2"}, 0}, 0, ShapeFix::None, 6);

  // 4.6 pm -- ** (annulus, two mirrors)
  add("pm", "**", 0, "annulus whose two boundary loops are mirrors; no singular points",
      SurfaceType::Annulus, {bpoint("p", 0), bpoint("q", 1)},
      {make_tile("**", {V("p", 0, 0), V("q", 1, 0), V("q", 1, 1), V("p", 0, 1)},
                 {{0, 2, iso(1, 0, 0, 1, 0, 1)}}, {{1, iso(-1, 0, 0, 1, 2, 0)}, {3, refl_x0}},
                 {{"p", {P(0, 1)}}}, {P(2, 0), P(0, 1)})},
      {{"p", "q"}, 0}, 1, ShapeFix::Diagonal, 2);

  // 4.7 pg -- xx (Klein bottle); xx-B is the alternative cut word a a b b
  add("pg", "xx", 0, "Klein bottle; no singular points, two parallel glide axes", SurfaceType::KleinBottle,
      {base("b")},
      {make_tile("xx-A", {V("b", 0, 0), V("b", 1, 0), V("b", 1, 0.5), V("b", 0, 0.5)},
                 {{0, 2, iso(-1, 0, 0, 1, 1, 0.5)}, {1, 3, iso(1, 0, 0, 1, -1, 0)}}, {}, {{"b", {P(0, 1)}}},
                 {P(1, 0), P(0, 1)}),
       make_tile("xx-B", {V("b", 0.25, 0), V("b", 0.75, 0.5), V("b", 0.25, 1), V("b", -0.25, 0.5)},
                 {{3, 2, iso(-1, 0, 0, 1, 0, 0.5)}, {1, 0, iso(-1, 0, 0, 1, 1, -0.5)}}, {}, {{"b", {P(0, 1)}}},
                 {P(1, 0), P(0, 1)})},
      {{}, 2}, 1, ShapeFix::Diagonal, 2);

  // 4.8 cm -- *x (Moebius band with a mirror edge)
  add("cm", "*x", 0, "Moebius band whose boundary loop is a mirror; no singular points",
      SurfaceType::MobiusBand, {bpoint("p", -1), bpoint("q", -1)},
      {make_tile("*x", {V("p", 0, 0), V("q", 1, 0), V("p", 1, 1), V("q", 0, 1)},
                 {{0, 2, iso(-1, 0, 0, 1, 1, 1)}}, {{1, iso(-1, 0, 0, 1, 2, 0)}, {3, refl_x0}},
                 {{"p", {P(0, 1)}}}, {P(1, 1), P(1, -1)})},
      {{"p", "q"}, 0}, 1, ShapeFix::Diagonal, 2);

  // 4.9 pmm -- *2222 (rectangle of mirrors)
  add("pmm", "*2222", 0, "disk with four right-angle mirror corners (rectangle of mirrors)", SurfaceType::Disk,
      {corner("C1", 2, 0), corner("C2", 2, 1), corner("C3", 2, 2), corner("C4", 2, 3)},
      {make_tile("*2222", {V("C1", 0, 0), V("C2", 1, 0), V("C3", 1, 1), V("C4", 0, 1)}, {},
                 {{0, refl_y0}, {1, iso(-1, 0, 0, 1, 2, 0)}, {2, iso(1, 0, 0, -1, 0, 2)}, {3, refl_x0}}, {},
                 {P(2, 0), P(0, 2)})},
      {{}, 0}, 1, ShapeFix::Diagonal, 4);

  // 4.10 pmg -- 22* (disk, two pi-cones, mirror without corners)
  add("pmg", "22*", 0, "disk with two cones of order 2 and a mirror boundary without corners",
      SurfaceType::Disk, {cone("c1", 2, 0), cone("c2", 2, 1), bpoint("P", -1)},
      {make_tile("22*", {V("P", -1, 0), V("P", 1, 0), V("c1", 1, 0.5), V("c2", 0, 0.5), V("c1", -1, 0.5)},
                 {{1, 4, iso(1, 0, 0, 1, -2, 0)}, {2, 3, iso(-1, 0, 0, -1, 0, 1)}}, {{0, refl_y0}}, {},
                 {P(2, 0), P(0, 2)})},
      {{"P", "c1", "c2"}, 0}, 1, ShapeFix::Diagonal, 4);

  // 4.11 pgg -- 22x (projective plane with two pi-cones); 22x-B is the alternative cut word a b a b
  add("pgg", "22x", 0, "projective plane with two cones of order 2; glides in two directions",
      SurfaceType::ProjectivePlane, {cone("c1", 2, 0), cone("c2", 2, 1)},
      {make_tile("22x-A", {V("c2", -1, 0), V("c1", 0, 0), V("c2", 1, 0), V("c2", 0, 1)},
                 {{0, 1, iso(-1, 0, 0, -1, 0, 0)}, {2, 3, iso(1, 0, 0, -1, -1, 1)}}, {}, {}, {P(2, 0), P(0, 2)}),
       make_tile("22x-B", {V("c1", 0, 0), V("c2", 1, 0), V("c1", 1, 1), V("c2", 0, 1)},
                 {{0, 2, iso(-1, 0, 0, 1, 1, 1)}, {3, 1, iso(1, 0, 0, -1, 1, 1)}}, {}, {}, {P(2, 0), P(0, 2)})},
      {{"c1", "c2"}, 1}, 1, ShapeFix::Diagonal, 4);

  // 4.12 cmm -- 2*22 (disk, one pi-cone, mirror with two right-angle corners)
  add("cmm", "2*22", 0, "disk with a cone of order 2 and two right-angle mirror corners", SurfaceType::Disk,
      {cone("c", 2, 0), corner("C1", 2, 1), corner("C2", 2, 2)},
      {make_tile("2*22", {V("C1", 0, 0), V("C2", 2, 0), V("C1", 2, 2), V("c", 1, 1)},
                 {{2, 3, iso(-1, 0, 0, -1, 2, 2)}}, {{0, refl_y0}, {1, iso(-1, 0, 0, 1, 4, 0)}}, {},
                 {P(2, 2), P(2, -2)})},
      {{"c", "C1"}, 0}, 1, ShapeFix::Diagonal, 4);

  // 4.13 p4m -- *442 (right isosceles triangle of mirrors)
  add("p4m", "*442", 0, "disk with mirror corners of orders 4, 4, 2 (triangle of mirrors)", SurfaceType::Disk,
      {corner("C4a", 4, 0), corner("C4b", 4, 1), corner("C2", 2, 2)},
      {make_tile("*442", {V("C2", 0, 0), V("C4a", 1, 0), V("C4b", 0, 1)}, {},
                 {{0, refl_y0}, {1, iso(0, -1, -1, 0, 1, 1)}, {2, refl_x0}}, {}, {P(2, 0), P(0, 2)})},
      {{}, 0}, 0, ShapeFix::None, 8);

  // 4.14 p4g -- 4*2 (disk, pi/2-cone, mirror with one right-angle corner)
  add("p4g", "4*2", 0, "disk with a cone of order 4 and one right-angle mirror corner", SurfaceType::Disk,
      {cone("c", 4, 0), corner("C", 2, 1)},
      {make_tile("4*2", {V("c", 0, 0), V("C", 1, 0), V("C", 0, 1)}, {{0, 2, iso(0, -1, 1, 0, 0, 0)}},
                 {{1, iso(0, -1, -1, 0, 1, 1)}}, {}, {P(2, 0), P(0, 2)})},
      {{"c", "C"}, 0}, 0, ShapeFix::None, 8);

  // 4.15 p3m1 -- *333 (equilateral triangle of mirrors)
  add("p3m1", "*333", 0, "disk with three mirror corners of order 3 (equilateral triangle of mirrors)",
      SurfaceType::Disk, {corner("C1", 3, 0), corner("C2", 3, 1), corner("C3", 3, 2)},
      {make_tile("*333", {V("C1", 0, 0), V("C2", 1, 0), V("C3", 0.5, S3 / 2)}, {},
                 {{0, refl_y0},
                  {1, iso(-0.5, -S3 / 2, -S3 / 2, 0.5, 1.5, S3 / 2)},
                  {2, iso(-0.5, S3 / 2, S3 / 2, 0.5, 0, 0)}},
                 {}, {P(1.5, -S3 / 2), P(1.5, S3 / 2)})},
      {{}, 0}, 0, ShapeFix::None, 6);

  // 4.16 p31m -- 3*3 (disk, 2pi/3-cone, mirror with one pi/3 corner)
  add("p31m", "3*3", 0, "disk with a cone of order 3 and one mirror corner of order 3", SurfaceType::Disk,
      {cone("c", 3, 0), corner("C", 3, 1)},
      {make_tile("3*3", {V("C", 0, 0), V("C", 1, 0), V("c", 0.5, S3 / 6)},
                 {{1, 2, iso(-0.5, S3 / 2, -S3 / 2, -0.5, 0.5, S3 / 2)}}, {{0, refl_y0}}, {},
                 {P(1, 0), P(0.5, S3 / 2)})},
      {{"c", "C"}, 0}, 0, ShapeFix::None, 6);

  // 4.17 p6m -- *632 (30-60-90 triangle of mirrors)
  add("p6m", "*632", 0, "disk with mirror corners of orders 6, 3, 2 (30-60-90 triangle of mirrors)",
      SurfaceType::Disk, {corner("C6", 6, 0), corner("C3", 3, 1), corner("C2", 2, 2)},
      {make_tile("*632", {V("C6", 0, 0), V("C2", 1, 0), V("C3", 1, S3 / 3)}, {},
                 {{0, refl_y0}, {1, iso(-1, 0, 0, 1, 2, 0)}, {2, iso(0.5, S3 / 2, S3 / 2, -0.5, 0, 0)}}, {},
                 {P(2, 0), P(1, S3)})},
      {{}, 0}, 0, ShapeFix::None, 12);
  return G;
}

}  // namespace

const std::vector<WallpaperGroup>& builtin_groups() {
  static const std::vector<WallpaperGroup> groups = make_table();
  return groups;
}

}  // namespace orb
