// The joint histogram of (value, y) with a second volume as the y axis (classify/analysis/y_axis.h):
// counts against a voxel-by-voxel count in exact arithmetic, the y volume's grid check, and
// VolumeAnalysis's cached y data.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "classify/analysis/histogram_image.h"
#include "classify/analysis/probe.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/analysis/y_axis.h"
#include "support/expect_error.h"

using namespace tfwb;

namespace {

// A u8 primary of 6 x 5 x 4 voxels with values 0..19 and an f32 y volume with whole values
// -3..8 and one NaN voxel, neither a function of the other.
Volume primary_volume() {
  Volume v({6, 5, 4}, ScalarType::U8);
  auto voxels = v.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<std::uint8_t>((i * 7) % 20);
  return v;
}
Volume y_volume() {
  Volume v({6, 5, 4}, ScalarType::F32);
  auto voxels = v.mutable_voxels<float>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<float>(static_cast<int>((i * 5) % 12) - 3);
  voxels[17] = std::numeric_limits<float>::quiet_NaN();
  return v;
}

// floor((v - lo) N / (hi - lo)) in integers (whole values, whole window ends), clamped into the bins.
std::size_t exact_bin(double v, double lo, double hi, std::size_t bins) {
  if (v <= lo) return 0;
  if (v >= hi) return bins - 1;
  const auto offset = static_cast<long long>(v - lo), width = static_cast<long long>(hi - lo);
  return std::min(static_cast<std::size_t>(offset * static_cast<long long>(bins) / width), bins - 1);
}

struct ReferenceCounts {
  std::vector<double> counts;
  std::size_t outside = 0, nonfinite_y = 0;
};

ReferenceCounts reference(const Volume& v, const Volume& y, const ValueWindow& w, const ValueWindow& yr,
                          std::size_t nv, std::size_t ny) {
  ReferenceCounts r;
  r.counts.assign(nv * ny, 0.0);
  for (std::size_t i = 0; i < v.voxel_count(); ++i) {
    const double value = v.value(i), yv = y.value(i);
    if (value < w.lo || value > w.hi) ++r.outside;
    else if (!std::isfinite(yv)) ++r.nonfinite_y;
    else r.counts[exact_bin(yv, yr.lo, yr.hi, ny) * nv + exact_bin(value, w.lo, w.hi, nv)] += 1.0;
  }
  return r;
}

void expect_matches(const Histogram2D& h, const ReferenceCounts& r) {
  ASSERT_EQ(h.counts.size(), r.counts.size());
  for (std::size_t i = 0; i < r.counts.size(); ++i) EXPECT_EQ(h.counts[i], r.counts[i]) << "cell " << i;
  EXPECT_EQ(h.outside_window, r.outside);
  EXPECT_EQ(h.nonfinite_gradient, r.nonfinite_y);
  EXPECT_EQ(h.nonfinite_value, 0u);
}

}  // namespace

TEST(JointHistogram, CountsEveryPairLikeAnExactCount) {
  const Volume v = primary_volume(), y = y_volume();
  const ValueWindow yr = default_y_range(y);
  EXPECT_EQ(yr.lo, -3.0);
  EXPECT_EQ(yr.hi, 8.0);
  for (const auto& [nv, ny] : {std::pair<std::size_t, std::size_t>{5, 11}, {20, 4}, {3, 1}, {7, 300}}) {
    const ValueWindow w{0.0, 19.0};
    const Histogram2D h = compute_joint_histogram(v, y, yr, nv, ny, w);
    ASSERT_TRUE(h.y_range.has_value());
    EXPECT_EQ(h.y_range->lo, -3.0);
    EXPECT_EQ(h.y_range->hi, 8.0);
    expect_matches(h, reference(v, y, w, yr, nv, ny));
    EXPECT_EQ(h.total(), v.voxel_count());
    EXPECT_EQ(h.nonfinite_gradient, 1u);  // the NaN voxel
  }
}

