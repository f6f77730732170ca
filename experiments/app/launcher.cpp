// orbifold: the command's launcher. It executes the command-line program (orbifold-cli, in the same
// folder) in the allocator environment of orb::tune_allocator (process_tuning.h), so the program,
// with its tens of shared libraries, starts once instead of starting and re-executing itself
// (about 50 ms of every command on the measuring VM: bench/README.md "Session 9"). Arguments,
// stdin/stdout/stderr and the exit code are the program's own.
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include "orbifold/apps/process_tuning.h"
#if defined(__linux__)
#include <unistd.h>
#endif

namespace {
/// The folder of this executable (symbolic links resolved), with a trailing '/'; "" if unknown.
std::string own_folder() {
#if defined(__linux__)
  std::string path(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", path.data(), path.size());
  if (n <= 0 || static_cast<size_t>(n) >= path.size()) return "";
  path.resize(static_cast<size_t>(n));
  return path.substr(0, path.rfind('/') + 1);
#else
  return "";
#endif
}
}  // namespace

int main(int, char** argv) {
  const std::string program = own_folder() + "orbifold-cli";
  orb::exec_tuned(program.c_str(), argv);
  std::fprintf(stderr, "orbifold: cannot run the program %s (%s); it is built and installed next to this launcher\n",
               program.c_str(), std::strerror(errno));
  return 5;
}
