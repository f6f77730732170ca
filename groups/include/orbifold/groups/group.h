#pragma once
// A wallpaper group as data: one table entry per group (see groups/src/table.cpp and
// ../README.md "Adding a group"). The embedding solver consumes only this data; it has no
// per-group code. Conventions follow the project's wallpaper reference: tile vertices CCW,
// side i runs from vertex i to vertex i+1, a paired side's g maps it onto its twin with g(T)
// adjacent to T across the twin; endpoints reversed for det g = +1, same order for det g = -1.
#include <Eigen/Core>
#include <string>
#include <vector>
#include "orbifold/core/report.h"
#include "orbifold/groups/isometry.h"

namespace orb {

/// What a tile-vertex role stands for on the mesh.
enum class RoleKind {
  Cone,           ///< a user-marked interior vertex (cone point of the given order)
  Corner,         ///< a user-marked boundary vertex (corner reflector of the given order)
  Base,           ///< a vertex the cutter chooses where cut loops meet (torus, Klein bottle)
  BoundaryPoint,  ///< a boundary vertex the cutter chooses as a cut-path end
};
const char* to_string(RoleKind k);
const std::vector<RoleKind>& all_role_kinds();

/// A named tile-vertex role. Marks (Cone/Corner) are listed by the user in the order of
/// `mark_index` (the Conway-symbol order, e.g. 442: order-4, order-4, order-2).
struct Role {
  std::string name;    ///< e.g. "c1", "C4a", "b", "p"
  RoleKind kind = RoleKind::Cone;
  int order = 1;       ///< cone order k (angle 2pi/k) or corner order k (angle pi/k); 1 otherwise
  int mark_index = -1; ///< position in the user's mark list (Cone/Corner), else -1
  int boundary_loop = -1;  ///< BoundaryPoint: which boundary loop (0 or 1) for two-loop meshes, else -1
};

enum class SideKind { Paired, Mirror };
const char* to_string(SideKind k);
const std::vector<SideKind>& all_side_kinds();

struct TileVertex {
  std::string role;  ///< name of a Role; copies of one point share the role
  Eigen::Vector2d pos = Eigen::Vector2d::Zero();
};

struct TileSide {
  SideKind kind = SideKind::Paired;
  int twin = -1;  ///< Paired: index of the twin side (each pair is listed on both sides)
  /// Paired: maps this side onto the twin (the twin's g is the inverse).
  /// Mirror: the reflection in the side's supporting line.
  Isometry g;
};

/// Linear constraints e . u = e . pos(role) that remove the translations commuting with G.
struct Pin {
  std::string role;
  std::vector<Eigen::Vector2d> directions;
};

/// One basic tile with its side pairings.
struct Tile {
  std::string name;                  ///< e.g. "xx-A"
  std::vector<TileVertex> vertices;  ///< CCW
  std::vector<TileSide> sides;       ///< sides[i]: vertices[i] -> vertices[i+1 mod n]
  std::vector<Pin> pins;
  double area() const;
  /// The mirror image: (x,y) -> (x,-y), vertex order reversed, isometries conjugated.
  Tile mirrored() const;
};

/// How the cutter makes the mesh a disk whose boundary is the tile's polygon.
struct CutSpec {
  /// Roles joined by shortest paths in this order (marks, chosen boundary points, base).
  std::vector<std::string> path;
  /// Extra non-separating loops through the base role ("b") or the last path role.
  int loops = 0;
};

/// The affine/diagonal post-fix that chooses the tile shape by minimizing the LSCM energy.
enum class ShapeFix { None, Affine, Diagonal };
const char* to_string(ShapeFix s);
const std::vector<ShapeFix>& all_shape_fixes();

struct WallpaperGroup {
  std::string iuc;        ///< "p4"
  std::string conway;     ///< "442"
  int paper_type = 0;     ///< Aigerman-Lipman type 1..4 (i..iv), 0 if the paper has none
  std::string description;
  SurfaceType topology = SurfaceType::Sphere;  ///< required input topology
  std::vector<Role> roles;
  std::vector<Tile> tiles;  ///< tiles[0] is the primary; others are alternative cut patterns
  CutSpec cut;
  int moduli = 0;
  ShapeFix shape_fix = ShapeFix::None;
  int point_group_order = 1;

  /// Roles the user must mark (Cone/Corner), sorted by mark_index.
  std::vector<Role> marks() const;
  const Role& role(const std::string& name) const;  ///< throws InputError if absent
  /// "cones 4,4,2" / "corners 4,4,2" / "cone 4, corner 2" / "none".
  std::string marks_string() const;
};

/// All built-in groups, in a fixed order (the 17 wallpaper groups).
const std::vector<WallpaperGroup>& builtin_groups();
/// Looks up by Conway symbol ("442", "*442"), IUC name ("p4", "p4m") or paper type ("type1".."type4",
/// "i".."iv"). Throws InputError listing the valid names.
const WallpaperGroup& find_group(const std::string& name);

}  // namespace orb
