#pragma once
// The one way a mark is named to a user (pictures, listings): its position in the mark list, its
// role name in the group table (as `orbifold groups --json` and summary.json list it) and what it
// is, e.g. "1 c1: cone 4", "2 C4b: corner 4". The same rule for every group.
#include <string>

#include "orbifold/groups/group.h"

namespace orb {

/// "<mark_index + 1> <name>: <kind> <order>" for a cone or corner; the bare name for other roles.
std::string mark_label(const Role& role);

}  // namespace orb
