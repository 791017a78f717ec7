#pragma once
// The second-derivative data of one volume (second_derivative.h, derivative_histograms.h),
// computed lazily, once, and cached by what it depends on, beside the VolumeAnalysis whose
// gradient magnitudes and g_max it uses: f'' per voxel (only when asked for), f''_max per
// percentile, and the histograms per parameters. Thread safe like VolumeAnalysis; returned
// references stay valid as long as this object lives. The VolumeAnalysis must outlive it.
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <tuple>

#include "classify/analysis/derivative_histograms.h"
#include "classify/analysis/second_derivative.h"
#include "classify/analysis/volume_analysis.h"

namespace tfwb {

struct HistogramVolumeParams {
  std::size_t value_bins = kDefaultHistogramVolumeValueBins;
  std::size_t gradient_bins = kDefaultHistogramVolumeGradientBins;
  std::size_t second_derivative_bins = kDefaultSecondDerivativeBins;
  std::optional<ValueWindow> window = std::nullopt;           // default: the volume's min..max
  std::optional<double> gradient_max = std::nullopt;          // default: VolumeAnalysis::gradient_max()
  std::optional<double> second_derivative_max = std::nullopt; // default: second_derivative_max()
};

struct HistogramValueSecondDerivativeParams {
  std::size_t value_bins = kDefaultHistogramBins;
  std::size_t second_derivative_bins = 255;
  std::optional<ValueWindow> window = std::nullopt;
  std::optional<double> second_derivative_max = std::nullopt;
};

class DerivativeAnalysis {
 public:
  explicit DerivativeAnalysis(VolumeAnalysis& analysis) : analysis_(analysis) {}

  VolumeAnalysis& volume_analysis() const { return analysis_; }
  // f'' per voxel; `progress` is only called when this call computes it.
  std::span<const float> second_derivative(const std::function<void(double)>& progress = {});
  // H of the f'' bins: the `percentile`-th percentile of |f''| (absolute_percentile).
  double second_derivative_max(double percentile = kDefaultSecondDerivativePercentile);

  const HistogramValueSecondDerivative& histogram_value_second_derivative(
      const HistogramValueSecondDerivativeParams& params = {});
  const HistogramVolume& histogram_volume(const HistogramVolumeParams& params = {});

  struct ComputeCounts {
    int second_derivative = 0, second_derivative_max = 0, histogram_2d = 0, histogram_volume = 0;
  };
  ComputeCounts compute_counts() const;

 private:
  const LargeArray<float>& second_derivative_locked(const std::function<void(double)>& progress);
  double second_derivative_max_locked(double percentile);

  VolumeAnalysis& analysis_;
  mutable std::mutex mutex_;
  std::unique_ptr<LargeArray<float>> second_derivative_;
  std::map<double, double> second_derivative_max_;  // by percentile
  std::map<std::tuple<std::size_t, std::size_t, double, double, double>, HistogramValueSecondDerivative>
      histogram_2d_;  // value bins, f'' bins, lo, hi, f''_max
  std::map<std::tuple<std::size_t, std::size_t, std::size_t, double, double, double, double>, HistogramVolume>
      histogram_volume_;  // value, g and f'' bins, lo, hi, g_max, f''_max
  ComputeCounts counts_;
};

}  // namespace tfwb
