#pragma once
// Counts heap allocations: malloc_counter.cpp replaces the C allocator of the executable it
// is linked into (Eigen allocates with malloc, and libstdc++'s operator new calls malloc),
// counting every call while an AllocationCounter is alive and forwarding it to glibc.
// Under AddressSanitizer, which owns malloc, counting is off (kMallocCounting == false).
namespace pushsim::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kMallocCounting = false;
#else
inline constexpr bool kMallocCounting = true;
#endif

/// Counts the allocations made while it is alive (not thread-safe across counters).
class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
  long count() const;
};

}  // namespace pushsim::testing
