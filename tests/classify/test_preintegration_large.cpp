// Pre-integration at the size the renderer may ask for: N = 4096 (16.7 million entries) must be
// practical with the exact method; every entry keeps the invariants and entries spread over the
// table match the adaptive reference segment by segment.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "classify/preintegration/preintegration_table.h"
#include "support/ct_like_tf.h"
#include "support/test_preintegration_support.h"

namespace tfwb {
namespace {

TEST(PreintegrationLarge, Exact4096KeepsInvariantsAndMatchesReferenceSegments) {
  const std::size_t n = 4096;
  const TfTable1D tf = test::ct_like_tf(n, 5);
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
