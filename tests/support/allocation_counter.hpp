#pragma once
// Replaces the global operator new/delete of the test program that includes this header (once,
// in its only source file) so that a test can prove a code path makes no heap allocation:
//   const auto before = ff::test::allocations(); ...; EXPECT_EQ(ff::test::allocations(), before);
#include <atomic>
#include <cstdlib>
#include <new>

namespace ff::test {
inline std::atomic<long> g_allocation_count{0};
inline long allocations() { return g_allocation_count.load(); }
}  // namespace ff::test

// noinline: inlined into delete-expressions, the free() calls trip GCC's -Wmismatched-new-delete.
[[gnu::noinline]] void* operator new(std::size_t size) {
  ++ff::test::g_allocation_count;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new[](std::size_t size) { return ::operator new(size); }
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
