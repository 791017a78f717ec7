// The streamed gradient percentile (classify/analysis/gradient_percentile.h) against
// GradientField::percentile over the kept magnitudes: equal bit for bit on volumes of every kind
// of difference (float and double), with ties, non-finite voxels, none finite, constant volumes,
// and through VolumeAnalysis::gradient_max, which streams when it holds no magnitudes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "classify/analysis/gradient.h"
#include "classify/analysis/gradient_percentile.h"
#include "classify/analysis/volume_analysis.h"
#include "support/volume_of_function.h"

using namespace tfwb;
using test::make_volume;

namespace {

const double kPercentiles[] = {0.0, 0.1, 1.0, 25.0, 50.0, 90.0, 99.0, 99.9, 99.99, 100.0};

void expect_same_percentiles(const Volume& v) {
  const GradientField field = GradientField::compute(v, GradientParts::MagnitudesOnly);
  for (double p : kPercentiles) {
    const double kept = field.percentile(p), streamed = streamed_gradient_percentile(v, p);
    EXPECT_EQ(kept, streamed) << "p = " << p;  // bit for bit (neither is ever NaN)
  }
}

}  // namespace

TEST(StreamedGradientPercentile, EqualsTheKeptMagnitudesOnU8WithManyTies) {
  std::mt19937 rng(11);
  std::gamma_distribution<double> gamma(2.0, 10.0);
  expect_same_percentiles(make_volume<std::uint8_t>({64, 64, 48}, {1.0, 0.8, 1.5}, [&](auto, auto, auto) {
    return std::min(255.0, gamma(rng));
  }));
}

TEST(StreamedGradientPercentile, EqualsTheKeptMagnitudesOnEveryScalarType) {
  // Float differences for 8/16-bit and f32; double differences (then rounded) for 32-bit and f64.
  for (ScalarType type : {ScalarType::I8, ScalarType::U16, ScalarType::I16, ScalarType::U32, ScalarType::I32,
                          ScalarType::F32, ScalarType::F64}) {
    Volume v({23, 17, 11}, type, {0.7, 1.3, 0.45});
    std::mt19937 rng(static_cast<unsigned>(type) + 5);
    std::uniform_int_distribution<int> u(-100, 100);
    visit_scalar(type, [&](auto tag) {
      using T = decltype(tag);
      for (T& x : v.mutable_voxels<T>()) x = static_cast<T>(std::is_signed_v<T> ? u(rng) : u(rng) + 100) * T(3);
    });
    SCOPED_TRACE(std::string(scalar_name(type)));
    expect_same_percentiles(v);
  }
}

TEST(StreamedGradientPercentile, LeavesOutNonFiniteMagnitudesAsTheKeptOnesDo) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-5.f, 5.f);
  Volume v = make_volume<float>({31, 20, 9}, {1.0, 1.0, 2.0}, [&](auto, auto, auto) { return u(rng); });
  auto f = v.mutable_voxels<float>();
  f[v.index(3, 3, 3)] = std::numeric_limits<float>::quiet_NaN();
  f[v.index(10, 4, 2)] = -std::numeric_limits<float>::quiet_NaN();
  f[v.index(0, 0, 0)] = std::numeric_limits<float>::infinity();
  f[v.index(30, 19, 8)] = -std::numeric_limits<float>::infinity();
  expect_same_percentiles(v);
}

TEST(StreamedGradientPercentile, NoFiniteMagnitudeGivesZeroAndAConstantVolumeZero) {
  Volume nan_volume = make_volume<float>({4, 3, 2}, {1.0, 1.0, 1.0}, [](auto, auto, auto) {
    return std::numeric_limits<float>::quiet_NaN();
  });
  EXPECT_EQ(streamed_gradient_percentile(nan_volume, 99.9), 0.0);
  const Volume flat = make_volume<std::uint16_t>({9, 9, 9}, {1.0, 1.0, 1.0}, [](auto, auto, auto) { return 7; });
  EXPECT_EQ(streamed_gradient_percentile(flat, 99.9), 0.0);
  expect_same_percentiles(flat);
  const Volume one = make_volume<std::uint8_t>({1, 1, 1}, {1.0, 1.0, 1.0}, [](auto, auto, auto) { return 1; });
  expect_same_percentiles(one);
}

TEST(StreamedGradientPercentile, TiesAcrossTheRankKAndItsNeighbour) {
  // A binary volume: almost every magnitude is 0, a few share one value, so ranks k and k + 1
  // fall in one bucket or straddle two (percentiles near the step).
  const Volume v = make_volume<std::uint8_t>({40, 40, 40}, {1.0, 1.0, 1.0}, [](auto x, auto y, auto z) {
    return (x > 18 && x < 22 && y > 18 && y < 22 && z > 18 && z < 22) ? 200 : 0;
  });
  expect_same_percentiles(v);
  const GradientField field = GradientField::compute(v, GradientParts::MagnitudesOnly);
  for (double p = 98.0; p <= 100.0; p += 0.05) EXPECT_EQ(field.percentile(p), streamed_gradient_percentile(v, p)) << p;
}

TEST(StreamedGradientPercentile, RejectsPercentilesOutside0To100) {
  const Volume v = make_volume<std::uint8_t>({3, 3, 3}, {1.0, 1.0, 1.0}, [](auto x, auto, auto) { return x; });
  EXPECT_THROW(streamed_gradient_percentile(v, -1.0), std::invalid_argument);
  EXPECT_THROW(streamed_gradient_percentile(v, 100.5), std::invalid_argument);
  EXPECT_THROW(streamed_gradient_percentile(v, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(StreamedGradientPercentile, ReportsProgressUpToOne) {
  const Volume v = make_volume<std::uint8_t>({64, 64, 8}, {1.0, 1.0, 1.0}, [](auto x, auto y, auto) { return x * y; });
  std::vector<double> seen;
  std::mutex m;
  streamed_gradient_percentile(v, 50.0, [&](double f) {
    std::lock_guard lock(m);
    seen.push_back(f);
  });
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.back(), 1.0);
  for (double f : seen) EXPECT_TRUE(f >= 0.0 && f <= 1.0) << f;
}

TEST(StreamedGradientPercentile, VolumeAnalysisStreamsWithoutKeepingMagnitudes) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> u(0, 4000);
  const Volume v = make_volume<std::uint16_t>({32, 24, 16}, {0.5, 0.5, 1.0}, [&](auto, auto, auto) { return u(rng); });
  const double kept = GradientField::compute(v, GradientParts::MagnitudesOnly).percentile(kDefaultGradientPercentile);
  VolumeAnalysis a(v);
  EXPECT_EQ(a.gradient_max(), kept);
  EXPECT_EQ(a.compute_counts().gradient_magnitudes, 0);  // no magnitude field was made
  EXPECT_EQ(a.compute_counts().gradient_max, 1);
  // A histogram computes its magnitudes as it reads them; once held, they serve another
  // percentile with the same numbers.
  a.histogram_2d();
  EXPECT_EQ(a.compute_counts().gradient_magnitudes, 0);
  a.gradient_magnitudes();
  EXPECT_EQ(a.compute_counts().gradient_magnitudes, 1);
  EXPECT_EQ(a.gradient_max(50.0), streamed_gradient_percentile(v, 50.0));
}
