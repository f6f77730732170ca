#pragma once
// Private helper for the mesh readers, EdgeTopology and the report: large buffers that are written
// right after allocation ask Linux for transparent huge pages. On virtual machines a 4 KiB page
// fault can cost tens of microseconds (measured: 1.4 s to first-touch 200 MB, 0.04 s with huge
// pages), which otherwise dominates parsing a large mesh. Advisory only: a no-op on other systems,
// for small buffers, or when THP is disabled.
#include <cstddef>
#include <cstdint>
#include <vector>
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace orb::detail {

inline void advise_huge_pages(const void* p, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t(2) << 20;
  if (!p || bytes < 2 * kHuge) return;
  const std::uintptr_t b = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
  if (e > b) (void)::madvise(reinterpret_cast<void*>(b), e - b, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

/// v.reserve(n), advising huge pages for the new storage.
template <class T>
void reserve_huge(std::vector<T>& v, std::size_t n) {
  if (v.capacity() >= n) return;
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
}

/// v.assign(n, x) into fresh storage advised for huge pages.
template <class T>
void assign_huge(std::vector<T>& v, std::size_t n, const T& x) {
  if (v.capacity() < n) {
    std::vector<T>().swap(v);
    reserve_huge(v, n);
  }
  v.assign(n, x);
}

/// std::vector<T>(n, x) in storage advised for huge pages.
template <class T>
std::vector<T> make_huge(std::size_t n, const T& x) {
  std::vector<T> v;
  reserve_huge(v, n);
  v.assign(n, x);
  return v;
}

}  // namespace orb::detail
