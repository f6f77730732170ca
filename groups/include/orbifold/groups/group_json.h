#pragma once
// JSON form of a wallpaper group (format: groups/data/README.md). Export and import use the same
// format; numbers may be JSON numbers or strings holding simple expressions ("sqrt(3)/2").
#include <nlohmann/json.hpp>
#include <string>

#include "orbifold/groups/group.h"

namespace orb {

/// The group as JSON. Values that are exactly a small fraction or a rational multiple of sqrt(3)
/// or sqrt(2) are written as expression strings ("-1/2", "sqrt(3)/2") when re-reading them gives
/// the identical double; everything else as a JSON number. group_from_json(group_to_json(g)) == g.
nlohmann::json group_to_json(const WallpaperGroup& group);

/// Strict reader: unknown keys, missing required keys and wrong types throw ConfigError
/// "<source>: <key path>: <problem>" (e.g. "tiles[0].sides[2].g.A: expected 2x2 array of numbers").
/// Does not verify the group (see verify_group / load_group_file).
WallpaperGroup group_from_json(const nlohmann::json& j, const std::string& source);

/// Reads, parses and verifies a group file. Throws IOError if it cannot be read, ConfigError for
/// bad JSON or a group that fails verify_group (message lists the failures).
WallpaperGroup load_group_file(const std::string& path);

/// Evaluates a number expression: + - * / parentheses, sqrt(...), pi, decimal numbers
/// ("sqrt(3)/2", "-1/2", "2*(1+sqrt(2))"). Throws InputError naming the position on a syntax
/// error, a negative sqrt argument, division by zero or a non-finite result.
double eval_number_expression(const std::string& text);

}  // namespace orb
