// |grad f| computed from the volume where read (classify/analysis/magnitude_source.h) is bit for
// bit the held field's, over any voxel range, for every voxel type (NaN voxels too); the 2D
// histogram, the contour spectrum and probing give the same numbers from either source; and a
// VolumeAnalysis that never held the magnitudes computes its histograms without making them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "classify/analysis/contour_spectrum.h"
#include "classify/analysis/gradient.h"
#include "classify/analysis/histogram.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/analysis/probe.h"
#include "classify/analysis/volume_analysis.h"

namespace tfwb {
namespace {

const ScalarType kAllTypes[] = {ScalarType::U8,  ScalarType::I8,  ScalarType::U16, ScalarType::I16,
                                ScalarType::U32, ScalarType::I32, ScalarType::F32, ScalarType::F64};

// Random stored values in [0, 100] with a value mapping and an uneven spacing; float volumes get
// a NaN and an infinite voxel.
Volume random_volume(ScalarType type, Dims dims, unsigned seed) {
  Volume v(dims, type, {0.7, 1.3, 2.1});
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> stored(0, 100);
  visit_scalar(type, [&](auto tag) {
    using T = decltype(tag);
    auto voxels = v.mutable_voxels<T>();
    for (T& x : voxels) x = static_cast<T>(stored(rng));
    if constexpr (std::is_floating_point_v<T>) {
      voxels[voxels.size() / 3] = std::numeric_limits<T>::quiet_NaN();
      voxels[voxels.size() / 2] = std::numeric_limits<T>::infinity();
    }
  });
  v.set_value_mapping(0.5, -3.0);
  return v;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST(MagnitudeSource, ComputedRangesAreTheHeldFieldBitForBit) {
  for (ScalarType type : kAllTypes) {
    for (const Dims dims : {Dims{13, 7, 5}, Dims{1, 9, 4}, Dims{6, 1, 1}}) {
      SCOPED_TRACE(std::string(scalar_name(type)) + " " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                   "x" + std::to_string(dims[2]));
      const Volume v = random_volume(type, dims, 3);
      const GradientField held = GradientField::compute(v, GradientParts::MagnitudesOnly);
      const std::size_t n = v.voxel_count();
      std::mt19937 rng(11);
      std::vector<std::pair<std::size_t, std::size_t>> ranges{{0, n}, {0, 1}, {n - 1, 1}, {dims[0] - 1, std::min<std::size_t>(2, n - dims[0] + 1)}};
      for (int k = 0; k < 20; ++k) {
        const std::size_t first = std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
        ranges.emplace_back(first, std::uniform_int_distribution<std::size_t>(1, n - first)(rng));
      }
      const MagnitudeSource computed = MagnitudeSource::computed_from(v);
      EXPECT_FALSE(computed.held());
      EXPECT_EQ(computed.size(), n);
      for (const auto& [first, count] : ranges) {
        std::vector<float> out(count);
        const float* m = computed.read(first, count, out.data());
        std::size_t differing = 0;
        for (std::size_t i = 0; i < count; ++i) differing += !same_bits(m[i], held.magnitudes()[first + i]);
        EXPECT_EQ(differing, 0u) << "voxels " << first << " + " << count;
      }
      float one = 0.f;
      EXPECT_THROW(gradient_magnitudes_of(v, n, 1, &one), std::out_of_range);
      EXPECT_THROW(gradient_magnitudes_of(v, n - 1, 2, &one), std::out_of_range);
    }
  }
}

TEST(MagnitudeSource, HistogramsSpectrumAndProbeAreTheSameFromEitherSource) {
  for (ScalarType type : kAllTypes) {
    SCOPED_TRACE(scalar_name(type));
    const Volume v = random_volume(type, {37, 29, 23}, 7);
    const GradientField held = GradientField::compute(v, GradientParts::MagnitudesOnly);
    const MagnitudeSource computed = MagnitudeSource::computed_from(v);
    const double g_max = held.percentile(99.0);
    // 64 gradient bins take the 8-bit types' stored-value path, 300 the codes path.
    for (const std::size_t gradient_bins : {64u, 300u}) {
      const Histogram2D a = compute_histogram_2d(v, held.magnitudes(), g_max, 128, gradient_bins, v.default_window());
      const Histogram2D b = compute_histogram_2d(v, computed, g_max, 128, gradient_bins, v.default_window());
      EXPECT_EQ(a.counts, b.counts);
      EXPECT_EQ(a.nonfinite_gradient, b.nonfinite_gradient);
      EXPECT_GT(a.binned(), 0.5 * static_cast<double>(v.voxel_count()));
    }
    const Histogram1D h = compute_histogram_1d(v, 64, v.default_window());
    const ContourSpectrum sa = compute_contour_spectrum(v, held.magnitudes(), h);
    const ContourSpectrum sb = compute_contour_spectrum(v, computed, h);
    EXPECT_EQ(sa.area_mm2, sb.area_mm2);
    EXPECT_EQ(sa.nonfinite_gradient, sb.nonfinite_gradient);
    const ProbeRay ray{{-1.0, 10.0, 20.0}, {1.0, 0.3, 0.2}};
    const ProbeResult pa = probe_ray(v, v.default_window(), held.magnitudes(), g_max, ray);
    const ProbeResult pb = probe_ray(v, v.default_window(), computed, g_max, ray);
    ASSERT_EQ(pa.samples.size(), pb.samples.size());
    ASSERT_GT(pa.samples.size(), 10u);
    for (std::size_t k = 0; k < pa.samples.size(); ++k) EXPECT_TRUE(same_bits(pa.samples[k].g, pb.samples[k].g)) << k;
  }
}

TEST(MagnitudeSource, AnAnalysisThatHoldsNoMagnitudesComputesTheSameHistogramsWithoutThem) {
  VolumeAnalysis streaming(random_volume(ScalarType::I16, {40, 33, 21}, 5));
  VolumeAnalysis holding(random_volume(ScalarType::I16, {40, 33, 21}, 5));
  holding.gradient_magnitudes();
  EXPECT_TRUE(holding.magnitude_source().held());
  EXPECT_FALSE(streaming.magnitude_source().held());
  EXPECT_EQ(streaming.gradient_max(), holding.gradient_max());
  EXPECT_EQ(streaming.histogram_2d().counts, holding.histogram_2d().counts);
  EXPECT_EQ(streaming.contour_spectrum().area_mm2, holding.contour_spectrum().area_mm2);
  EXPECT_EQ(streaming.compute_counts().gradient_magnitudes, 0) << "no magnitude field was made";
  EXPECT_EQ(streaming.compute_counts().gradient, 0);
}

}  // namespace tfwb
