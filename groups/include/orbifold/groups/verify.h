#pragma once
// Static verification of wallpaper-group data (the checks of the wallpaper reference, section 6.1):
// polygon, side pairings, tiling of the plane by the generated group, vertex cycles and
// stabilisers against the declared roles, Euler characteristics and underlying topology, rebuilt
// Conway symbol, point group, lattice, pins, moduli and the cut spec. Used by the tests for every
// built-in group and by load_group_file for user groups.
#include <string>
#include <vector>

#include "orbifold/groups/group.h"
#include "orbifold/groups/group_elements.h"

namespace orb {

struct GroupCheck {
  bool ok = true;                     ///< failures.empty()
  std::vector<std::string> failures;  ///< one line each, naming the tile / side / vertex
  std::vector<std::string> notes;     ///< what was found (element counts, lattice, classes...)
};

/// Runs every check on every tile of the group; never throws for bad data.
GroupCheck verify_group(const WallpaperGroup& group);

/// Throws ConfigError "group <conway> (<iuc>) is invalid: <failure>; <failure>; ..." unless
/// verify_group passes.
void require_valid(const WallpaperGroup& group);

}  // namespace orb
