#pragma once
// Allocator settings for the project's executables (library orb_process, linked only by them, never
// by the orbifold libraries: a library must not re-execute its host program). On the virtual machines we measure on, a
// first touch of a 4 KiB page costs tens of microseconds; large solves allocate and free hundreds
// of megabytes, and with glibc's defaults every large block comes from a fresh mmap and goes back
// on free, so the same pages fault again and again (measured: a third of a 164K-vertex embedding
// was kernel time). glibc reads its tunables only at start-up, so tune_allocator() re-executes
// the program once with GLIBC_TUNABLES extended by: transparent huge pages for the heap
// (glibc.malloc.hugetlb=1), large blocks from the heap (mmap_threshold), freed memory kept
// (trim_threshold) and, unless the user set it, one arena for all threads (arena_max=1: the
// output threads reuse what the solve freed; measured at 655K vertices: peak RSS 975 MB instead
// of 1065 MB with the pictures drawn on threads). Call it first thing in main(). It does nothing when the variable already holds
// those settings, when ORB_NO_ALLOCATOR_TUNING is set, or off Linux; if the re-exec fails the
// program simply goes on with the defaults. Under valgrind, set ORB_NO_ALLOCATOR_TUNING=1 (or use
// --trace-children=yes): the re-executed program would otherwise run outside the tool.
// The same re-exec sets OMP_WAIT_POLICY=passive unless it is set: libgomp's default spin-waiting at
// barriers burns the CPU a descheduled partner thread needs on a shared machine (measured at 164K
// vertices, AMG-CG path, load 8 on 2 cores: 1.7x the process wall; bench/README.md "End to end").
// libgomp reads it only at start-up too. A value the user set is kept.
#include <string>
#include <vector>

namespace orb {

/// One environment variable tune_allocator sets before it re-executes.
struct EnvSetting {
  std::string name, value;
};

/// What tune_allocator sets, given the current GLIBC_TUNABLES and OMP_WAIT_POLICY (null = unset):
/// GLIBC_TUNABLES extended by the allocator settings, and OMP_WAIT_POLICY=passive when unset.
/// Empty when GLIBC_TUNABLES already holds the settings (the re-executed process: nothing to do).
std::vector<EnvSetting> tuned_environment(const char* glibc_tunables, const char* omp_wait_policy);

/// argv as main() got it. Returns only if no re-exec happened (or it failed).
void tune_allocator(char** argv);

/// The launcher's half (experiments/app/launcher.cpp): executes `program` (a path) with argv in the
/// environment tune_allocator would set (unchanged with ORB_NO_ALLOCATOR_TUNING), so that a
/// program calling tune_allocator starts once, not twice. Returns only if the exec failed (errno).
void exec_tuned(const char* program, char** argv);

/// A "VmXXX" field of /proc/self/status in kB (e.g. "VmHWM", the peak resident set), or -1 where
/// there is no such file or field.
long process_status_kb(const char* field);

}  // namespace orb
