#pragma once
// Page clearing off the critical path (executables only, like process_tuning.h). The first write
// to a fresh page makes the kernel clear it; on the virtual machines we measure on that costs
// 0.4-0.7 GB/s of CPU (clear_page was 25-40% of all samples of a 164K-655K-vertex embed), and an
// embedding's read, check and cut stages run on one core while the other waits for the solver.
// HeapPrefault grows the main heap once by `bytes` (one malloc and free: with tune_allocator's
// settings glibc keeps the block, nothing is trimmed) and faults its pages in on a background
// thread (MADV_POPULATE_WRITE, in 8 MB pieces) while the caller works: the arrays the caller then
// allocates land on pages already cleared. Contents are never written. The destructor stops the
// thread after its current piece and joins it. Does nothing (active() false) unless the allocator
// tuning is in effect, off Linux/glibc, for bytes below 32 MB, or when ORB_NO_PREFAULT is set.
#include <atomic>
#include <cstddef>
#include <thread>

namespace orb {

class HeapPrefault {
public:
  explicit HeapPrefault(size_t bytes);
  ~HeapPrefault();
  HeapPrefault(const HeapPrefault&) = delete;
  HeapPrefault& operator=(const HeapPrefault&) = delete;
  bool active() const { return thread_.joinable(); }
  /// Bytes faulted in so far (for tests and the bench).
  size_t faulted() const { return faulted_.load(); }

private:
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<size_t> faulted_{0};
};

/// The prefault for an embedding read from a mesh file of `file_bytes` bytes: about a third of the
/// measured peak heap per input byte (so it never faults more than the run uses).
size_t embed_prefault_bytes(unsigned long long file_bytes);

}  // namespace orb
