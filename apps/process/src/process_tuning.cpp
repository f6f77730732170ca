#include "orbifold/apps/process_tuning.h"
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

void tune_allocator(char** argv) {
#if defined(__linux__) && defined(__GLIBC__)
  if (std::getenv("ORB_NO_ALLOCATOR_TUNING")) return;
  const char* old_tunables = std::getenv("GLIBC_TUNABLES");
  const std::string old = old_tunables ? old_tunables : "";
  const std::vector<EnvSetting> set = tuned_environment(old_tunables, std::getenv("OMP_WAIT_POLICY"));
  if (set.empty()) return;
  for (const EnvSetting& e : set)
    if (::setenv(e.name.c_str(), e.value.c_str(), 1) != 0) return;
  ::execv("/proc/self/exe", argv);
  // exec failed: carry on untuned, and do not let children try again.
  if (old_tunables) ::setenv("GLIBC_TUNABLES", old.c_str(), 1);
  else ::unsetenv("GLIBC_TUNABLES");
  for (const EnvSetting& e : set)
    if (e.name == "OMP_WAIT_POLICY") ::unsetenv("OMP_WAIT_POLICY");
  ::setenv("ORB_NO_ALLOCATOR_TUNING", "1", 1);
#else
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
