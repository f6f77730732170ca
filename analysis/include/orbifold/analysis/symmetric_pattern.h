#pragma once
// Planar patterns invariant under a wallpaper group (the paper's Fig. 14): a lattice-periodic
// motif averaged over the group's point group, so that P(g x) = P(x) for every element g. Pulled
// back through an orbifold embedding it is seamless on the surface by construction.
#include <cstdint>
#include <string>
#include <vector>
#include <Eigen/Core>
#include "orbifold/analysis/colour_map.h"
#include "orbifold/analysis/image.h"
#include "orbifold/groups/group.h"
#include "orbifold/core/name_table.h"

namespace orb {

/// The built-in motifs (an image is given as a file instead).
enum class PatternKind { Stripes, Squares, Triangles, Hexagons, Checker, Image };
const char* to_string(PatternKind k);  ///< "stripes", "squares", "triangles", "hexagons", "checker", "image"
const std::vector<PatternKind>& all_pattern_kinds();
/// Inverse of to_string; throws InputError listing the names.
PatternKind pattern_kind_from_string(const std::string& s);
template <> const NameTable<PatternKind>& name_table<PatternKind>();  ///< core/name_table.h

/// The group of a tile as a pattern needs it: the translation lattice (columns of `lattice`,
/// reduced: two shortest independent translations, det > 0, angle <= 90 degrees), an origin, and
/// one element per coset of the translations (the point group, identity first).
struct GroupFrame {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();
  Eigen::Matrix2d lattice = Eigen::Matrix2d::Identity();
  std::vector<Isometry> cosets;
};
/// origin: the first mark's tile point (the highest-order cone of the sphere groups), else the
/// tile's first vertex. Throws ConfigError if the tile's maps do not give a 2D lattice.
GroupFrame group_frame(const WallpaperGroup& group, const Tile& tile);

struct PatternOptions {
  PatternKind kind = PatternKind::Squares;
  int scale = 2;            ///< motif repeats per lattice period (>= 1, integer: keeps the group's symmetry)
  std::string image;        ///< PNG for kind Image (repeated once per 1/scale lattice cell)
  bool valid(std::string* why) const;
};

/// A pattern invariant under the group of `frame`.
class SymmetricPattern {
public:
  /// Throws InputError on bad options, IOError if the image cannot be read.
  SymmetricPattern(GroupFrame frame, const PatternOptions& options);
  /// The colour at plane point x (the embedding's coordinates).
  Rgb colour(const Eigen::Vector2d& x) const;
  /// Texture coordinates of x: lattice coordinates L^-1 (x - origin); the unit square is one
  /// lattice cell, so a texture of one cell repeats (period 1 in u and v) into the pattern.
  Eigen::Vector2d texture_coordinates(const Eigen::Vector2d& x) const;
  /// The texture of one lattice cell: pixel (i, j) shows texture coordinates ((i + .5) / w,
  /// 1 - (j + .5) / h) (v up, as OBJ texture coordinates).
  Image texture(int width, int height) const;
  const GroupFrame& frame() const { return frame_; }

private:
  Rgb motif(const Eigen::Vector2d& x) const;  ///< lattice-periodic, not yet averaged
  GroupFrame frame_;
  PatternOptions options_;
  Image image_;
};

}  // namespace orb
