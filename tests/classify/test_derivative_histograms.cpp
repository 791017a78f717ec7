// The value x f'' histogram and the histogram volume over (value, |grad f|, f''): every voxel
// counted once, in the bins the header documents (checked voxel by voxel), f'' bins symmetric
// with one centred on 0, refusals of bad parameters, and the lazy cache of DerivativeAnalysis.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "classify/analysis/derivative_analysis.h"
#include "classify/analysis/gradient.h"

using namespace tfwb;

namespace {

Volume wavy_volume() {
  Volume v({14, 11, 9}, ScalarType::F32, {0.9, 1.0, 1.6});
  auto voxels = v.mutable_voxels<float>();
  for (std::size_t z = 0; z < 9; ++z)
    for (std::size_t y = 0; y < 11; ++y)
      for (std::size_t x = 0; x < 14; ++x)
        voxels[v.index(x, y, z)] = static_cast<float>(100.0 * std::sin(0.4 * x + 0.2 * y) + 30.0 * std::cos(0.7 * z));
  voxels[v.index(5, 5, 5)] = std::numeric_limits<float>::quiet_NaN();
  return v;
}

std::size_t value_bin(double v, const ValueWindow& w, std::size_t bins) {
  return std::min(static_cast<std::size_t>((v - w.lo) * static_cast<double>(bins) / (w.hi - w.lo)), bins - 1);
}

}  // namespace

TEST(DerivativeHistograms, SecondDerivativeBinsAreSymmetricWithOneCentredOnZero) {
  const SecondDerivativeBins b{10.0, 5};  // width 4: [-10,-6) [-6,-2) [-2,2) [2,6) [6,10]
  EXPECT_EQ(b.bin_of(0.0), 2u);
  EXPECT_DOUBLE_EQ(b.centre(2), 0.0);
  EXPECT_DOUBLE_EQ(b.centre(0), -8.0);
  EXPECT_DOUBLE_EQ(b.centre(4), 8.0);
  EXPECT_EQ(b.bin_of(-2.0), 2u);
  EXPECT_EQ(b.bin_of(-2.0001), 1u);
  EXPECT_EQ(b.bin_of(10.0), 4u);
  EXPECT_EQ(b.bin_of(1e9), 4u);    // clamped into the end bins
  EXPECT_EQ(b.bin_of(-1e9), 0u);
  const SecondDerivativeBins flat{0.0, 5};
  EXPECT_EQ(flat.bin_of(3.0), 2u);  // no f'' range: the middle bin
}

TEST(DerivativeHistograms, HistogramVolumeCountsEveryVoxelInItsDocumentedBin) {
  const Volume v = wavy_volume();
  const GradientField grad = GradientField::compute(v, GradientParts::MagnitudesOnly);
  const LargeArray<float> f2 = compute_second_derivative(v);
  const std::span<const float> f2s{f2.data(), f2.size()};
  const ValueWindow w{-80.0, 90.0};  // some values fall outside
  const double g_max = grad.percentile(90.0), h_max = absolute_percentile(f2s, 95.0);
  const HistogramVolume h = compute_histogram_volume(v, grad.magnitudes(), g_max, f2s, h_max, 17, 6, 9, w);
  std::vector<double> expected(17 * 6 * 9, 0.0);
  std::size_t outside = 0, nonfinite = 0;
  const GradientNormalizer normalize(g_max);
  for (std::size_t i = 0; i < v.voxel_count(); ++i) {
    const double value = v.value(i);
    const float m = grad.magnitudes()[i];
    if (!std::isfinite(value) || !std::isfinite(m) || !std::isfinite(f2s[i])) {
      ++nonfinite;
      continue;
    }
    if (value < w.lo || value > w.hi) {
      ++outside;
      continue;
    }
    const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(normalize(m) * 6.0), 5);
    const double q = std::clamp(f2s[i] / h_max, -1.0, 1.0);
    const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>((q + 1.0) * 0.5 * 9.0), 8);
    expected[value_bin(value, w, 17) + 17 * (j + 6 * k)] += 1.0;
  }
  EXPECT_EQ(h.counts, expected);
  EXPECT_EQ(h.outside_window, outside);
  EXPECT_EQ(h.nonfinite, nonfinite);
  EXPECT_GT(nonfinite, 0u);
  EXPECT_GT(outside, 0u);
  EXPECT_EQ(static_cast<std::size_t>(h.binned()) + outside + nonfinite, v.voxel_count());
  EXPECT_DOUBLE_EQ(h.gradient_centre(0), g_max / 12.0);
  EXPECT_DOUBLE_EQ(h.value_centre(16), w.hi - (w.hi - w.lo) / 34.0);
}

