#pragma once
// Counts heap allocations for the no-allocation tests. Link tests/support/counting_allocator.cpp
// into the test executable (as a source, so that its replacements of the global allocation
// functions are used): operator new/delete always, and - except under AddressSanitizer, which
// owns malloc - the malloc family too, which is where Eigen allocates.
#include <atomic>

#if defined(__SANITIZE_ADDRESS__)
#define PUSHSIM_COUNT_MALLOC 0
#else
#define PUSHSIM_COUNT_MALLOC 1
#endif

namespace pushsim::testing {

extern std::atomic<long> g_allocations;
extern std::atomic<bool> g_counting;

/// The number of allocations made while `work` runs.
template <typename Work>
long allocationsDuring(Work&& work) {
  g_allocations.store(0);
  g_counting.store(true);
  work();
  g_counting.store(false);
  return g_allocations.load();
}

}  // namespace pushsim::testing
