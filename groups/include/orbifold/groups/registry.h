#pragma once
// Groups added at run time (from a JSON file or built in code) beside the built-in table. A
// registered group is found by find_group and listed by all_groups(), so everything that iterates
// the groups (the test kit, `orbifold groups`) runs it with no other edit.
#include <string>
#include <vector>

#include "orbifold/groups/group.h"

namespace orb {

/// Verifies `group` (require_valid) and adds it after the built-in groups. Its IUC name is its
/// key: it must not already name a group (built-in or registered) by IUC, Conway symbol or paper
/// type; its Conway symbol may repeat a built-in one (an alternative tile of the same group), and
/// find_group(conway) then still returns the built-in group. Throws ConfigError for an invalid
/// group or a taken name. The returned reference stays valid until the group is unregistered.
const WallpaperGroup& register_group(WallpaperGroup group);

/// Removes the registered group with this IUC name (case-insensitive); false if there is none.
/// Built-in groups cannot be removed.
bool unregister_group(const std::string& iuc);

/// The registered groups in registration order (not the built-in ones).
std::vector<const WallpaperGroup*> registered_groups();

/// builtin_groups() followed by registered_groups().
std::vector<const WallpaperGroup*> all_groups();

}  // namespace orb
