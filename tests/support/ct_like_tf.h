#pragma once
// A CT-like 1D TF (transparent air, a soft-tissue ramp, a near-Dirac isosurface, an opaque
// plateau) with random colours, for the pre-integration tests and benchmarks. Header-only and
// without GoogleTest, so that bench/ can include it too.
#include <cstddef>
#include <random>

#include "classify/tf/tf_table.h"

namespace tfwb::test {

// n entries; `seed` draws the colours (the same seed, the same table).
inline TfTable1D ct_like_tf(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  TfTable1D tf;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);
    TfSample& e = tf.entries[i];
    e.alpha = static_cast<float>(s < 0.2 ? 0.0 : s < 0.45 ? 0.3 * (s - 0.2) / 0.25 : s < 0.75 ? 0.05 : 1.0);
    if (i == n / 2) e.alpha = 0.999f;
    e.color = {u(rng), u(rng), u(rng)};
    e.indirect = {0.5f * e.alpha, 0.7f * e.alpha, e.alpha};
  }
  return tf;
}

}  // namespace tfwb::test
