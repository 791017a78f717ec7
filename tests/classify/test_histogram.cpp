// Histograms (1D, 2D), the lazy cache of derived data, and the histogram images and CSV files.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "classify/analysis/histogram.h"
#include "classify/analysis/histogram_image.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/error.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

template <class T>
Volume volume_of(Dims dims, const std::vector<double>& stored) {
  Volume v(dims, scalar_type_of<T>());
  auto voxels = v.mutable_voxels<T>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<T>(stored[i % stored.size()]);
  return v;
}

// The documented binning rule, voxel by voxel, in exact integer arithmetic: the tests' data
// values are multiples of 1/2 and their windows have integer ends.
std::size_t reference_bin(double v, const ValueWindow& w, std::size_t bins) {
  if (!(w.hi > w.lo)) return 0;
  const auto twice_offset = static_cast<long long>(2.0 * (v - w.lo));
  const auto twice_width = static_cast<long long>(2.0 * (w.hi - w.lo));
  EXPECT_EQ(static_cast<double>(twice_offset), 2.0 * (v - w.lo));
  EXPECT_EQ(static_cast<double>(twice_width), 2.0 * (w.hi - w.lo));
  const long long bin = twice_offset * static_cast<long long>(bins) / twice_width;  // floor: both >= 0
  return std::min(static_cast<std::size_t>(bin), bins - 1);
}

Histogram1D reference_1d(const Volume& volume, std::size_t bins, const ValueWindow& w) {
  Histogram1D h;
  h.window = w;
  h.counts.assign(bins, 0.0);
  for (std::size_t i = 0; i < volume.voxel_count(); ++i) {
    const double v = volume.value(i);
    if (!std::isfinite(v)) ++h.nonfinite;
    else if (v < w.lo) ++h.below;
    else if (v > w.hi) ++h.above;
    else h.counts[reference_bin(v, w, bins)] += 1.0;
  }
  return h;
}

Histogram2D reference_2d(const Volume& volume, std::span<const float> magnitudes, double g_max, std::size_t nv,
                         std::size_t ng, const ValueWindow& w) {
  const GradientNormalizer normalize(g_max);
  Histogram2D h;
  h.window = w;
  h.value_bins = nv;
  h.gradient_bins = ng;
  h.counts.assign(nv * ng, 0.0);
  for (std::size_t i = 0; i < volume.voxel_count(); ++i) {
    const double v = volume.value(i);
    if (!std::isfinite(v)) ++h.nonfinite_value;
    else if (v < w.lo || v > w.hi) ++h.outside_window;
    else if (std::isnan(magnitudes[i])) ++h.nonfinite_gradient;
    else {
      const double gc = normalize(magnitudes[i]);
      const std::size_t gb = std::min(static_cast<std::size_t>(gc * static_cast<double>(ng)), ng - 1);
      h.counts[gb * nv + reference_bin(v, w, nv)] += 1.0;
    }
  }
  return h;
}

void expect_same(const Histogram1D& a, const Histogram1D& b) {
  ASSERT_EQ(a.bins(), b.bins());
  for (std::size_t i = 0; i < a.bins(); ++i) EXPECT_EQ(a.counts[i], b.counts[i]) << "bin " << i;
  EXPECT_EQ(a.below, b.below);
  EXPECT_EQ(a.above, b.above);
  EXPECT_EQ(a.nonfinite, b.nonfinite);
}

void expect_same(const Histogram2D& a, const Histogram2D& b) {
  ASSERT_EQ(a.counts.size(), b.counts.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.counts.size(); ++i) differing += a.counts[i] != b.counts[i];
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(a.outside_window, b.outside_window);
  EXPECT_EQ(a.nonfinite_value, b.nonfinite_value);
  EXPECT_EQ(a.nonfinite_gradient, b.nonfinite_gradient);
}

