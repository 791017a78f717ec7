#pragma once
// A minimal parallel loop over an index range, one contiguous chunk per hardware thread.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace tfwb {

// At most this many threads per loop (0: one per hardware thread). Measurements set 1 to time
// what one core does; everything else leaves it alone.
inline std::atomic<unsigned>& worker_limit() {
  static std::atomic<unsigned> limit{0};
  return limit;
}

inline unsigned worker_count() {
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const unsigned limit = worker_limit().load(std::memory_order_relaxed);
  return limit == 0 ? hardware : std::min(hardware, limit);
}

// Calls body(begin_i, end_i) on disjoint chunks covering [begin, end), the last one on the
// calling thread. Exceptions thrown by a chunk are rethrown (the first one) after all chunks
// finished.
template <class Body>
void parallel_for(std::size_t begin, std::size_t end, Body&& body, std::size_t min_chunk = 1) {
  const std::size_t n = end > begin ? end - begin : 0;
  const std::size_t workers = std::min<std::size_t>(worker_count(), std::max<std::size_t>(1, n / std::max<std::size_t>(min_chunk, 1)));
  if (workers <= 1) {
    if (n) body(begin, end);
    return;
  }
  std::vector<std::exception_ptr> errors(workers);
  const auto chunk = [&](std::size_t w) {
    try {
      body(begin + n * w / workers, begin + n * (w + 1) / workers);
    } catch (...) {
      errors[w] = std::current_exception();
    }
  };
  // The calling thread takes the last chunk: one thread fewer to start.
  std::vector<std::thread> threads;
  for (std::size_t w = 0; w + 1 < workers; ++w) threads.emplace_back(chunk, w);
  chunk(workers - 1);
  for (auto& t : threads) t.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace tfwb
