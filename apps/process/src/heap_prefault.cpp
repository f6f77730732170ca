#include "orbifold/apps/heap_prefault.h"

#include <cstdlib>
#include <cstring>
#include <string>
#if defined(__linux__) && defined(__GLIBC__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace orb {

namespace {
#ifndef MADV_POPULATE_WRITE
constexpr int kPopulateWrite = 23;  // Linux 5.14
#else
constexpr int kPopulateWrite = MADV_POPULATE_WRITE;
#endif
constexpr size_t kMinBytes = size_t(32) << 20;
constexpr size_t kPiece = size_t(8) << 20;

/// The allocator keeps freed heap blocks only with tune_allocator's trim and mmap thresholds.
bool allocator_keeps_blocks() {
  const char* t = std::getenv("GLIBC_TUNABLES");
  return t && std::strstr(t, "glibc.malloc.trim_threshold=68719476736") &&
         std::strstr(t, "glibc.malloc.mmap_threshold=4294967296");
}
}  // namespace

HeapPrefault::HeapPrefault(size_t bytes) {
#if defined(__linux__) && defined(__GLIBC__)
  if (bytes < kMinBytes || std::getenv("ORB_NO_PREFAULT") || !allocator_keeps_blocks()) return;
  char* block = static_cast<char*>(std::malloc(bytes));
  if (!block) return;
  const size_t page = static_cast<size_t>(::sysconf(_SC_PAGESIZE));
  // Whole pages strictly inside the block (its header and the next chunk's stay untouched).
  const uintptr_t lo = (reinterpret_cast<uintptr_t>(block) + page) & ~(uintptr_t(page) - 1);
  const uintptr_t hi = (reinterpret_cast<uintptr_t>(block) + bytes - page) & ~(uintptr_t(page) - 1);
  std::free(block);  // back to the heap's top: later allocations of this thread take it
  if (hi <= lo) return;
  thread_ = std::thread([this, lo, hi] {
    for (uintptr_t p = lo; p < hi && !stop_.load(std::memory_order_relaxed); p += kPiece) {
      const size_t n = std::min<size_t>(kPiece, hi - p);
      if (::madvise(reinterpret_cast<void*>(p), n, kPopulateWrite) != 0) return;  // old kernel, or unmapped
      faulted_.fetch_add(n, std::memory_order_relaxed);
    }
  });
#else
  (void)bytes;
#endif
}

HeapPrefault::~HeapPrefault() {
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
}

size_t embed_prefault_bytes(unsigned long long file_bytes) {
  // Measured peak heap of `orbifold embed` (442, cotan, AMG path): about 13 bytes per byte of OBJ
  // (~900 MB for the 70 MB 655K-vertex OBJ); a binary PLY of the same mesh is about half the size,
  // so 4 per byte stays under the peak for every format.
  return static_cast<size_t>(4ull * file_bytes);
}

}  // namespace orb
