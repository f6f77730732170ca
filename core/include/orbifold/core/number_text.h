#pragma once
// Numbers as text for every writer (meshes, CSV, PLY): the shortest decimal form that reads back
// to the same double (std::to_chars), integers without locale. Appends to a string buffer.
#include <charconv>
#include <string>

namespace orb {

/// Appends the shortest round-trip form of x ("0.1", "1e-300", "inf", "-inf", "nan").
inline void append_shortest(std::string& s, double x) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, r.ptr);
}

/// Appends x in decimal.
inline void append_integer(std::string& s, long long x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  s.append(buf, r.ptr);
}

/// The shortest round-trip form of x as a string.
inline std::string shortest_text(double x) {
  std::string s;
  append_shortest(s, x);
  return s;
}

}  // namespace orb
