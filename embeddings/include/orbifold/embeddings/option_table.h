#pragma once
// One declarative table per options struct: each entry is one option (JSON key, CLI flag, type,
// help, JSON read/write, CLI text form). JSON parsing, validation messages, defaults,
// config.resolved.json, EmbedResult's options record, the CLI flags of `orbifold embed` and the
// README's option list all come from these tables. Adding a run option = one line in
// run_option_table() (embeddings/src/run_option_table.cpp). The output options' table is in
// experiments (outputs.h).
#include <functional>
#include <set>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/embed.h"

namespace orb {

template <class T>
struct OptionSpec {
  std::string key;   ///< JSON key; "a.b" is key "b" of the object "a" (e.g. "amg.strength")
  std::string flag;  ///< CLI flag(s) for CLI11, e.g. "--weights,-w"; a bool flag "--no-x" sets false, "--x" true
  std::string type;  ///< shown in help and README: "cotan|mvc|uniform", "number", "integer", "bool", ...
  std::string help;  ///< one line
  /// Reads a JSON value into the struct; throws InputError saying what is wrong with the value.
  std::function<void(const nlohmann::json&, T&)> read;
  std::function<nlohmann::json(const T&)> write;
  /// CLI text to the JSON value `read` takes; throws InputError. Empty for bool flags.
  std::function<nlohmann::json(const std::string&)> parse_text;
  bool is_flag() const { return !parse_text; }
  std::string first_flag() const { return flag.substr(0, flag.find(',')); }
};

/// Every EmbedOptions field, in README order.
const std::vector<OptionSpec<EmbedOptions>>& run_option_table();

/// The entry with this key, or nullptr.
template <class T>
const OptionSpec<T>* find_option(const std::vector<OptionSpec<T>>& table, const std::string& key) {
  for (const auto& s : table)
    if (s.key == key) return &s;
  return nullptr;
}

/// The value of a dotted key in a JSON object (nullptr when absent).
const nlohmann::json* json_at_key(const nlohmann::json& obj, const std::string& dotted_key);
/// Sets a dotted key, creating the intermediate objects.
void json_set_key(nlohmann::json& obj, const std::string& dotted_key, nlohmann::json value);

/// Reads every table key present in `obj` into `out` (others untouched). `path` prefixes the
/// key in messages ("runs[0]"). Throws ConfigError "<path>.<key>: <what is wrong>".
template <class T>
void read_options(const std::vector<OptionSpec<T>>& table, const nlohmann::json& obj, const std::string& path, T& out) {
  for (const auto& s : table) {
    const nlohmann::json* v = json_at_key(obj, s.key);
    if (!v) continue;
    try {
      s.read(*v, out);
    } catch (const InputError& e) {
      throw ConfigError((path.empty() ? s.key : path + "." + s.key) + ": " + e.what());
    }
  }
}

/// Every table key with its value in `o` (nested objects for dotted keys).
template <class T>
nlohmann::json write_options(const std::vector<OptionSpec<T>>& table, const T& o) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& s : table) json_set_key(j, s.key, s.write(o));
  return j;
}

/// Throws ConfigError "<path>.<key>: unknown key (expected one of: ...)" for a key of `obj` not in
/// `keys` (dotted keys "a.b" are looked for in the sub-object "a").
void check_keys_in(const std::set<std::string>& keys, const nlohmann::json& obj, const std::string& path);

/// check_keys_in over the table's keys and `extra_keys` (dotted keys are looked for in sub-objects).
template <class T>
void check_known_keys(const std::vector<OptionSpec<T>>& table, const nlohmann::json& obj, const std::string& path,
                      const std::vector<std::string>& extra_keys) {
  std::set<std::string> keys(extra_keys.begin(), extra_keys.end());
  for (const auto& s : table) keys.insert(s.key);
  check_keys_in(keys, obj, path);
}

/// "cotan" / "1e-12" / "true" / "[[1, 0], [0, 1]]": the default of every entry, for help texts.
template <class T>
std::string default_text(const OptionSpec<T>& s) {
  const nlohmann::json v = s.write(T{});
  return v.is_string() ? v.get<std::string>() : v.dump();
}

}  // namespace orb
