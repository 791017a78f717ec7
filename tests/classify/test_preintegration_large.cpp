// Pre-integration at the size the renderer may ask for: N = 4096 (16.7 million entries) must be
// practical with the exact method; every entry keeps the invariants and entries spread over the
// table match the adaptive reference segment by segment.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "classify/preintegration/preintegration_table.h"
#include "support/test_preintegration_support.h"

namespace tfwb {
namespace {

// A CT-like TF: transparent air, a soft-tissue ramp, a near-Dirac isosurface, an opaque plateau.
TfTable1D ct_like_tf(std::size_t n) {
  std::mt19937 rng(5);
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

TEST(PreintegrationLarge, Exact4096KeepsInvariantsAndMatchesReferenceSegments) {
  const std::size_t n = 4096;
  const TfTable1D tf = ct_like_tf(n);
  const PreintegrationTable t = build_preintegration_table(tf, 1.0, PreintegrationMethod::Exact);
  test::expect_invariants(t, "exact N=4096");
  const double scale = static_cast<double>(n - 1);
  const std::size_t spike = n / 2;
  const std::pair<std::size_t, std::size_t> entries[] = {
      {0, n - 1},          {n - 1, 0},         {spike - 1, spike + 1}, {spike + 1, spike - 1}, {1000, 1001},
      {3500, 3501},        {3300, 3900},       {1200, 2100},           {2100, 1200},           {818, 821},
      {spike, spike + 700}, {4000, 10}};
  for (const auto& [f, b] : entries) {
    const PreintegratedSample ref = preintegrate_segment_reference(tf, f / scale, b / scale, 1.0);
    const PreintegratedSample v = t.at(f, b);
    EXPECT_NEAR(v.alpha, ref.alpha, 1e-5) << f << " -> " << b;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(v.color[c], ref.color[c], 1e-5) << f << " -> " << b << " colour " << c;
      EXPECT_NEAR(v.indirect[c], ref.indirect[c], 1e-5) << f << " -> " << b << " indirect " << c;
    }
  }
  // The isosurface is caught by every segment across it.
  EXPECT_GT(t.at(spike - 1, spike + 1).alpha, 0.5);
}

}  // namespace
}  // namespace tfwb
