// The non-template parts of option_table.h: dotted keys in JSON objects, unknown-key checks.
#include "orbifold/embeddings/option_table.h"

using nlohmann::json;

namespace orb {

namespace {

std::string joined(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

std::vector<std::string> split_dots(const std::string& k) {
  std::vector<std::string> parts;
  size_t b = 0;
  for (size_t e; (e = k.find('.', b)) != std::string::npos; b = e + 1) parts.push_back(k.substr(b, e - b));
  parts.push_back(k.substr(b));
  return parts;
}

}  // namespace

const json* json_at_key(const json& obj, const std::string& dotted_key) {
  const json* cur = &obj;
  for (const auto& part : split_dots(dotted_key)) {
    if (!cur->is_object()) return nullptr;
    auto it = cur->find(part);
    if (it == cur->end()) return nullptr;
    cur = &*it;
  }
  return cur;
}

void json_set_key(json& obj, const std::string& dotted_key, json value) {
  json* cur = &obj;
  const auto parts = split_dots(dotted_key);
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    json& next = (*cur)[parts[i]];
    if (!next.is_object()) next = json::object();
    cur = &next;
  }
  (*cur)[parts.back()] = std::move(value);
}

void check_keys_in(const std::set<std::string>& keys, const json& obj, const std::string& path) {
  // Walks obj; `prefix` is the dotted key of the sub-object being checked ("" at the top).
  auto walk = [&](const auto& self, const json& o, const std::string& prefix) -> void {
    for (auto it = o.begin(); it != o.end(); ++it) {
      const std::string k = prefix.empty() ? it.key() : prefix + "." + it.key();
      if (keys.count(k)) continue;
      bool is_group = false;
      for (const auto& known : keys) is_group = is_group || known.rfind(k + ".", 0) == 0;
      if (is_group) {
        if (!it->is_object()) throw ConfigError(joined(path, k) + ": expected an object, found " + it->dump());
        self(self, *it, k);
        continue;
      }
      std::string all;
      for (const auto& known : keys)
        if (prefix.empty() || known.rfind(prefix + ".", 0) == 0) all += (all.empty() ? "" : ", ") + known;
      throw ConfigError(joined(path, k) + ": unknown key (expected one of: " + all + ")");
    }
  };
  walk(walk, obj, "");
}

}  // namespace orb
