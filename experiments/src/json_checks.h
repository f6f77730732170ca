#pragma once
// Strict typed reads of experiment JSON with the key path in every message (ConfigError).
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/core/errors.h"

namespace orb::detail {

inline std::string key_path(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

inline void expect_object(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object())
    throw ConfigError((path.empty() ? std::string("experiment") : path) + ": expected an object, found " +
                      std::string(j.type_name()));
}

/// Every key of `j` must be in `allowed`.
inline void only_keys(const nlohmann::json& j, const std::string& path, const std::vector<std::string>& allowed) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == it.key();
    if (ok) continue;
    std::string all;
    for (const auto& a : allowed) all += (all.empty() ? "" : ", ") + a;
    throw ConfigError(key_path(path, it.key()) + ": unknown key (expected one of: " + all + ")");
  }
}

inline void read_string(const nlohmann::json& j, const std::string& path, const std::string& key, std::string& out) {
  auto it = j.find(key);
  if (it == j.end()) return;
  if (!it->is_string()) throw ConfigError(key_path(path, key) + ": expected a string, found " + it->dump());
  out = it->get<std::string>();
}

inline void read_bool(const nlohmann::json& j, const std::string& path, const std::string& key, bool& out) {
  auto it = j.find(key);
  if (it == j.end()) return;
  if (!it->is_boolean()) throw ConfigError(key_path(path, key) + ": expected true or false, found " + it->dump());
  out = it->get<bool>();
}

}  // namespace orb::detail
