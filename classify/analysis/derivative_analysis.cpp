#include "classify/analysis/derivative_analysis.h"

namespace tfwb {

std::span<const float> DerivativeAnalysis::second_derivative(const std::function<void(double)>& progress) {
  std::lock_guard lock(mutex_);
  const LargeArray<float>& field = second_derivative_locked(progress);
  return {field.data(), field.size()};
}

double DerivativeAnalysis::second_derivative_max(double percentile) {
  std::lock_guard lock(mutex_);
  return second_derivative_max_locked(percentile);
}

const HistogramValueSecondDerivative& DerivativeAnalysis::histogram_value_second_derivative(
    const HistogramValueSecondDerivativeParams& params) {
  std::lock_guard lock(mutex_);
  const ValueWindow window = params.window.value_or(analysis_.default_window());
  const double h_max = params.second_derivative_max ? *params.second_derivative_max
                                                    : second_derivative_max_locked(kDefaultSecondDerivativePercentile);
  const auto key = std::make_tuple(params.value_bins, params.second_derivative_bins, window.lo, window.hi, h_max);
  if (auto it = histogram_2d_.find(key); it != histogram_2d_.end()) return it->second;
  const LargeArray<float>& f2 = second_derivative_locked({});
  HistogramValueSecondDerivative h = compute_histogram_value_second_derivative(
      analysis_.volume(), {f2.data(), f2.size()}, h_max, params.value_bins, params.second_derivative_bins, window);
  ++counts_.histogram_2d;
  return histogram_2d_.emplace(key, std::move(h)).first->second;
}

const HistogramVolume& DerivativeAnalysis::histogram_volume(const HistogramVolumeParams& params) {
  std::lock_guard lock(mutex_);
  const ValueWindow window = params.window.value_or(analysis_.default_window());
  const double g_max = params.gradient_max ? *params.gradient_max : analysis_.gradient_max();
  const double h_max = params.second_derivative_max ? *params.second_derivative_max
                                                    : second_derivative_max_locked(kDefaultSecondDerivativePercentile);
  const auto key = std::make_tuple(params.value_bins, params.gradient_bins, params.second_derivative_bins, window.lo,
                                   window.hi, g_max, h_max);
  if (auto it = histogram_volume_.find(key); it != histogram_volume_.end()) return it->second;
  const LargeArray<float>& f2 = second_derivative_locked({});
  HistogramVolume h = compute_histogram_volume(analysis_.volume(), analysis_.gradient_magnitudes(), g_max,
                                               {f2.data(), f2.size()}, h_max, params.value_bins,
                                               params.gradient_bins, params.second_derivative_bins, window);
  ++counts_.histogram_volume;
  return histogram_volume_.emplace(key, std::move(h)).first->second;
}

DerivativeAnalysis::ComputeCounts DerivativeAnalysis::compute_counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

const LargeArray<float>& DerivativeAnalysis::second_derivative_locked(const std::function<void(double)>& progress) {
  if (!second_derivative_) {
    second_derivative_ = std::make_unique<LargeArray<float>>(compute_second_derivative(analysis_.volume(), progress));
    ++counts_.second_derivative;
  }
  return *second_derivative_;
}

double DerivativeAnalysis::second_derivative_max_locked(double percentile) {
  if (auto it = second_derivative_max_.find(percentile); it != second_derivative_max_.end()) return it->second;
  const LargeArray<float>& f2 = second_derivative_locked({});
  const double h_max = absolute_percentile({f2.data(), f2.size()}, percentile);
  ++counts_.second_derivative_max;
  second_derivative_max_.emplace(percentile, h_max);
  return h_max;
}

}  // namespace tfwb
