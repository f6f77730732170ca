#pragma once
// Access to the shared real meshes (../shared/meshes and its MANIFEST.tsv) for every test layer.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace orb::test {

/// $ORB_SHARED_DIR when set (as the README says), else the CMake setting ORB_SHARED_DIR.
inline std::string shared_dir() {
  const char* env = std::getenv("ORB_SHARED_DIR");
  return env && *env ? std::string(env) : std::string(ORB_SHARED_DIR);
}
inline bool have_shared_meshes() { return std::filesystem::exists(shared_dir() + "/meshes/MANIFEST.tsv"); }

/// Rows of shared/meshes/MANIFEST.tsv as column -> value maps.
inline std::vector<std::map<std::string, std::string>> manifest() {
  std::vector<std::map<std::string, std::string>> rows;
  std::ifstream in(shared_dir() + "/meshes/MANIFEST.tsv");
  std::string line;
  std::vector<std::string> head;
  auto split = [](const std::string& s) {
    std::vector<std::string> out;
    std::stringstream ss(s);
    std::string x;
    while (std::getline(ss, x, '\t')) out.push_back(x);
    return out;
  };
  if (!std::getline(in, line)) return rows;
  head = split(line);
  while (std::getline(in, line)) {
    auto cells = split(line);
    std::map<std::string, std::string> r;
    for (size_t i = 0; i < head.size(); ++i) r[head[i]] = i < cells.size() ? cells[i] : "";
    rows.push_back(r);
  }
  return rows;
}

}  // namespace orb::test
