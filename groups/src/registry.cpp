// Run-time group registry: a list of verified user groups searched after the built-in table.
#include "orbifold/groups/registry.h"

#include <algorithm>
#include <cctype>
#include <list>
#include <mutex>

#include "orbifold/core/errors.h"
#include "orbifold/groups/verify.h"

namespace orb {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// std::list: references to the groups stay valid while others are added or removed.
std::list<WallpaperGroup>& registry() {
  static std::list<WallpaperGroup> groups;
  return groups;
}
std::recursive_mutex& registry_mutex() {  // register_group looks names up through find_group
  static std::recursive_mutex m;
  return m;
}

bool names_a_group(const std::string& name) {
  try {
    find_group(name);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace

const WallpaperGroup& register_group(WallpaperGroup group) {
  require_valid(group);
  std::lock_guard<std::recursive_mutex> lock(registry_mutex());
  if (names_a_group(group.iuc))
    throw ConfigError("cannot register group " + group.conway + " (" + group.iuc + "): the name '" + group.iuc +
                      "' already names a group (" + find_group(group.iuc).conway + " / " + find_group(group.iuc).iuc +
                      "); give it a new IUC name");
  registry().push_back(std::move(group));
  return registry().back();
}

bool unregister_group(const std::string& iuc) {
  std::lock_guard<std::recursive_mutex> lock(registry_mutex());
  auto& r = registry();
  const auto it = std::find_if(r.begin(), r.end(), [&](const WallpaperGroup& g) { return lower(g.iuc) == lower(iuc); });
  if (it == r.end()) return false;
  r.erase(it);
  return true;
}

std::vector<const WallpaperGroup*> registered_groups() {
  std::lock_guard<std::recursive_mutex> lock(registry_mutex());
  std::vector<const WallpaperGroup*> out;
  for (const WallpaperGroup& g : registry()) out.push_back(&g);
  return out;
}

std::vector<const WallpaperGroup*> all_groups() {
  std::vector<const WallpaperGroup*> out;
  for (const WallpaperGroup& g : builtin_groups()) out.push_back(&g);
  for (const WallpaperGroup* g : registered_groups()) out.push_back(g);
  return out;
}

}  // namespace orb
