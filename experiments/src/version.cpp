#include "orbifold/experiments/version.h"
#include <array>
#include <cstdio>

namespace orb {
std::string git_revision() {
  // Ask git at run time (the build may predate the last commit); fall back to configure time.
  static const std::string rev = [] {
    std::string cmd = std::string("git -C \"") + ORB_SOURCE_DIR + "\" rev-parse --short=12 HEAD 2>/dev/null";
    std::string out;
    if (FILE* p = popen(cmd.c_str(), "r")) {
      std::array<char, 128> buf{};
      while (fgets(buf.data(), buf.size(), p)) out += buf.data();
      pclose(p);
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    if (out.empty()) out = ORB_GIT_REV;
    std::string dirty;
    std::string cmd2 = std::string("git -C \"") + ORB_SOURCE_DIR + "\" status --porcelain --untracked-files=no 2>/dev/null";
    if (FILE* p = popen(cmd2.c_str(), "r")) {
      std::array<char, 128> buf{};
      if (fgets(buf.data(), buf.size(), p)) dirty = "-dirty";
      pclose(p);
    }
    return out + dirty;
  }();
  return rev;
}
std::string version_string() { return ORB_VERSION; }  // project(VERSION) in CMakeLists.txt
}  // namespace orb
