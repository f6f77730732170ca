#pragma once
// Small helpers shared by the bench executables (orbifold_bench, orbifold_e2e_bench): the options
// and argument loop they share, argument lists, JSON files of child runs, temporary folders,
// markdown rows. Bench code only.
#include <cstdint>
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

/// The options both bench executables take (the base of their Options). Case: a struct with
/// `file` (a mesh file; empty: an icosphere), `target` (its vertex count) and `cones`.
template <class Case>
struct CommonOptions {
  std::vector<Case> cases;         ///< --sizes (icospheres) first, then each --mesh [--cones]
  std::string group = "442";       ///< --group
  int repeat = 1;                  ///< --repeat (>= 1)
  std::string json_out;            ///< --json
  double noise = 0.2;              ///< --noise of the icospheres
  std::uint64_t seed = 1;          ///< --seed of the icospheres
  std::string cgal = "auto";       ///< --cgal: auto (beside this executable), off, or a path
  int cgal_max_vertices = 700000;  ///< --cgal-max-vertices: skip the CGAL peer above this
};

/// The argument loop of a bench executable: -h / --help calls usage(""); the arguments of
/// CommonOptions fill `o`; any other goes to own(a, next, rest), which returns false for an
/// unknown one (then usage("unknown argument 'a'")). next() is the argument after a
/// (usage("missing value after a") if none); rest() all those after a, and ends the loop. Without
/// --sizes and --mesh the cases are icospheres of 10000, 40000, 160000 and 650000 vertices.
template <class Case, class Own>
void parse_bench_args(int argc, char** argv, void (*usage)(const std::string&), CommonOptions<Case>& o, Own&& own) {
  std::vector<int> sizes;
  bool sizes_given = false;
  std::vector<Case> meshes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage("missing value after " + a);
      return argv[++i];
    };
    bool ended = false;
    const auto rest = [&]() {
      ended = true;
      return std::vector<std::string>(argv + i + 1, argv + argc);
    };
    if (a == "-h" || a == "--help") usage("");
    else if (a == "--sizes") { sizes = parse_int_list(next(), "--sizes", usage); sizes_given = true; }
    else if (a == "--mesh") { Case c; c.file = next(); meshes.push_back(c); }
    else if (a == "--cones") {
      if (meshes.empty()) usage("--cones must follow a --mesh");
      meshes.back().cones = parse_int_list(next(), "--cones", usage);
    }
    else if (a == "--group") o.group = next();
    else if (a == "--repeat") { o.repeat = std::atoi(next().c_str()); if (o.repeat < 1) usage("--repeat must be >= 1"); }
    else if (a == "--json") o.json_out = next();
    else if (a == "--noise") o.noise = std::atof(next().c_str());
    else if (a == "--seed") o.seed = std::strtoull(next().c_str(), nullptr, 10);
    else if (a == "--cgal") o.cgal = next();
    else if (a == "--cgal-max-vertices") o.cgal_max_vertices = std::atoi(next().c_str());
    else if (!own(a, next, rest)) usage("unknown argument '" + a + "'");
    if (ended) break;
  }
  if (!sizes_given && meshes.empty()) sizes = {10000, 40000, 160000, 650000};
  for (int n : sizes) {
    if (n < 1) usage("sizes must be positive");
    Case c;
    c.target = n;
    o.cases.push_back(c);
  }
  for (auto& m : meshes) o.cases.push_back(m);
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
