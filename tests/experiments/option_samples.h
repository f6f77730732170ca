#pragma once
// Sample values of option-table entries for the table-driven tests (JSON and CLI).
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <vector>
#include "orbifold/embeddings/option_table.h"

namespace orb::test {

inline std::vector<std::string> split_bar(const std::string& s) {
  std::vector<std::string> v;
  std::stringstream ss(s);
  std::string x;
  while (std::getline(ss, x, '|')) v.push_back(x);
  return v;
}

/// Values other than the default that the entry must accept (every value for enums).
template <class T>
inline std::vector<nlohmann::json> sample_values(const OptionSpec<T>& s) {
  const nlohmann::json d = s.write(T{});
  if (s.type == "bool") return {!d.get<bool>()};
  if (s.type == "integer") return {d.get<long long>() + 1};
  if (s.type == "number") return {d.get<double>() * 2 + 0.25};
  if (s.type == "2x2 matrix") return {nlohmann::json{{2.0, 0.0}, {0.0, 0.5}}};
  std::vector<nlohmann::json> v;
  for (const auto& x : split_bar(s.type)) v.push_back(x);
  EXPECT_GE(v.size(), 2u) << s.key << ": type '" << s.type << "' is neither a known type nor an enum";
  return v;
}

/// The CLI text giving the same value ("" for a flag).
inline std::string text_of(const nlohmann::json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_array()) return v[0][0].dump() + "," + v[0][1].dump() + "," + v[1][0].dump() + "," + v[1][1].dump();
  return v.dump();
}


/// The first sample value that is not the default.
template <class T>
nlohmann::json first_sample(const OptionSpec<T>& s) {
  for (const auto& v : sample_values(s))
    if (v != s.write(T{})) return v;
  return nullptr;
}

}  // namespace orb::test
