#include "classify/large_array.h"

#include <cstdint>
#include <new>

#if defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
#include <sys/mman.h>
#define TFWB_HUGE_PAGES 1
#endif

namespace tfwb::detail {

// Under AddressSanitizer every array comes from operator new, so that ASan checks its bounds.
void* allocate_large(std::size_t bytes, std::size_t& mapped_bytes) {
#ifdef TFWB_HUGE_PAGES
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  if (bytes >= kHugePage) {
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    // Map one huge page more than needed, then trim to a range aligned to 2 MiB.
    void* raw = mmap(nullptr, rounded + kHugePage, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) throw std::bad_alloc();
    const auto start = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t aligned = (start + kHugePage - 1) & ~(kHugePage - 1);
    if (aligned > start) munmap(raw, aligned - start);
    const std::uintptr_t end = start + rounded + kHugePage;
    if (end > aligned + rounded) munmap(reinterpret_cast<void*>(aligned + rounded), end - (aligned + rounded));
    madvise(reinterpret_cast<void*>(aligned), rounded, MADV_HUGEPAGE);  // a hint: failure is harmless
    mapped_bytes = rounded;
    return reinterpret_cast<void*>(aligned);
  }
#endif
  mapped_bytes = 0;
  return ::operator new(bytes);
}

void free_large(void* data, [[maybe_unused]] std::size_t mapped_bytes) {
#ifdef TFWB_HUGE_PAGES
  if (mapped_bytes) {
    munmap(data, mapped_bytes);
    return;
  }
#endif
  ::operator delete(data);
}

}  // namespace tfwb::detail
