#pragma once
// A counting replacement of the global operator new/delete for tests that assert "nothing allocates
// inside the time loop" (house rule; docs/model.md §13). Include it in exactly ONE .cpp of a test program:
// the replacement operators are (and must be) non-inline definitions. Read the count only around the
// calls under test: `const long before = ttdyn::test::allocation_count(); …; EXPECT_EQ(… - before, 0)`.
#include <atomic>
#include <cstdlib>
#include <new>

namespace ttdyn::test {
inline std::atomic<long> allocation_counter{0};
inline long allocation_count() { return allocation_counter.load(); }
}  // namespace ttdyn::test

// noinline: the optimiser may otherwise fold a new/delete pair of the replacement away.
[[gnu::noinline]] void* operator new(std::size_t n) {
  ++ttdyn::test::allocation_counter;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// g++ 12 flags free() of memory from `operator new` even inside the replacement pair itself.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
// The nothrow pair too (std::stable_sort's temporary buffer uses it): left to the runtime, an
// AddressSanitizer build allocates it with its own operator new and then sees our free().
[[gnu::noinline]] void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++ttdyn::test::allocation_counter;
  return std::malloc(n ? n : 1);
}
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop
