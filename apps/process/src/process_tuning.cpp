#include "orbifold/apps/process_tuning.h"
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#if defined(__linux__) && defined(__GLIBC__)
#include <unistd.h>
#endif

namespace orb {

std::vector<EnvSetting> tuned_environment(const char* glibc_tunables, const char* omp_wait_policy) {
  const std::string cur = glibc_tunables ? glibc_tunables : "";
  if (cur.find("glibc.malloc.hugetlb") != std::string::npos) return {};  // already tuned (or the user chose)
  const std::string ours =
      "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=4294967296:glibc.malloc.trim_threshold=68719476736";
  // One arena for all threads (unless the user chose): the output threads (OBJ, renders) then
  // reuse the blocks the solve freed instead of faulting in fresh pages of arenas of their own.
  const std::string arena = cur.find("glibc.malloc.arena_max") == std::string::npos ? ":glibc.malloc.arena_max=1" : "";
  std::vector<EnvSetting> out = {{"GLIBC_TUNABLES", (cur.empty() ? ours : cur + ":" + ours) + arena}};
  if (!omp_wait_policy) out.push_back({"OMP_WAIT_POLICY", "passive"});
  return out;
}

namespace {
#if defined(__linux__) && defined(__GLIBC__)
/// Sets the tuned environment and executes `program` with argv; on failure puts the environment
/// back, marks it untuned for children and returns.
void exec_with_tuned_environment(const char* program, char** argv) {
  const char* old_tunables = std::getenv("GLIBC_TUNABLES");
  const std::string old = old_tunables ? old_tunables : "";
  const std::vector<EnvSetting> set = tuned_environment(old_tunables, std::getenv("OMP_WAIT_POLICY"));
  for (const EnvSetting& e : set)
    if (::setenv(e.name.c_str(), e.value.c_str(), 1) != 0) return;
  ::execv(program, argv);
  const int exec_errno = errno;
  // exec failed: carry on untuned, and do not let children try again.
  if (old_tunables) ::setenv("GLIBC_TUNABLES", old.c_str(), 1);
  else ::unsetenv("GLIBC_TUNABLES");
  for (const EnvSetting& e : set)
    if (e.name == "OMP_WAIT_POLICY") ::unsetenv("OMP_WAIT_POLICY");
  ::setenv("ORB_NO_ALLOCATOR_TUNING", "1", 1);
  errno = exec_errno;
}
#endif
}  // namespace

void tune_allocator(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("ORB_NO_ALLOCATOR_TUNING")) return;
  if (tuned_environment(std::getenv("GLIBC_TUNABLES"), std::getenv("OMP_WAIT_POLICY")).empty()) return;
  exec_with_tuned_environment("/proc/self/exe", argv);
#else
  (void)argv;
#endif
}

void exec_tuned(const char* program, char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (!std::getenv("ORB_NO_ALLOCATOR_TUNING")) {
    exec_with_tuned_environment(program, argv);
    if (std::getenv("ORB_NO_ALLOCATOR_TUNING")) return;  // the exec itself failed
  }
  ::execv(program, argv);
#else
  (void)program;
  (void)argv;
#endif
}

long process_status_kb(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const size_t n = std::strlen(field);
  while (std::getline(in, line))
    if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':') return std::atol(line.c_str() + n + 1);
  return -1;
}

}  // namespace orb
