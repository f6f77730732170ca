#include "orbifold/core/fork_safety.h"
#include <atomic>

namespace orb {

namespace {
std::atomic<bool> g_openmp_started{false};
}  // namespace

void note_openmp_may_have_started() { g_openmp_started.store(true, std::memory_order_relaxed); }
bool openmp_may_have_started() { return g_openmp_started.load(std::memory_order_relaxed); }

}  // namespace orb
