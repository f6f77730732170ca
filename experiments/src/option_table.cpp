// Generic reading, writing and key checking over an option table (option_table.h).
#include "orbifold/experiments/option_table.h"
#include <set>
#include "orbifold/core/errors.h"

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

template <class T>
void read_options(const std::vector<OptionSpec<T>>& table, const json& obj, const std::string& path, T& out) {
  for (const auto& s : table) {
    const json* v = json_at_key(obj, s.key);
    if (!v) continue;
    try {
      s.read(*v, out);
    } catch (const InputError& e) {
      throw ConfigError(joined(path, s.key) + ": " + e.what());
    }
  }
}

template <class T>
json write_options(const std::vector<OptionSpec<T>>& table, const T& o) {
  json j = json::object();
  for (const auto& s : table) json_set_key(j, s.key, s.write(o));
  return j;
}

template <class T>
void check_known_keys(const std::vector<OptionSpec<T>>& table, const json& obj, const std::string& path,
                      const std::vector<std::string>& extra_keys) {
  std::set<std::string> keys(extra_keys.begin(), extra_keys.end());
  for (const auto& s : table) keys.insert(s.key);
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

template void read_options(const std::vector<OptionSpec<EmbedOptions>>&, const json&, const std::string&, EmbedOptions&);
template void read_options(const std::vector<OptionSpec<OutputOptions>>&, const json&, const std::string&, OutputOptions&);
template json write_options(const std::vector<OptionSpec<EmbedOptions>>&, const EmbedOptions&);
template json write_options(const std::vector<OptionSpec<OutputOptions>>&, const OutputOptions&);
template void check_known_keys(const std::vector<OptionSpec<EmbedOptions>>&, const json&, const std::string&,
                               const std::vector<std::string>&);
template void check_known_keys(const std::vector<OptionSpec<OutputOptions>>&, const json&, const std::string&,
                               const std::vector<std::string>&);

}  // namespace orb
