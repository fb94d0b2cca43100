// Heap-allocation counter for tests and benchmarks: linking the rocketsim_alloc_counter
// object library replaces the global operator new / delete of the whole executable with
// malloc / free plus a count, so a test can check that a hot path does not allocate:
//
//   const long before = rocketsim::support::AllocationCount();
//   ... the code under test ...
//   EXPECT_EQ(rocketsim::support::AllocationCount() - before, 0);
//
// The replacement lives in its own translation unit (a replaced operator new may not be
// inline), so the compiler cannot see it at the call sites and elide allocations.
#pragma once

#include <new>

namespace rocketsim::support {

// Global operator new / new[] calls so far in this process (all threads).
long AllocationCount();

// True if a direct operator new call made here is counted: the check a test makes before
// trusting a count of zero.
inline bool CountsAllocations() {
  const long before = AllocationCount();
  void* volatile p = ::operator new(64);
  ::operator delete(p);
  return AllocationCount() - before == 1;
}

}  // namespace rocketsim::support
