#pragma once
// Builders for OptionSpec entries (option_table.h): one call per option in the tables.
// `get` is a lambda `(T&) -> member&` naming the field.
#include <charconv>
#include <string>
#include <vector>
#include "orbifold/core/errors.h"
#include "orbifold/embeddings/option_table.h"

namespace orb::detail {

inline double number_from_text(const std::string& t) {
  double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    throw InputError("'" + t + "' is not a number");
  return v;
}
inline long long integer_from_text(const std::string& t) {
  long long v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size())
    throw InputError("'" + t + "' is not an integer");
  return v;
}

template <class T, class Get>
OptionSpec<T> number_option(std::string key, std::string flag, std::string help, Get get) {
  OptionSpec<T> s{std::move(key), std::move(flag), "number", std::move(help), {}, {}, {}};
  s.read = [get](const nlohmann::json& v, T& o) {
    if (!v.is_number()) throw InputError("expected a number, found " + v.dump());
    get(o) = v.get<double>();
  };
  s.write = [get](const T& o) { return nlohmann::json(get(const_cast<T&>(o))); };
  s.parse_text = [](const std::string& t) { return nlohmann::json(number_from_text(t)); };
  return s;
}

/// An int field (`lo`: smallest value the JSON form accepts; `valid()` checks the rest).
template <class T, class Get>
OptionSpec<T> integer_option(std::string key, std::string flag, std::string help, Get get,
                             long long lo = -2147483647LL) {
  OptionSpec<T> s{std::move(key), std::move(flag), "integer", std::move(help), {}, {}, {}};
  s.read = [get, lo](const nlohmann::json& v, T& o) {
    if (!v.is_number_integer()) throw InputError("expected an integer, found " + v.dump());
    const long long x = v.get<long long>();
    if (x < lo || x > 2147483647LL)
      throw InputError("expected an integer >= " + std::to_string(lo) + ", found " + v.dump());
    get(o) = static_cast<std::decay_t<decltype(get(o))>>(x);
  };
  s.write = [get](const T& o) { return nlohmann::json(get(const_cast<T&>(o))); };
  s.parse_text = [](const std::string& t) { return nlohmann::json(integer_from_text(t)); };
  return s;
}

template <class T, class Get>
OptionSpec<T> bool_option(std::string key, std::string flag, std::string help, Get get) {
  OptionSpec<T> s{std::move(key), std::move(flag), "bool", std::move(help), {}, {}, {}};
  s.read = [get](const nlohmann::json& v, T& o) {
    if (!v.is_boolean()) throw InputError("expected true or false, found " + v.dump());
    get(o) = v.get<bool>();
  };
  s.write = [get](const T& o) { return nlohmann::json(get(const_cast<T&>(o))); };
  return s;  // no parse_text: a CLI flag
}

/// An enum with the project's string table: all() lists the values, to_string / from_string
/// convert (from_string throws InputError listing the values).
template <class T, class E, class Get>
OptionSpec<T> enum_option(std::string key, std::string flag, std::string help, Get get,
                          const std::vector<E>& (*all)(), const char* (*to_str)(E), E (*from_str)(const std::string&)) {
  std::string type;
  for (E e : all()) type += (type.empty() ? "" : "|") + std::string(to_str(e));
  OptionSpec<T> s{std::move(key), std::move(flag), type, std::move(help), {}, {}, {}};
  s.read = [get, from_str](const nlohmann::json& v, T& o) {
    if (!v.is_string()) throw InputError("expected a string, found " + v.dump());
    get(o) = from_str(v.get<std::string>());
  };
  s.write = [get, to_str](const T& o) { return nlohmann::json(to_str(get(const_cast<T&>(o)))); };
  s.parse_text = [](const std::string& t) { return nlohmann::json(t); };
  return s;
}

}  // namespace orb::detail