// A random volume of type `type` with integer data values in [-20, 40] (every type holds them
// after the value mapping data = 0.5 stored + offset).
Volume random_volume(ScalarType type, Dims dims, unsigned seed) {
  Volume v(dims, type);
  std::mt19937 rng(seed);
  const bool is_unsigned = type == ScalarType::U8 || type == ScalarType::U16 || type == ScalarType::U32;
  std::uniform_int_distribution<int> stored(is_unsigned ? 0 : -40, is_unsigned ? 120 : 80);
  visit_scalar(type, [&](auto tag) {
    using T = decltype(tag);
    for (T& x : v.mutable_voxels<T>()) x = static_cast<T>(stored(rng));
  });
  v.set_value_mapping(0.5, is_unsigned ? -20.0 : 0.0);
  return v;
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    rows.emplace_back();
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) rows.back().push_back(cell);
  }
  return rows;
}

const ScalarType kAllTypes[] = {ScalarType::U8,  ScalarType::I8,  ScalarType::U16, ScalarType::I16,
                                ScalarType::U32, ScalarType::I32, ScalarType::F32, ScalarType::F64};

}  // namespace

TEST(Histogram1D, HandCheckedCountsAndTheClosedLastBin) {
  // Window [0, 4], 4 bins of width 1: [0,1) [1,2) [2,3) [3,4]. 4 joins the last bin, 5 is above.
  const Volume v = volume_of<std::uint8_t>({10, 1, 1}, {0, 0, 1, 2, 2, 2, 3, 4, 4, 5});
  const Histogram1D h = compute_histogram_1d(v, 4, {0.0, 4.0});
  EXPECT_EQ(h.counts, (std::vector<double>{2, 1, 3, 3}));
  EXPECT_EQ(h.below, 0u);
  EXPECT_EQ(h.above, 1u);
  EXPECT_EQ(h.nonfinite, 0u);
  EXPECT_EQ(h.total(), v.voxel_count());
  EXPECT_DOUBLE_EQ(h.bin_lo(2), 2.0);
  EXPECT_DOUBLE_EQ(h.bin_hi(3), 4.0);
  EXPECT_DOUBLE_EQ(h.max_count(), 3.0);
}

TEST(Histogram1D, EveryVoxelTypeGivesTheSameHandCheckedCounts) {
  // Data values -2 .. 6 through scale 2 and offset -4 (stored 1 .. 5), window [-2, 6), 4 bins of 2.
  for (ScalarType type : kAllTypes) {
    Volume v({6, 2, 1}, type);
    visit_scalar(type, [&](auto tag) {
      using T = decltype(tag);
      const T stored[] = {1, 1, 2, 3, 3, 3, 4, 5, 5, 5, 5, 0};
      std::copy(std::begin(stored), std::end(stored), v.mutable_voxels<T>().begin());
    });
    v.set_value_mapping(2.0, -4.0);  // data: -2 -2 0 2 2 2 4 6 6 6 6 -4
    const Histogram1D h = compute_histogram_1d(v, 4, {-2.0, 6.0});
    EXPECT_EQ(h.counts, (std::vector<double>{2, 1, 3, 5})) << scalar_name(type);
    EXPECT_EQ(h.below, 1u) << scalar_name(type);
    EXPECT_EQ(h.total(), 12u);
  }
}

TEST(Histogram1D, MatchesTheReferenceForEveryTypeAndWindow) {
  for (ScalarType type : kAllTypes) {
    const Volume v = random_volume(type, {23, 17, 11}, 3);
    for (const ValueWindow w : {v.default_window(), ValueWindow{-5.0, 25.0}, ValueWindow{3.0, 3.0}}) {
      for (std::size_t bins : {1u, 7u, 256u, 1000u}) {
        SCOPED_TRACE(std::string(scalar_name(type)) + " bins " + std::to_string(bins) + " window " +
                     std::to_string(w.lo) + ".." + std::to_string(w.hi));
        const Histogram1D h = compute_histogram_1d(v, bins, w);
        expect_same(h, reference_1d(v, bins, w));
        EXPECT_EQ(h.total(), v.voxel_count());
      }
    }
  }
}

