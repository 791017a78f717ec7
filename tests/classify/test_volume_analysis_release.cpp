// VolumeAnalysis::release_gradient_data: the per-voxel gradient data goes, g_max and the
// histograms stay cached, and what is asked for again is computed again, with the same values.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "classify/analysis/volume_analysis.h"

using namespace tfwb;

namespace {

Volume wavy_volume() {
  Volume v({24, 20, 16}, ScalarType::I16);
  auto voxels = v.mutable_voxels<std::int16_t>();
  for (std::size_t i = 0; i < voxels.size(); ++i)
    voxels[i] = static_cast<std::int16_t>(1000.0 * std::sin(0.05 * static_cast<double>(i)));
  return v;
}

}  // namespace

TEST(VolumeAnalysisRelease, KeepsGMaxAndHistogramsAndRecomputesTheMagnitudesWhenAskedAgain) {
  VolumeAnalysis a(wavy_volume());
  const double g_max = a.gradient_max();
  const Histogram2D* h2 = &a.histogram_2d();
  const auto before = a.gradient_magnitudes();
  const std::vector<float> magnitudes(before.begin(), before.end());
  const std::vector<float> g(a.normalized_gradient().begin(), a.normalized_gradient().end());
  ASSERT_EQ(a.compute_counts().gradient_magnitudes, 1);

  a.release_gradient_data();
  EXPECT_EQ(a.gradient_max(), g_max);  // cached: nothing recomputed
  EXPECT_EQ(&a.histogram_2d(), h2);
  EXPECT_EQ(a.compute_counts().gradient_magnitudes, 1);
  EXPECT_EQ(a.compute_counts().gradient_max, 1);

  const auto again = a.gradient_magnitudes();
  EXPECT_EQ(a.compute_counts().gradient_magnitudes, 2);
  ASSERT_EQ(again.size(), magnitudes.size());
  for (std::size_t i = 0; i < again.size(); ++i) ASSERT_EQ(again[i], magnitudes[i]) << i;
  const auto g_again = a.normalized_gradient();
  EXPECT_EQ(a.compute_counts().normalized_gradient, 2);
  for (std::size_t i = 0; i < g_again.size(); ++i) ASSERT_EQ(g_again[i], g[i]) << i;

  a.release_gradient_data();
  EXPECT_TRUE(a.gradient().has_vectors());  // the full field is made on demand as before
  EXPECT_EQ(a.compute_counts().gradient, 1);
}
