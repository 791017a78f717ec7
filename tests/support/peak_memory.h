#pragma once
// The process's peak resident memory (getrusage's high-water mark), for tests that show a reader
// never touches the gigabytes a small malicious file declares: the growth of the peak across a
// call is an upper bound on what the call touched beyond what the process had touched before.
#include <sys/resource.h>

#include <cstddef>

namespace tfwb::test {

inline std::size_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // kilobytes on Linux
}

// How much the peak grew while `f` ran.
template <class F>
std::size_t peak_growth(F&& f) {
  const std::size_t before = peak_resident_bytes();
  f();
  return peak_resident_bytes() - before;
}

}  // namespace tfwb::test