TEST(Histogram1D, NegativeScaleAndNonFiniteVoxels) {
  Volume v = volume_of<float>({4, 2, 1}, {1, 2, 3, 4, 5, 6, 7, 8});
  auto f = v.mutable_voxels<float>();
  f[1] = kNaN;
  f[2] = std::numeric_limits<float>::infinity();
  f[5] = -std::numeric_limits<float>::infinity();
  v.set_value_mapping(-1.0, 0.0);  // data -1 NaN -Inf -4 -5 +Inf -7 -8
  const ValueWindow w = v.default_window();
  EXPECT_EQ(w.lo, -8.0);
  EXPECT_EQ(w.hi, -1.0);
  const Histogram1D h = compute_histogram_1d(v, 7, w);
  EXPECT_EQ(h.nonfinite, 3u);
  EXPECT_EQ(h.counts, (std::vector<double>{1, 1, 0, 1, 1, 0, 1}));  // -8 -7 . -5 -4 . -1
  EXPECT_EQ(h.total(), v.voxel_count());
}

TEST(Histogram1D, CountsAbove2To24AreExact) {
  // calcHist returns float counts; 2^24 + 1 is not a float, so the pieces must add up in double.
  const std::size_t n = (std::size_t{1} << 24) + 1;
  Volume v({n, 1, 1}, ScalarType::U8);
  std::fill(v.mutable_voxels<std::uint8_t>().begin(), v.mutable_voxels<std::uint8_t>().end(), 9);
  const Histogram1D h = compute_histogram_1d(v, 16, {0.0, 255.0});
  EXPECT_EQ(h.counts[0], static_cast<double>(n));
  EXPECT_EQ(h.total(), n);
}

