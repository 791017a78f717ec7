#pragma once
// The largest single allocation (through operator new) made while a call runs, for tests that show
// a reader never allocates the gigabytes a small malicious file declares, nor a buffer sized by
// an inflated stream: deterministic, whatever ran before in the process. Include it in one file
// of a test executable only: it replaces the global operator new and delete there.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace tfwb::test {

inline std::atomic<bool> g_tracking_allocations{false};
inline std::atomic<std::size_t> g_largest_allocation{0};

// The largest block `f` asked operator new for.
template <class F>
std::size_t largest_allocation(F&& f) {
  g_largest_allocation = 0;
  g_tracking_allocations = true;
  f();
  g_tracking_allocations = false;
  return g_largest_allocation;
}

}  // namespace tfwb::test

// GCC pairs malloc with free here and warns that free receives what operator new returned; the
// replacements are a matched pair by construction.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  if (tfwb::test::g_tracking_allocations) {
    std::size_t seen = tfwb::test::g_largest_allocation;
    while (size > seen && !tfwb::test::g_largest_allocation.compare_exchange_weak(seen, size)) {
    }
  }
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
