// The pieces of the material and boundary suggestion (classify/analysis/material_suggest.h):
// peaks of a value histogram with their mean, spread and the prominence test; the arch's shape;
// an arch found in the 2D histogram of a blurred sphere and none where the data has no boundary;
// refused options.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "classify/analysis/material_suggest.h"
#include "support/blurred_sphere.h"

using namespace tfwb;

namespace {

// Counts per bin of Gaussians (mean in bins, sigma in bins, voxels) over n bins.
std::vector<double> gaussians(std::size_t n, const std::vector<std::array<double, 3>>& peaks) {
  std::vector<double> counts(n, 0.0);
  for (const auto& [mean, sigma, voxels] : peaks)
    for (std::size_t i = 0; i < n; ++i) {
      const double x = static_cast<double>(i) + 0.5 - mean;
      counts[i] += std::round(voxels * std::exp(-0.5 * x * x / (sigma * sigma)) / (sigma * std::sqrt(2.0 * std::numbers::pi)));
    }
  return counts;
}

}  // namespace

TEST(MaterialPeaks, MeanSpreadAndVoxelsOfEachPeak) {
  const std::vector<double> counts = gaussians(256, {{40.0, 3.0, 1e5}, {150.0, 5.0, 2e4}, {230.0, 2.0, 5e3}});
  const std::vector<SuggestedMaterial> m = find_material_peaks(counts, SuggestOptions{});
  ASSERT_EQ(m.size(), 3u);
  const double means[] = {40.0, 150.0, 230.0}, sigmas[] = {3.0, 5.0, 2.0}, voxels[] = {1e5, 2e4, 5e3};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(m[k].s, means[k] / 256.0, 0.1 / 256.0) << k;
    EXPECT_NEAR(m[k].spread_s, sigmas[k] / 256.0, 0.15 * sigmas[k] / 256.0) << k;
    // The whole bins between the half-maximum crossings of the smoothed counts: of a Gaussian's
    // mass 76 % (+-1.18 sigma), more by the smoothing and the bins' width.
    EXPECT_GT(m[k].voxels, 0.72 * voxels[k]) << k;
    EXPECT_LT(m[k].voxels, 0.90 * voxels[k]) << k;
  }
}

TEST(MaterialPeaks, ShouldersAndNoiseAreNoPeaksAndMaxMaterialsKeepsTheMostProminent) {
  // A shoulder on a big peak (its own prominence small against its height) and a lone bin of 4.
  std::vector<double> counts = gaussians(256, {{60.0, 4.0, 1e5}, {70.0, 2.0, 1e3}, {180.0, 3.0, 3e4}});
  counts[120] += 4.0;
  const std::vector<SuggestedMaterial> m = find_material_peaks(counts, SuggestOptions{});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_NEAR(m[0].s, 60.0 / 256.0, 0.01);
  EXPECT_NEAR(m[1].s, 180.0 / 256.0, 0.01);
  SuggestOptions one;
  one.max_materials = 1;
  const std::vector<SuggestedMaterial> top = find_material_peaks(counts, one);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_NEAR(top[0].s, 60.0 / 256.0, 0.01);
}

TEST(MaterialPeaks, PeaksAtTheEndsCount) {
  std::vector<double> counts(64, 0.0);
  counts[0] = 5000.0, counts[1] = 800.0, counts[63] = 3000.0, counts[62] = 200.0;
  const std::vector<SuggestedMaterial> m = find_material_peaks(counts, SuggestOptions{});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_LT(m[0].s, 2.0 / 64.0);
  EXPECT_GT(m[1].s, 62.0 / 64.0);
}

TEST(ArchShape, IsTheGaussianOfTheDistanceAsAFunctionOfTheValue) {
  EXPECT_DOUBLE_EQ(arch_shape(0.5), 1.0);
  const double phi1 = 0.5 * std::erfc(-1.0 / std::numbers::sqrt2);  // t one sigma from the boundary
  EXPECT_NEAR(arch_shape(phi1), std::exp(-0.5), 1e-12);
  EXPECT_NEAR(arch_shape(1.0 - phi1), std::exp(-0.5), 1e-12);
  EXPECT_NEAR(arch_shape(0.1), arch_shape(0.9), 1e-12);
  EXPECT_LT(arch_shape(0.01), 0.07);
}

TEST(ArchFit, FindsTheBlurredSpheresArchAndItsTopAndNoneElsewhere) {
  const test::BlurredSphere sphere;  // 100 outside, 500 inside, sigma 2 mm
  VolumeAnalysis analysis(sphere.make());
  const MaterialSuggestion s = suggest_materials(analysis);
  ASSERT_EQ(s.materials.size(), 2u);
  const ValueWindow w = analysis.default_window();
  EXPECT_NEAR(s.materials[0].value, sphere.outside, 0.02 * (w.hi - w.lo));
  EXPECT_NEAR(s.materials[1].value, sphere.inside, 0.02 * (w.hi - w.lo));
  EXPECT_EQ(s.background, 0u);  // the lowest value, the most voxels
  ASSERT_EQ(s.boundaries.size(), 1u);
  // The arch's top: |grad f| at the boundary, (inside - outside) / (sigma sqrt(2 pi)), over g_max.
  const double g_peak = (sphere.inside - sphere.outside) / (sphere.sigma_mm * std::sqrt(2.0 * std::numbers::pi));
  EXPECT_NEAR(s.boundaries[0].top_g * s.gradient_max, g_peak, 0.1 * g_peak);
  // Between two values that the sphere's voxels never join along an arch: no boundary.
  Histogram2DParams params;
  params.gradient_bins = SuggestOptions{}.gradient_bins;
  const Histogram2D& h = analysis.histogram_2d(params);
  EXPECT_FALSE(fit_arch(h, 0.6, 0.95, SuggestOptions{}).present);
}

TEST(SuggestOptions, ProblemsAreNamedAndRefused) {
  auto problem = [](auto change) {
    SuggestOptions o;
    change(o);
    return suggest_options_problem(o);
  };
  EXPECT_EQ(problem([](SuggestOptions&) {}), "");
  EXPECT_EQ(problem([](SuggestOptions& o) { o.max_materials = 0; }), "the number of materials must be in [1, 32]");
  EXPECT_EQ(problem([](SuggestOptions& o) { o.max_materials = 33; }), "the number of materials must be in [1, 32]");
  EXPECT_NE(problem([](SuggestOptions& o) { o.value_bins = 4; }).find("bins"), std::string::npos);
  EXPECT_NE(problem([](SuggestOptions& o) { o.low_gradient = 1.0; }).find("low-gradient"), std::string::npos);
  EXPECT_NE(problem([](SuggestOptions& o) { o.low_gradient = std::nan(""); }).find("low-gradient"), std::string::npos);
  EXPECT_NE(problem([](SuggestOptions& o) { o.smoothing_bins = -1.0; }).find("smoothing"), std::string::npos);
  EXPECT_NE(problem([](SuggestOptions& o) { o.min_prominence = 0.0; }).find("prominence"), std::string::npos);
  EXPECT_NE(problem([](SuggestOptions& o) { o.min_material_fraction = 1.0; }).find("fraction"), std::string::npos);
  EXPECT_NE(problem([](SuggestOptions& o) { o.min_ridge_segments = 9; }).find("segment"), std::string::npos);
  SuggestOptions bad;
  bad.max_materials = 0;
  VolumeAnalysis analysis(test::BlurredSphere{}.make());
  EXPECT_THROW(suggest_materials(analysis, bad), std::invalid_argument);
}
