// The two-pass percentile of non-negative floats (classify/analysis/float_percentile.h).
#include "classify/analysis/float_percentile.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace tfwb {
namespace {

using Counts = std::vector<std::uint64_t>;
constexpr std::size_t kBuckets = std::size_t{1} << 16;
// NaN (either sign) and +Inf have top bits at or above this; every finite magnitude (>= 0) below.
constexpr std::uint32_t kNonFiniteBucket = 0x7F800000u >> 16;

// Count arrays, one set per worker thread (the sink runs on several), summed at the end.
class PerThreadCounts {
 public:
  explicit PerThreadCounts(std::size_t arrays) : arrays_(arrays) {}
  std::vector<Counts>& mine() {
    std::lock_guard lock(mutex_);
    auto& slot = sets_[std::this_thread::get_id()];
    if (!slot) slot = std::make_unique<std::vector<Counts>>(arrays_, Counts(kBuckets, 0));
    return *slot;
  }
  std::vector<Counts> sum() const {
    std::vector<Counts> total(arrays_, Counts(kBuckets, 0));
    for (const auto& [id, set] : sets_)
      for (std::size_t a = 0; a < arrays_; ++a)
        for (std::size_t b = 0; b < kBuckets; ++b) total[a][b] += (*set)[a][b];
    return total;
  }

 private:
  std::size_t arrays_;
  std::mutex mutex_;
  std::map<std::thread::id, std::unique_ptr<std::vector<Counts>>> sets_;
};

std::uint32_t bits_of(float v) { return std::bit_cast<std::uint32_t>(v); }

// The bucket holding rank `rank` (0-based among the counted) and how many lie in the buckets before it.
std::uint32_t locate(const Counts& counts, std::uint64_t rank, std::uint64_t& before) {
  before = 0;
  std::uint32_t b = 0;
  while (before + counts[b] <= rank) before += counts[b++];
  return b;
}

}  // namespace

double two_pass_percentile(const FloatSource& source, double p) {
  if (!(p >= 0.0 && p <= 100.0)) throw std::invalid_argument("gradient percentile must lie in [0, 100]");
  // Pass 1: the top 16 bits.
  PerThreadCounts top(1);
  source(
      [&](std::span<const float> m) {
        Counts& c = top.mine()[0];
        for (float v : m) ++c[bits_of(v) >> 16];
      },
      0);
  const Counts buckets = top.sum()[0];
  std::uint64_t finite = 0;
  for (std::uint32_t b = 0; b < kNonFiniteBucket; ++b) finite += buckets[b];
  if (finite == 0) return 0.0;
  const double q = p / 100.0 * static_cast<double>(finite - 1);
  const std::uint64_t k = std::min(static_cast<std::uint64_t>(q), finite - 1);
  const double frac = q - static_cast<double>(k);
  const std::uint64_t k_next = std::min(k + 1, finite - 1);
  std::uint64_t before_k = 0, before_next = 0;
  const std::uint32_t bucket_k = locate(buckets, k, before_k);
  const std::uint32_t bucket_next = locate(buckets, k_next, before_next);

  // Pass 2: the low 16 bits inside those buckets (array 0: bucket_k, 1: bucket_next).
  PerThreadCounts low(2);
  source(
      [&](std::span<const float> m) {
        std::vector<Counts>& c = low.mine();
        for (float v : m) {
          const std::uint32_t bits = bits_of(v), bucket = bits >> 16;
          if (bucket == bucket_k) ++c[0][bits & 0xFFFFu];
          else if (bucket == bucket_next) ++c[1][bits & 0xFFFFu];
        }
      },
      1);
  const std::vector<Counts> lows = low.sum();
  const auto value_at = [&](std::uint32_t bucket, const Counts& counts, std::uint64_t local_rank) {
    std::uint64_t unused = 0;
    return static_cast<double>(std::bit_cast<float>((bucket << 16) | locate(counts, local_rank, unused)));
  };
  const double x_k = value_at(bucket_k, lows[0], k - before_k);
  if (frac == 0.0 || k_next == k) return x_k;
  const double x_next = bucket_next == bucket_k ? value_at(bucket_k, lows[0], k_next - before_k)
                                                : value_at(bucket_next, lows[1], k_next - before_next);
  return x_k + frac * (x_next - x_k);
}

}  // namespace tfwb
