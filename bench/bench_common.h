#pragma once
// Small helpers shared by the bench executables (orbifold_bench, orbifold_e2e_bench): argument
// lists, JSON files of child runs, temporary folders, markdown rows. Bench code only.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>
#include "orbifold/core/errors.h"

namespace orb::bench {

/// "10000,40000" -> {10000, 40000} (empty items skipped); a bad item calls usage with a message naming it.
inline std::vector<int> parse_int_list(const std::string& s, const char* what, void (*usage)(const std::string&)) {
  std::vector<int> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (item.empty()) continue;
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (*end != 0 || v < 0 || v > std::numeric_limits<int>::max()) usage(std::string("bad ") + what + " entry '" + item + "'");
    out.push_back(static_cast<int>(v));
  }
  return out;
}

/// The JSON in path, or null when it is missing or not JSON (a child that died before writing it).
inline nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return nullptr;
  try {
    nlohmann::json j;
    in >> j;
    return j;
  } catch (const std::exception&) {
    return nullptr;
  }
}

/// A new folder $TMPDIR/<prefix>.XXXXXX (or /tmp). Throws orb::IOError.
inline std::string make_tmpdir(const std::string& prefix) {
  const char* base = std::getenv("TMPDIR");
  std::string tmpl = std::string(base && *base ? base : "/tmp") + "/" + prefix + ".XXXXXX";
  std::vector<char> b(tmpl.begin(), tmpl.end());
  b.push_back(0);
  if (!mkdtemp(b.data())) throw orb::IOError("cannot create a temporary folder from " + tmpl);
  return b.data();
}

/// CGAL's Orbifold_Tutte_parameterizer_3 orbifold type of a Conway name; "" for groups CGAL lacks.
inline std::string cgal_type_for(const std::string& conway) {
  if (conway == "442") return "square";
  if (conway == "333") return "diamond";
  if (conway == "632") return "triangle";
  if (conway == "2222") return "parallelogram";
  return "";
}

/// One markdown table row on stdout.
inline void print_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const auto& c : cells) s += " " + c + " |";
  std::printf("%s\n", s.c_str());
}

}  // namespace orb::bench
