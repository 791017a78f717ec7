#pragma once
// Histograms over the second derivative along the gradient (second_derivative.h), for boundary
// finding (Kindlmann and Durkin 1998): value x f'' (2D) and the histogram volume over
// (value, |grad f|, f'').
//
// Bins:
//   value  N bins over the value window, as histogram.h (v == hi in the last bin; outside the
//          window counted apart).
//   g      M bins over g = GradientNormalizer(g_max)(|grad f|) in [0, 1], as histogram.h's 2D
//          histogram: |grad f| above g_max falls in the last bin.
//   f''    K bins over [-H, H] (H = f''_max > 0, symmetric), bin k holding
//          -H + k w <= f'' < -H + (k + 1) w, w = 2H / K; values beyond +-H are clamped into the end
//          bins (as g is clamped to 1). With K odd, the middle bin is centred on f'' = 0, so that
//          the homogeneous voxels (f'' = 0 exactly) count as 0 and bias no mean. H = 0 (no f''
//          anywhere) puts every voxel into the middle bin.
// A voxel whose value, |grad f| or f'' is not finite is counted apart (nonfinite). Every voxel
// is counted exactly once.
#include <cstddef>
#include <span>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

inline constexpr std::size_t kDefaultSecondDerivativeBins = 65;   // odd: a bin centred on 0
inline constexpr std::size_t kDefaultHistogramVolumeValueBins = 256;
inline constexpr std::size_t kDefaultHistogramVolumeGradientBins = 128;  // the 2D TF's resolution
inline constexpr std::size_t kMaxHistogramVolumeBins = 1024;  // per axis
inline constexpr std::size_t kMaxHistogramVolumeCells = std::size_t{1} << 26;  // all three axes

// The f'' bin edges and centres of K bins over [-H, H].
struct SecondDerivativeBins {
  double max = 0.0;  // H
  std::size_t bins = kDefaultSecondDerivativeBins;
  std::size_t bin_of(double second_derivative) const;
  double centre(std::size_t k) const { return max * (-1.0 + (2.0 * static_cast<double>(k) + 1.0) / static_cast<double>(bins)); }
};

// Value x f'': counts[k * value_bins + i].
struct HistogramValueSecondDerivative {
  ValueWindow window;
  std::size_t value_bins = 0;
  SecondDerivativeBins second_derivative;
  std::vector<double> counts;
  std::size_t outside_window = 0, nonfinite = 0;

  double count(std::size_t value_bin, std::size_t k) const { return counts[k * value_bins + value_bin]; }
  double binned() const;
};

// (value, g, f''): counts[i + value_bins (j + gradient_bins k)].
struct HistogramVolume {
  ValueWindow window;
  double gradient_max = 0.0;  // g_max, |grad f| per mm at g = 1
  std::size_t value_bins = 0, gradient_bins = 0;
  SecondDerivativeBins second_derivative;
  std::vector<double> counts;
  std::size_t outside_window = 0, nonfinite = 0;

  double count(std::size_t i, std::size_t j, std::size_t k) const { return counts[i + value_bins * (j + gradient_bins * k)]; }
  double binned() const;
  double value_centre(std::size_t i) const;
  double gradient_centre(std::size_t j) const {  // |grad f| per mm at the bin's middle
    return gradient_max * (static_cast<double>(j) + 0.5) / static_cast<double>(gradient_bins);
  }
};

// `second_derivatives` and `gradient_magnitudes` hold one value per voxel. Throw
// std::invalid_argument for bins outside [1, kMaxHistogramVolumeBins] (the histogram volume also
// for more than kMaxHistogramVolumeCells cells), a non-finite window or hi < lo, a negative or
// non-finite f''_max or g_max, or spans of the wrong size.
HistogramValueSecondDerivative compute_histogram_value_second_derivative(const Volume& volume,
                                                                         std::span<const float> second_derivatives,
                                                                         double second_derivative_max,
                                                                         std::size_t value_bins,
                                                                         std::size_t second_derivative_bins,
                                                                         const ValueWindow& window);
HistogramVolume compute_histogram_volume(const Volume& volume, std::span<const float> gradient_magnitudes,
                                         double g_max, std::span<const float> second_derivatives,
                                         double second_derivative_max, std::size_t value_bins,
                                         std::size_t gradient_bins, std::size_t second_derivative_bins,
                                         const ValueWindow& window);

}  // namespace tfwb
