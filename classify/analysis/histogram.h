#pragma once
// 1D and 2D histograms of a volume in the transfer-function domain (DESIGN.md, seed Fig. 17.4),
// counted with OpenCV's cv::calcHist.
//
// Value bins: N bins of width w = (hi - lo) / N over the value window; bin i holds the data
// values lo + i w <= v < lo + (i+1) w, the last bin also holds v == hi. A degenerate window
// (hi == lo) puts v == lo into bin 0. Values below lo or above hi are not binned but counted
// (below, above), and so are non-finite values (NaN and +-Inf, as in Volume::range()).
// Gradient bins (2D): M bins over the normalized gradient magnitude g in [0, 1]; bin j holds
// j/M <= g < (j+1)/M, the last bin also holds g == 1. Voxels whose g is NaN are counted apart.
// A joint histogram (classify/analysis/y_axis.h) has a second volume's values on the second
// axis instead of g: y_range is set, and the gradient bins are y bins over it.
// Every voxel is counted exactly once: binned or in one of the excluded counts.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "classify/analysis/gradient.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/volume.h"

namespace tfwb {

inline constexpr std::size_t kDefaultHistogramBins = 256;          // 1D, and value bins of 2D
inline constexpr std::size_t kDefaultGradientHistogramBins = 256;  // gradient bins of 2D
inline constexpr std::size_t kMaxHistogram1DBins = 65533;
inline constexpr std::size_t kMaxHistogram2DBins = 1024;           // per axis

// How counts are shown: linear count / max, or log(1 + count) / log(1 + max). Both in [0, 1].
enum class CountScale { Linear, Log };
float display_count(double count, double max_count, CountScale scale);

struct Histogram1D {
  ValueWindow window;
  std::vector<double> counts;  // whole numbers, exact up to 2^53
  std::size_t below = 0;       // finite values < window.lo
  std::size_t above = 0;       // finite values > window.hi
  std::size_t nonfinite = 0;   // NaN and +-Inf voxels

  std::size_t bins() const { return counts.size(); }
  double bin_lo(std::size_t i) const;
  double bin_hi(std::size_t i) const;
  double max_count() const;
  double binned() const;        // sum of counts
  std::size_t total() const;    // binned + below + above + nonfinite == the volume's voxel count
  std::vector<float> display(CountScale scale) const;
};

struct Histogram2D {
  ValueWindow window;
  double gradient_max = 0.0;  // the g_max that normalized |grad f|
  std::optional<ValueWindow> y_range;  // set for a joint histogram: the y volume's data values of the second axis
  std::size_t value_bins = 0, gradient_bins = 0;
  std::vector<double> counts;           // row-major by gradient bin: counts[g * value_bins + v]
  std::size_t outside_window = 0;       // finite values outside the window
  std::size_t nonfinite_value = 0;      // NaN and +-Inf values
  std::size_t nonfinite_gradient = 0;   // value in the window but g is NaN

  double count(std::size_t value_bin, std::size_t gradient_bin) const {
    return counts[gradient_bin * value_bins + value_bin];
  }
  double max_count() const;
  double binned() const;
  std::size_t total() const;  // binned + the three excluded counts == the voxel count
  std::vector<float> display(CountScale scale) const;  // same layout as counts
};

// Throw std::invalid_argument for bins outside [1, kMaxHistogram1DBins] (1D) or
// [1, kMaxHistogram2DBins] (2D, per axis), a non-finite window or hi < lo, or (2D) a span of
// magnitudes whose size is not the voxel count.
Histogram1D compute_histogram_1d(const Volume& volume, std::size_t bins, const ValueWindow& window);
// `gradient_magnitudes`: |grad f| per voxel (GradientField::magnitudes, or computed from the
// volume as read); each becomes g = GradientNormalizer(g_max)(|grad f|) before binning. Also
// throws for a negative or non-finite g_max.
Histogram2D compute_histogram_2d(const Volume& volume, const MagnitudeSource& gradient_magnitudes, double g_max,
                                 std::size_t value_bins, std::size_t gradient_bins, const ValueWindow& window);

}  // namespace tfwb
