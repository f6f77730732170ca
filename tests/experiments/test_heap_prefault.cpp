// The heap prefault of the executables (apps/heap_prefault.h): off unless the allocator keeps freed
// blocks, and when on it faults pages in without touching what the program writes meanwhile.
#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/mman.h>
#include <cstdlib>
#include <string>
#include <vector>
#include "orbifold/apps/heap_prefault.h"
#include "orbifold/apps/process_tuning.h"

using namespace orb;

namespace {
/// GLIBC_TUNABLES as tune_allocator sets it, restored afterwards.
struct TunedEnvironment {
  std::string old;
  bool had = false;
  TunedEnvironment() {
    if (const char* t = std::getenv("GLIBC_TUNABLES")) had = true, old = t;
    for (const EnvSetting& e : tuned_environment(nullptr, "passive"))
      if (e.name == "GLIBC_TUNABLES") ::setenv("GLIBC_TUNABLES", e.value.c_str(), 1);
  }
  ~TunedEnvironment() {
    if (had) ::setenv("GLIBC_TUNABLES", old.c_str(), 1);
    else ::unsetenv("GLIBC_TUNABLES");
  }
};

bool kernel_populates() {
  void* p = ::mmap(nullptr, 1 << 20, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  const bool ok = ::madvise(p, 1 << 20, 23 /* MADV_POPULATE_WRITE */) == 0;
  ::munmap(p, 1 << 20);
  return ok;
}
}  // namespace

TEST(HeapPrefault, OffWithoutTheAllocatorTuningBelowTheMinimumAndWhenDisabled) {
  const TunedEnvironment tuned;  // restores the caller's GLIBC_TUNABLES at the end
  const std::string value = std::getenv("GLIBC_TUNABLES");
  ::unsetenv("GLIBC_TUNABLES");
  EXPECT_FALSE(HeapPrefault(size_t(256) << 20).active());  // freed blocks would go back to the kernel
  ::setenv("GLIBC_TUNABLES", value.c_str(), 1);
  EXPECT_FALSE(HeapPrefault(size_t(1) << 20).active());  // too small to pay for a thread
  ::setenv("ORB_NO_PREFAULT", "1", 1);
  EXPECT_FALSE(HeapPrefault(size_t(256) << 20).active());
  ::unsetenv("ORB_NO_PREFAULT");
}

TEST(HeapPrefault, FaultsPagesInWithoutChangingWhatTheProgramWrites) {
  // This process was not re-executed with the tunables: set the same thresholds with mallopt, so
  // the freed block stays in the heap as it does in the executables.
  ASSERT_EQ(mallopt(M_MMAP_THRESHOLD, 1 << 30), 1);
  ASSERT_EQ(mallopt(M_TRIM_THRESHOLD, 1 << 30), 1);
  const TunedEnvironment tuned;
  std::vector<unsigned> data;
  size_t faulted = 0;
  {
    const HeapPrefault prefault(size_t(96) << 20);
    ASSERT_TRUE(prefault.active());
    // Allocations made meanwhile take the prefaulted block; what is written there stays.
    data.resize(size_t(16) << 20);
    for (size_t i = 0; i < data.size(); ++i) data[i] = static_cast<unsigned>(i * 2654435761u);
    // (the destructor stops after the current piece and joins)
    while (prefault.faulted() < (size_t(32) << 20) && kernel_populates()) std::this_thread::yield();
    faulted = prefault.faulted();
  }
  for (size_t i = 0; i < data.size(); ++i)
    ASSERT_EQ(data[i], static_cast<unsigned>(i * 2654435761u)) << "entry " << i;
  if (kernel_populates()) EXPECT_GE(faulted, size_t(32) << 20);
  EXPECT_EQ(embed_prefault_bytes(70ull << 20), size_t(280) << 20);
}