TEST(DerivativeHistograms, ValueBySecondDerivativeIsTheVolumeSummedOverGradient) {
  const Volume v = wavy_volume();
  const GradientField grad = GradientField::compute(v, GradientParts::MagnitudesOnly);
  const LargeArray<float> f2 = compute_second_derivative(v);
  const std::span<const float> f2s{f2.data(), f2.size()};
  const ValueWindow w = v.default_window();
  const double h_max = absolute_percentile(f2s, 99.0);
  const HistogramVolume vol = compute_histogram_volume(v, grad.magnitudes(), grad.percentile(99.0), f2s, h_max, 12, 5, 7, w);
  const HistogramValueSecondDerivative h2 = compute_histogram_value_second_derivative(v, f2s, h_max, 12, 7, w);
  for (std::size_t k = 0; k < 7; ++k)
    for (std::size_t i = 0; i < 12; ++i) {
      double sum = 0.0;
      for (std::size_t j = 0; j < 5; ++j) sum += vol.count(i, j, k);
      EXPECT_EQ(h2.count(i, k), sum) << i << "," << k;
    }
  EXPECT_EQ(h2.nonfinite, vol.nonfinite);
  EXPECT_EQ(static_cast<std::size_t>(h2.binned()) + h2.nonfinite + h2.outside_window, v.voxel_count());
}

TEST(DerivativeHistograms, BadParametersAreRefused) {
  const Volume v = wavy_volume();
  const LargeArray<float> f2 = compute_second_derivative(v);
  const std::span<const float> f2s{f2.data(), f2.size()};
  const std::vector<float> g(v.voxel_count(), 1.0f);
  const ValueWindow w{0.0, 1.0};
  EXPECT_THROW(compute_histogram_volume(v, g, 1.0, f2s, 1.0, 0, 4, 5, w), std::invalid_argument);
  EXPECT_THROW(compute_histogram_volume(v, g, 1.0, f2s, 1.0, 4, 4, 1025, w), std::invalid_argument);
  EXPECT_THROW(compute_histogram_volume(v, g, 1.0, f2s, 1.0, 1024, 1024, 65, w), std::invalid_argument);  // cells
  EXPECT_THROW(compute_histogram_volume(v, g, -1.0, f2s, 1.0, 4, 4, 5, w), std::invalid_argument);
  EXPECT_THROW(compute_histogram_volume(v, g, 1.0, f2s, std::nan(""), 4, 4, 5, w), std::invalid_argument);
  EXPECT_THROW(compute_histogram_volume(v, g, 1.0, f2s, 1.0, 4, 4, 5, ValueWindow{1.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_volume(v, std::span(g).first(3), 1.0, f2s, 1.0, 4, 4, 5, w), std::invalid_argument);
  EXPECT_THROW(compute_histogram_value_second_derivative(v, f2s.first(3), 1.0, 4, 5, w), std::invalid_argument);
  EXPECT_THROW(compute_histogram_value_second_derivative(v, f2s, 1.0, 4, 0, w), std::invalid_argument);
}

TEST(DerivativeAnalysis, ComputesOnlyWhenAskedAndOnce) {
  VolumeAnalysis analysis(wavy_volume());
  DerivativeAnalysis d(analysis);
  EXPECT_EQ(d.compute_counts().second_derivative, 0);
  const HistogramVolume& a = d.histogram_volume();
  const HistogramVolume& b = d.histogram_volume();
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(a.value_bins, kDefaultHistogramVolumeValueBins);
  EXPECT_EQ(a.gradient_bins, kDefaultHistogramVolumeGradientBins);
  EXPECT_EQ(a.second_derivative.bins, kDefaultSecondDerivativeBins);
  EXPECT_EQ(a.gradient_max, analysis.gradient_max());
  EXPECT_EQ(a.second_derivative.max, d.second_derivative_max());
  d.histogram_value_second_derivative();
  d.histogram_value_second_derivative();
  const auto counts = d.compute_counts();
  EXPECT_EQ(counts.second_derivative, 1);
  EXPECT_EQ(counts.second_derivative_max, 1);
  EXPECT_EQ(counts.histogram_volume, 1);
  EXPECT_EQ(counts.histogram_2d, 1);
}
