#include "orbifold/groups/group.h"
#include "orbifold/groups/registry.h"

#include <algorithm>
#include <cctype>
#include <sstream>

#include "orbifold/core/errors.h"

namespace orb {

namespace {

constexpr NameEntry<RoleKind> kRoleKinds[] = {{RoleKind::Cone, "cone"},
                                              {RoleKind::Corner, "corner"},
                                              {RoleKind::Base, "base"},
                                              {RoleKind::BoundaryPoint, "boundary_point"}};
constexpr NameEntry<SideKind> kSideKinds[] = {{SideKind::Paired, "paired"}, {SideKind::Mirror, "mirror"}};
constexpr NameEntry<ShapeFix> kShapeFixes[] = {
    {ShapeFix::None, "none"}, {ShapeFix::Affine, "affine"}, {ShapeFix::Diagonal, "diagonal"}};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string join_ints(const std::vector<int>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

}  // namespace

ORB_DEFINE_NAME_TABLE(RoleKind, "role kind", kRoleKinds, all_role_kinds)
RoleKind role_kind_from_string(const std::string& s) { return value_of<RoleKind>(s); }
ORB_DEFINE_NAME_TABLE(SideKind, "side kind", kSideKinds, all_side_kinds)
SideKind side_kind_from_string(const std::string& s) { return value_of<SideKind>(s); }
ORB_DEFINE_NAME_TABLE(ShapeFix, "shape fix", kShapeFixes, all_shape_fixes)
ShapeFix shape_fix_from_string(const std::string& s) { return value_of<ShapeFix>(s); }

double Tile::area() const {
  double a = 0.0;
  const size_t n = vertices.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& p = vertices[i].pos;
    const Eigen::Vector2d& q = vertices[(i + 1) % n].pos;
    a += p.x() * q.y() - p.y() * q.x();
  }
  return 0.5 * a;
}

Tile Tile::mirrored() const {
  // M = diag(1,-1). New vertex k = M * old vertex (n-k) mod n, so new side k runs along old side
  // n-1-k backwards; side maps are conjugated by M (M g M keeps det and the endpoint rule).
  Eigen::Matrix2d M;
  M << 1, 0, 0, -1;
  const int n = static_cast<int>(vertices.size());
  Tile m;
  m.name = name + "-mirrored";
  for (int k = 0; k < n; ++k) {
    TileVertex v = vertices[(n - k) % n];
    v.pos = M * v.pos;
    m.vertices.push_back(v);
  }
  const int ns = static_cast<int>(sides.size());
  for (int k = 0; k < ns; ++k) {
    const TileSide& old = sides[ns - 1 - k];
    TileSide s;
    s.kind = old.kind;
    s.twin = (old.kind == SideKind::Paired && old.twin >= 0 && old.twin < ns) ? ns - 1 - old.twin : old.twin;
    s.g.A = M * old.g.A * M;
    s.g.t = M * old.g.t;
    m.sides.push_back(s);
  }
  for (const Pin& p : pins) {
    Pin q{p.role, {}};
    for (const auto& d : p.directions) q.directions.push_back(M * d);
    m.pins.push_back(q);
  }
  for (const auto& b : lattice) m.lattice.push_back(M * b);
  return m;
}

std::vector<Role> WallpaperGroup::marks() const {
  std::vector<Role> m;
  for (const Role& r : roles)
    if (r.kind == RoleKind::Cone || r.kind == RoleKind::Corner) m.push_back(r);
  std::stable_sort(m.begin(), m.end(), [](const Role& a, const Role& b) { return a.mark_index < b.mark_index; });
  return m;
}

const Role& WallpaperGroup::role(const std::string& name) const {
  try {
    return find_named(roles, name, "role");
  } catch (const InputError& e) {
    throw InputError("group " + conway + " (" + iuc + "): " + e.what());
  }
}

const Tile& WallpaperGroup::tile(const std::string& name) const {
  try {
    return find_named(tiles, name, "tile");
  } catch (const InputError& e) {
    throw InputError("group " + conway + " (" + iuc + "): " + e.what());
  }
}

std::string WallpaperGroup::marks_string() const {
  std::vector<int> cones, corners;
  for (const Role& r : marks()) (r.kind == RoleKind::Cone ? cones : corners).push_back(r.order);
  std::string s;
  if (!cones.empty()) s += (cones.size() == 1 ? "cone " : "cones ") + join_ints(cones);
  if (!corners.empty()) s += (s.empty() ? "" : ", ") + std::string(corners.size() == 1 ? "corner " : "corners ") + join_ints(corners);
  return s.empty() ? "none" : s;
}

const WallpaperGroup& find_group(const std::string& name) {
  static const char* const kRoman[] = {"i", "ii", "iii", "iv"};
  const std::string key = lower(name);
  int type = 0;
  for (int k = 1; k <= 4; ++k)
    if (key == "type" + std::to_string(k) || key == kRoman[k - 1]) type = k;
  const auto& groups = builtin_groups();
  for (const WallpaperGroup& g : groups) {
    if (name == g.conway || key == lower(g.iuc) || key == lower(g.conway)) return g;
    if (type != 0 && g.paper_type == type) return g;
  }
  for (const WallpaperGroup* g : registered_groups())  // run-time groups (registry.h), by IUC name
    if (key == lower(g->iuc)) return *g;
  std::ostringstream s;
  s << "unknown wallpaper group '" << name << "'; valid names (Conway / IUC):";
  for (size_t i = 0; i < groups.size(); ++i) s << (i ? ", " : " ") << groups[i].conway << " / " << groups[i].iuc;
  for (const WallpaperGroup* g : registered_groups()) s << ", " << g->conway << " / " << g->iuc << " (registered)";
  s << "; paper types type1..type4 or i..iv";
  throw InputError(s.str());
}

}  // namespace orb