TEST(JointHistogram, ValueWindowAndYRangeClampAsDocumented) {
  const Volume v = primary_volume(), y = y_volume();
  const ValueWindow w{4.0, 14.0}, yr{0.0, 4.0};  // y below 0 lands in bin 0, above 4 in the last bin
  const Histogram2D h = compute_joint_histogram(v, y, yr, 10, 4, w);
  expect_matches(h, reference(v, y, w, yr, 10, 4));
  EXPECT_GT(h.outside_window, 0u);
  EXPECT_EQ(h.total(), v.voxel_count());
}

TEST(JointHistogram, CsvNamesTheYAxisInDataUnits) {
  const Volume v = primary_volume(), y = y_volume();
  const Histogram2D h = compute_joint_histogram(v, y, {-3.0, 8.0}, 4, 2, {0.0, 19.0});
  const std::string csv = histogram_csv(h);
  EXPECT_EQ(csv.substr(0, 10), "y_lo,y_hi,");
  EXPECT_NE(csv.find("\n-3,2.5,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2.5,8,"), std::string::npos) << csv;
}

TEST(JointHistogram, NormalizedYMapsTheRangeOntoZeroToOne) {
  const Volume y = y_volume();
  const LargeArray<float> n = normalized_y(y, {-3.0, 8.0});
  for (std::size_t i = 0; i < y.voxel_count(); ++i) {
    if (i == 17) {
      EXPECT_TRUE(std::isnan(n[i]));
      continue;
    }
    EXPECT_FLOAT_EQ(n[i], static_cast<float>((y.value(i) + 3.0) / 11.0)) << i;
  }
  const LargeArray<float> clamped = normalized_y(y, {0.0, 4.0});
  for (std::size_t i = 0; i < y.voxel_count(); ++i) {
    if (i != 17) {
      EXPECT_FLOAT_EQ(clamped[i], static_cast<float>(std::clamp(y.value(i) / 4.0, 0.0, 1.0))) << i;
    }
  }
}

TEST(JointHistogram, BadArgumentsThrow) {
  const Volume v = primary_volume(), y = y_volume();
  const Volume small({2, 2, 2}, ScalarType::U8);
  EXPECT_THROW(compute_joint_histogram(v, small, {0.0, 1.0}, 4, 4, {0.0, 19.0}), std::invalid_argument);
  EXPECT_THROW(compute_joint_histogram(v, y, {2.0, 1.0}, 4, 4, {0.0, 19.0}), std::invalid_argument);
  EXPECT_THROW(compute_joint_histogram(v, y, {0.0, 1.0}, 4, 0, {0.0, 19.0}), std::invalid_argument);
  EXPECT_THROW(compute_joint_histogram(v, y, {0.0, 1.0}, 4, 2000, {0.0, 19.0}), std::invalid_argument);
}

TEST(YVolumeGrid, OtherDimsAreRefusedNamingTheFileAndBothDims) {
  const Volume v = primary_volume();
  const Volume other({6, 5, 3}, ScalarType::U8);
  test::expect_error([&] { check_y_volume_grid(v, other, "flair.nii.gz"); }, "flair.nii.gz", {},
                     "dims 6 x 5 x 3 but the volume has 6 x 5 x 4");
}

