#pragma once
// One enum <-> name table: a static array of {value, name} pairs and the lookups that every
// to_string / *_from_string / all_* of the libraries is made of. An enum's .cpp has
//   constexpr NameEntry<E> kNames[] = {{E::A, "a"}, ...};
//   ORB_DEFINE_NAME_TABLE(E, "what", kNames, all_es)   // name_table<E>(), to_string(E), all_es()
//   E e_from_string(const std::string& s) { return value_of<E>(s); }   // if it is parsed
// and its header declares them (template <> const NameTable<E>& name_table<E>();).
// tests/analysis/test_name_tables.cpp checks every table: round trip, unique names, the error.
#include <cstddef>
#include <string>
#include <vector>
#include "orbifold/core/errors.h"

namespace orb {

template <class E>
struct NameEntry {
  E value;
  const char* name;
};

/// A view of a static array of {value, name} pairs; `what` names the table in error messages.
template <class E>
class NameTable {
public:
  template <std::size_t N>
  constexpr NameTable(const char* what, const NameEntry<E> (&entries)[N]) : what_(what), entries_(entries), size_(N) {}

  const char* what() const { return what_; }
  const NameEntry<E>* begin() const { return entries_; }
  const NameEntry<E>* end() const { return entries_ + size_; }
  std::size_t size() const { return size_; }

  /// The name of v. A value missing from the table is a bug (ORB_ASSERT: InternalError).
  const char* name_of(E v) const {
    for (const auto& e : *this)
      if (e.value == v) return e.name;
    ORB_ASSERT(false, std::string(what_) + ": value " + std::to_string(static_cast<long>(v)) + " missing from its name table");
    return "";
  }
  /// The entry named s, nullptr if none.
  const NameEntry<E>* find(const std::string& s) const {
    for (const auto& e : *this)
      if (s == e.name) return &e;
    return nullptr;
  }
  /// The value named s. Throws InputError "unknown <what> '<s>' (valid: a, b, c)".
  E value_of(const std::string& s) const {
    if (const NameEntry<E>* e = find(s)) return e->value;
    throw InputError("unknown " + std::string(what_) + " '" + s + "' (valid: " + names() + ")");
  }
  /// Every name in table order, joined by sep ("a, b, c").
  std::string names(const char* sep = ", ") const {
    std::string s;
    for (const auto& e : *this) s += (s.empty() ? "" : sep) + std::string(e.name);
    return s;
  }
  /// Every value in table order.
  std::vector<E> values() const {
    std::vector<E> v;
    for (const auto& e : *this) v.push_back(e.value);
    return v;
  }

private:
  const char* what_;
  const NameEntry<E>* entries_;
  std::size_t size_;
};

/// The table of enum E; specialized (declared in E's header, defined in its .cpp) for each enum.
template <class E>
const NameTable<E>& name_table();

/// Shorthands over name_table<E>(): the name of v, the value named s (throws InputError listing
/// the valid names), every value in table order.
template <class E>
const char* name_of(E v) {
  return name_table<E>().name_of(v);
}
template <class E>
E value_of(const std::string& s) {
  return name_table<E>().value_of(s);
}
template <class E>
const std::vector<E>& all_values() {
  static const std::vector<E> v = name_table<E>().values();
  return v;
}

/// The element of a sequence of records with a `name` member (const char* or std::string) named s.
/// Throws InputError "unknown <what> '<s>' (valid: a, b, c)". For tables whose rows carry more
/// than a name (the measure table, the experiment kinds).
template <class Seq>
const auto& find_named(const Seq& rows, const std::string& s, const char* what) {
  for (const auto& r : rows)
    if (s == r.name) return r;
  std::string valid;
  for (const auto& r : rows) valid += (valid.empty() ? "" : ", ") + std::string(r.name);
  throw InputError("unknown " + std::string(what) + " '" + s + "' (valid: " + valid + ")");
}

}  // namespace orb

/// In namespace orb: defines name_table<E>() over the NameEntry array `entries` (named `what` in
/// errors), `const char* to_string(E)` and `const std::vector<E>& all_fn()` (every value, in order).
#define ORB_DEFINE_NAME_TABLE(E, what, entries, all_fn)                                  \
  template <>                                                                            \
  const ::orb::NameTable<E>& name_table<E>() {                                           \
    static constexpr ::orb::NameTable<E> table{what, entries};                          \
    return table;                                                                        \
  }                                                                                      \
  const char* to_string(E v) { return ::orb::name_of(v); }                               \
  const std::vector<E>& all_fn() { return ::orb::all_values<E>(); }