TEST(Histogram1D, RejectsBadParameters) {
  const Volume v = volume_of<std::uint8_t>({2, 1, 1}, {0, 1});
  EXPECT_THROW(compute_histogram_1d(v, 0, {0, 1}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_1d(v, kMaxHistogram1DBins + 1, {0, 1}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_1d(v, 4, {1, 0}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_1d(v, 4, {0, std::numeric_limits<double>::infinity()}), std::invalid_argument);
  EXPECT_NO_THROW(compute_histogram_1d(v, kMaxHistogram1DBins, {0, 1}));
}

TEST(DisplayCount, LinearAndLogScaling) {
  EXPECT_FLOAT_EQ(display_count(50, 200, CountScale::Linear), 0.25f);
  EXPECT_FLOAT_EQ(display_count(50, 200, CountScale::Log), static_cast<float>(std::log(51.0) / std::log(201.0)));
  EXPECT_FLOAT_EQ(display_count(200, 200, CountScale::Log), 1.0f);
  EXPECT_EQ(display_count(0, 200, CountScale::Log), 0.0f);
  EXPECT_EQ(display_count(0, 0, CountScale::Linear), 0.0f);
  const Volume v = volume_of<std::uint8_t>({4, 1, 1}, {0, 1, 1, 1});
  const std::vector<float> d = compute_histogram_1d(v, 2, {0, 1}).display(CountScale::Linear);
  EXPECT_FLOAT_EQ(d[0], 1.0f / 3.0f);
  EXPECT_FLOAT_EQ(d[1], 1.0f);
}

TEST(Histogram2D, HandCheckedSmallVolume) {
  // Row 0 0 10 10: |grad| = 0 5 5 0 (one-sided ends), g_max 5 -> g = 0 1 1 0.
  VolumeAnalysis a(volume_of<std::uint8_t>({4, 1, 1}, {0, 0, 10, 10}));
  EXPECT_DOUBLE_EQ(a.gradient_max(100.0), 5.0);
  const Histogram2D& h = a.histogram_2d({.value_bins = 2, .gradient_bins = 2, .gradient_max = 5.0});
  EXPECT_EQ(h.count(0, 0), 1.0);  // value 0, g 0
  EXPECT_EQ(h.count(0, 1), 1.0);  // value 0, g 1 (the closed last bin)
  EXPECT_EQ(h.count(1, 1), 1.0);
  EXPECT_EQ(h.count(1, 0), 1.0);
  EXPECT_EQ(h.total(), 4u);
}

TEST(Histogram2D, MatchesTheReferenceForEveryTypeAndBothCountingPaths) {
  std::mt19937 rng(5);
  const double g_max = 2.5;
  std::uniform_real_distribution<float> u(0.0f, 3.0f);  // g = m / 2.5, clamped to 1 above 2.5
  for (ScalarType type : kAllTypes) {
    const Volume v = random_volume(type, {19, 13, 9}, 8);
    std::vector<float> m(v.voxel_count());
    for (float& x : m) x = u(rng);
    m[3] = kNaN;
    m[100] = 2.5f;
    m[101] = 0.0f;
    m[102] = std::numeric_limits<float>::infinity();
    for (const ValueWindow w : {v.default_window(), ValueWindow{-3.0, 17.0}}) {
      for (auto [nv, ng] : {std::pair{256u, 256u}, std::pair{10u, 300u}, std::pair{33u, 1u}, std::pair{1024u, 1024u}}) {
        if (nv == 1024u && type != ScalarType::U8 && type != ScalarType::F32) continue;  // the largest, twice
        SCOPED_TRACE(std::string(scalar_name(type)) + " " + std::to_string(nv) + "x" + std::to_string(ng));
        const Histogram2D h = compute_histogram_2d(v, m, g_max, nv, ng, w);
        expect_same(h, reference_2d(v, m, g_max, nv, ng, w));
        EXPECT_EQ(h.total(), v.voxel_count());
      }
    }
    // g_max = 0 puts every voxel with a non-NaN magnitude into gradient bin 0.
    const Histogram2D zero = compute_histogram_2d(v, m, 0.0, 8, 8, v.default_window());
    double in_row_0 = 0;
    for (std::size_t b = 0; b < 8; ++b) in_row_0 += zero.count(b, 0);
    EXPECT_EQ(in_row_0, zero.binned());
    EXPECT_EQ(zero.nonfinite_gradient, 1u);
  }
}

TEST(Histogram2D, RejectsBadParameters) {
  const Volume v = volume_of<std::uint8_t>({2, 1, 1}, {0, 1});
  const std::vector<float> m(2, 0.5f), short_m(1, 0.5f);
  EXPECT_THROW(compute_histogram_2d(v, m, 1.0, 0, 4, {0, 1}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_2d(v, m, 1.0, 4, kMaxHistogram2DBins + 1, {0, 1}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_2d(v, short_m, 1.0, 4, 4, {0, 1}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_2d(v, m, 1.0, 4, 4, {2, 1}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_2d(v, m, -1.0, 4, 4, {0, 1}), std::invalid_argument);
  EXPECT_THROW(compute_histogram_2d(v, m, std::numeric_limits<double>::infinity(), 4, 4, {0, 1}), std::invalid_argument);
}

TEST(VolumeAnalysis, ConstantVolumeIsOneBinWithZeroGradientMax) {
  VolumeAnalysis a(volume_of<std::int16_t>({8, 7, 6}, {-300}));
  EXPECT_EQ(a.default_window().lo, -300.0);
  EXPECT_EQ(a.default_window().hi, -300.0);
  const Histogram1D& h1 = a.histogram_1d();
  EXPECT_EQ(h1.counts[0], 336.0);
  EXPECT_EQ(h1.binned(), 336.0);
  EXPECT_EQ(a.gradient_max(), 0.0);
  for (float g : a.normalized_gradient()) EXPECT_EQ(g, 0.0f);
  const Histogram2D& h2 = a.histogram_2d();
  EXPECT_EQ(h2.count(0, 0), 336.0);
  EXPECT_EQ(h2.total(), 336u);
  EXPECT_EQ(h2.nonfinite_gradient, 0u);
}

TEST(VolumeAnalysis, OneVoxelThickVolume) {
  std::vector<double> stored(30 * 20);
  for (std::size_t i = 0; i < stored.size(); ++i) stored[i] = static_cast<double>((i * 37) % 251);
  VolumeAnalysis a(volume_of<std::uint8_t>({30, 20, 1}, stored));
  for (const auto& d : a.gradient().vectors()) EXPECT_EQ(d[2], 0.0f);
  EXPECT_GT(a.gradient_max(), 0.0);
  EXPECT_EQ(a.histogram_1d().total(), 600u);
  EXPECT_EQ(a.histogram_1d({.bins = 17}).total(), 600u);
  const Histogram2D& h = a.histogram_2d();
  EXPECT_EQ(h.total(), 600u);
  EXPECT_EQ(h.binned(), 600.0);
}

TEST(VolumeAnalysis, FloatVolumeWithNaNVoxelsIsCountedNotCrashed) {
  std::vector<double> stored(10 * 10 * 10);
  for (std::size_t i = 0; i < stored.size(); ++i) stored[i] = std::sin(0.1 * static_cast<double>(i));
  Volume v = volume_of<float>({10, 10, 10}, stored);
  auto f = v.mutable_voxels<float>();
  for (std::size_t i = 0; i < f.size(); i += 97) f[i] = kNaN;  // 11 NaN voxels
  VolumeAnalysis a(std::move(v));
  const Histogram1D& h1 = a.histogram_1d();
  EXPECT_EQ(h1.nonfinite, 11u);
  EXPECT_EQ(h1.total(), 1000u);
  EXPECT_TRUE(std::isfinite(a.gradient_max()));
  EXPECT_GT(a.gradient_max(), 0.0);
  const Histogram2D& h2 = a.histogram_2d();
  EXPECT_EQ(h2.nonfinite_value, 11u);
  EXPECT_GT(h2.nonfinite_gradient, 0u);  // neighbours of NaN voxels
  EXPECT_EQ(h2.total(), 1000u);
  const auto g = a.normalized_gradient();
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!std::isnan(g[i])) {
      EXPECT_TRUE(g[i] >= 0.0f && g[i] <= 1.0f);
    }
  }
}

TEST(VolumeAnalysis, NormalizedGradientIsClampedRatio) {
  VolumeAnalysis a(volume_of<float>({5, 1, 1}, {0, 1, 4, 9, 16}));
  // |grad| = 1, 2, 4, 6, 7
  const auto g = a.normalized_gradient(4.0);
  const float expected[] = {0.25f, 0.5f, 1.0f, 1.0f, 1.0f};
  for (std::size_t i = 0; i < 5; ++i) EXPECT_FLOAT_EQ(g[i], expected[i]);
  for (float x : a.normalized_gradient(0.0)) EXPECT_EQ(x, 0.0f);
  EXPECT_THROW(a.normalized_gradient(-1.0), std::invalid_argument);
  EXPECT_THROW(a.normalized_gradient(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(VolumeAnalysis, ComputesEachDerivedQuantityOnce) {
  VolumeAnalysis a(random_volume(ScalarType::U16, {16, 16, 16}, 2));
  // g_max and the histograms need only the magnitudes: no gradient vectors are computed.
  const double g_max = a.gradient_max();
  EXPECT_EQ(a.gradient_max(kDefaultGradientPercentile), g_max);
  const float* magnitudes = a.gradient_magnitudes().data();
  EXPECT_EQ(a.gradient_magnitudes().data(), magnitudes);
  EXPECT_EQ(a.compute_counts().gradient_max, 1);
  EXPECT_EQ(a.compute_counts().gradient_magnitudes, 1);
  EXPECT_EQ(a.compute_counts().gradient, 0);

  const Histogram1D* h1 = &a.histogram_1d();
  EXPECT_EQ(&a.histogram_1d({.bins = 256, .window = a.default_window()}), h1);  // same key, spelled out
  EXPECT_EQ(a.compute_counts().histogram_1d, 1);
  EXPECT_NE(&a.histogram_1d({.bins = 64}), h1);
  EXPECT_NE(&a.histogram_1d({.bins = 256, .window = ValueWindow{0.0, 10.0}}), h1);
  EXPECT_EQ(a.compute_counts().histogram_1d, 3);

  const Histogram2D* h2 = &a.histogram_2d();
  EXPECT_EQ(h2->gradient_max, g_max);
  EXPECT_EQ(&a.histogram_2d({.gradient_max = g_max}), h2);
  EXPECT_EQ(a.compute_counts().histogram_2d, 1);
  const float* g = a.normalized_gradient().data();
  EXPECT_EQ(a.normalized_gradient(g_max).data(), g);
  EXPECT_EQ(a.compute_counts().normalized_gradient, 1);

  a.histogram_2d({.gradient_max = 2.0 * g_max});  // a new g_max: a new histogram
  a.histogram_2d({.gradient_max = 2.0 * g_max});
  a.normalized_gradient(2.0 * g_max);
  a.gradient_max(50.0);
  // The full field, once; its magnitudes equal the magnitudes-only field's.
  const GradientField* field = &a.gradient();
  EXPECT_EQ(&a.gradient(), field);
  ASSERT_TRUE(field->has_vectors());
  const auto counts = a.compute_counts();
  EXPECT_EQ(counts.gradient, 1);
  EXPECT_EQ(counts.gradient_magnitudes, 1);
  EXPECT_EQ(counts.gradient_max, 2);
  EXPECT_EQ(counts.normalized_gradient, 2);
  EXPECT_EQ(counts.histogram_2d, 2);
  EXPECT_TRUE(std::equal(field->magnitudes().begin(), field->magnitudes().end(), magnitudes));
}

TEST(VolumeAnalysis, NormalizedGradientBinsLikeTheHistogram) {
  // The 2D histogram's gradient bins count exactly the g that normalized_gradient returns.
  VolumeAnalysis a(random_volume(ScalarType::I16, {12, 11, 10}, 9));
  const double g_max = a.gradient_max(90.0);
  const Histogram2D& h = a.histogram_2d({.value_bins = 1, .gradient_bins = 7, .gradient_max = g_max});
  std::vector<double> per_bin(7, 0.0);
  for (float g : a.normalized_gradient(g_max)) per_bin[std::min<std::size_t>(static_cast<std::size_t>(g * 7.0), 6)] += 1;
  for (std::size_t b = 0; b < 7; ++b) EXPECT_EQ(h.count(0, b), per_bin[b]) << b;
}

TEST(VolumeAnalysis, SharesItsVolume) {
  auto volume = std::make_shared<const Volume>(volume_of<std::uint8_t>({3, 3, 3}, {1, 2, 3}));
  VolumeAnalysis a(volume);
  EXPECT_EQ(&a.volume(), volume.get());
  EXPECT_THROW(VolumeAnalysis(std::shared_ptr<const Volume>()), std::invalid_argument);
}

TEST(HistogramImage, OneDimensionalBarsFollowFigure17_4a) {
  // Counts 0, 1, 100: bin 0 empty (white), bin 2 the max (black full height), bin 1 a short
  // black bar under a taller grey log bar.
  std::vector<double> stored(101, 2.0);
  stored[0] = 1.0;
  Volume v = volume_of<std::uint8_t>({102, 1, 1}, stored);
  v.mutable_voxels<std::uint8_t>()[101] = 2;
  const Histogram1D h = compute_histogram_1d(v, 3, {0.0, 3.0});
  ASSERT_EQ(h.counts, (std::vector<double>{0, 1, 101}));
  const cv::Mat image = histogram_1d_image(h);
  ASSERT_EQ(image.type(), CV_8UC1);
  const int bar = 512 / 3;
  EXPECT_EQ(image.cols, 3 * bar);
  EXPECT_EQ(image.rows, kHistogram1DImageHeight);
  const int bottom = image.rows - 1;
  EXPECT_EQ(image.at<unsigned char>(0, bar / 2), 255);          // empty bin: white to the bottom
  EXPECT_EQ(image.at<unsigned char>(bottom, bar / 2), 255);
  EXPECT_EQ(image.at<unsigned char>(0, 2 * bar + 1), 0);        // max bin: black to the top
  const int log_top = image.rows - static_cast<int>(std::lround(h.display(CountScale::Log)[1] * image.rows));
  EXPECT_EQ(image.at<unsigned char>(bottom, bar + 1), 0);       // linear 1/101: a 3-pixel black bar
  EXPECT_EQ(image.at<unsigned char>(bottom - 10, bar + 1), kLogGrey);
  EXPECT_EQ(image.at<unsigned char>(log_top, bar + 1), kLogGrey);
  EXPECT_EQ(image.at<unsigned char>(log_top - 1, bar + 1), 255);

  const cv::Mat log_only = histogram_1d_image(h, Histogram1DView::Log);
  EXPECT_EQ(log_only.at<unsigned char>(bottom, bar + 1), kLogGrey);
  EXPECT_EQ(log_only.at<unsigned char>(0, 2 * bar + 1), kLogGrey);
  const cv::Mat linear_only = histogram_1d_image(h, Histogram1DView::Linear);
  EXPECT_EQ(linear_only.at<unsigned char>(bottom - 10, bar + 1), 255);
}

TEST(HistogramImage, TwoDimensionalIsLogScaledWithGradientUpward) {
  Histogram2D h;
  h.value_bins = 4;
  h.gradient_bins = 2;
  h.window = {0, 4};
  h.counts = {100, 0, 0, 0,   // g bin 0
              0, 0, 0, 9};    // g bin 1
  const cv::Mat image = histogram_2d_image(h);
  ASSERT_EQ(image.cols, 4 * 64);
  ASSERT_EQ(image.rows, 2 * 128);
  EXPECT_EQ(image.at<unsigned char>(image.rows - 1, 0), 0);     // bottom-left: g 0, value 0, the max
  EXPECT_EQ(image.at<unsigned char>(0, 0), 255);                // top-left: g 1, value 0, empty
  const double d = std::log(10.0) / std::log(101.0);
  EXPECT_EQ(image.at<unsigned char>(0, image.cols - 1), static_cast<unsigned char>(std::lround(255 * (1 - d))));
}

TEST(HistogramImage, PngRoundTripsThroughOpenCV) {
  test::TempDir dir;
  VolumeAnalysis a(random_volume(ScalarType::I16, {12, 10, 8}, 4));
  const cv::Mat image = histogram_2d_image(a.histogram_2d());
  write_png(dir / "h2.png", image);
  const cv::Mat back = cv::imread((dir / "h2.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0);
  EXPECT_THROW(write_png(dir / "missing-folder" / "h.png", image), Error);
  EXPECT_THROW(write_png(dir / "empty.png", cv::Mat()), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.png"));
}

TEST(HistogramCsv, OneDimensionalRowsAndSum) {
  const Volume v = volume_of<std::uint8_t>({10, 1, 1}, {0, 0, 1, 2, 2, 2, 3, 4, 4, 5});
  const Histogram1D h = compute_histogram_1d(v, 4, {0.0, 4.0});
  const auto rows = parse_csv(histogram_csv(h));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"bin", "value_lo", "value_hi", "count"}));
  EXPECT_EQ(rows[3], (std::vector<std::string>{"2", "2", "3", "3"}));
  EXPECT_EQ(rows[4], (std::vector<std::string>{"3", "3", "4", "3"}));
  test::TempDir dir;
  write_histogram_csv(dir / "h.csv", h);
  std::ifstream in(dir / "h.csv");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), histogram_csv(h));
  EXPECT_THROW(write_histogram_csv(dir / "no" / "h.csv", h), Error);
}

TEST(HistogramCsv, TwoDimensionalMatrixWithHeader) {
  VolumeAnalysis a(random_volume(ScalarType::F32, {9, 8, 7}, 6));
  const Histogram2D& h = a.histogram_2d({.value_bins = 5, .gradient_bins = 4});
  const auto rows = parse_csv(histogram_csv(h));
  ASSERT_EQ(rows.size(), 5u);
  ASSERT_EQ(rows[0].size(), 7u);
  EXPECT_EQ(rows[0][0], "g_lo");
  EXPECT_EQ(rows[0][1], "g_hi");
  EXPECT_DOUBLE_EQ(std::stod(rows[0][2]), h.window.lo);
  EXPECT_EQ(rows[2][0], "0.25");
  EXPECT_EQ(rows[2][1], "0.5");
  double sum = 0;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), 7u);
    for (std::size_t c = 2; c < 7; ++c) {
      EXPECT_EQ(std::stod(rows[r][c]), h.count(c - 2, r - 1));
      sum += std::stod(rows[r][c]);
    }
  }
  EXPECT_EQ(sum, static_cast<double>(a.volume().voxel_count()));
}