TEST(YVolumeGrid, SpacingOriginAndAxesMustAgreeWithinTheTolerance) {
  const Volume v = primary_volume();
  Volume y = y_volume();
  y.set_spacing_mm({1.0, 1.0, 1.0 + 0.5 * kYAxisGridTolerance});
  y.set_origin_mm({0.0, 0.5 * kYAxisGridTolerance, 0.0});
  EXPECT_NO_THROW(check_y_volume_grid(v, y, "y.nrrd"));
  y.set_spacing_mm({1.0, 1.0, 1.5});
  test::expect_error([&] { check_y_volume_grid(v, y, "y.nrrd"); }, "y.nrrd", {}, "spacing 1 x 1 x 1.5 mm");
  y.set_spacing_mm({1.0, 1.0, 1.0});
  y.set_origin_mm({0.0, 0.0, 2.0});
  test::expect_error([&] { check_y_volume_grid(v, y, "y.nrrd"); }, "y.nrrd", {}, "origin 0 x 0 x 2 mm");
  y.set_origin_mm({0.0, 0.0, 0.0});
  y.mutable_metadata().axes[0] = {0.0, 1.0, 0.0};
  y.mutable_metadata().axes[1] = {1.0, 0.0, 0.0};
  test::expect_error([&] { check_y_volume_grid(v, y, "y.nrrd"); }, "y.nrrd", {}, "index axis x points along 0 x 1 x 0");
}

TEST(VolumeAnalysisYAxis, JointHistogramAndNormalizedYAreCachedAndDroppedWithTheYVolume) {
  VolumeAnalysis analysis(primary_volume());
  EXPECT_FALSE(analysis.y_volume());
  EXPECT_THROW(analysis.joint_histogram(), std::logic_error);
  EXPECT_THROW(analysis.default_y_range(), std::logic_error);
  EXPECT_THROW(analysis.set_y_volume(std::make_shared<const Volume>(Dims{2, 2, 2}, ScalarType::U8)),
               std::invalid_argument);
  analysis.set_y_volume(std::make_shared<const Volume>(y_volume()));
  const Histogram2D& h = analysis.joint_histogram({.value_bins = 5, .gradient_bins = 11});
  expect_matches(h, reference(analysis.volume(), *analysis.y_volume(), {0.0, 19.0}, {-3.0, 8.0}, 5, 11));
  analysis.joint_histogram({.value_bins = 5, .gradient_bins = 11});
  analysis.normalized_y(analysis.default_y_range());
  analysis.normalized_y(analysis.default_y_range());
  EXPECT_EQ(analysis.compute_counts().joint_histogram, 1);
  EXPECT_EQ(analysis.compute_counts().normalized_y, 1);
  EXPECT_EQ(analysis.compute_counts().gradient_magnitudes, 0);  // y needs no gradient
  analysis.set_y_volume(std::make_shared<const Volume>(primary_volume()));
  const Histogram2D& again = analysis.joint_histogram({.value_bins = 5, .gradient_bins = 11});
  EXPECT_EQ(analysis.compute_counts().joint_histogram, 2);
  EXPECT_EQ(again.y_range->hi, 19.0);
}

TEST(ProbeY, YAtTheSamplesIsTrilinearAsGIs) {
  // y = x / 7 on an 8^3 grid: along a ray in x through voxel centres, y at a sample is its x / 7.
  Volume v({8, 8, 8}, ScalarType::U8);
  Volume y({8, 8, 8}, ScalarType::U8);
  auto yv = y.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < yv.size(); ++i) yv[i] = static_cast<std::uint8_t>(i % 8);
  const LargeArray<float> n = normalized_y(y, {0.0, 7.0});
  const std::vector<float> magnitudes(v.voxel_count(), 0.f);
  const ProbeResult r = probe_ray(v, {0.0, 1.0}, magnitudes, 1.0, {{-1.0, 3.0, 4.0}, {1.0, 0.0, 0.0}});
  ASSERT_GT(r.samples.size(), 10u);
  const std::vector<float> ys = probe_y(v, std::span<const float>(n.data(), n.size()), r);
  ASSERT_EQ(ys.size(), r.samples.size());
  for (std::size_t k = 0; k < ys.size(); ++k)
    EXPECT_NEAR(ys[k], std::clamp(r.samples[k].position_mm[0], 0.0, 7.0) / 7.0, 1e-6) << k;
  EXPECT_THROW(probe_y(v, std::span<const float>(n.data(), 10), r), std::invalid_argument);
}
