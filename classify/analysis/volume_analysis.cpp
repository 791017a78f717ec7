#include "classify/analysis/volume_analysis.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "classify/analysis/gradient_percentile.h"
#include "classify/analysis/y_axis.h"
#include "classify/parallel.h"

namespace tfwb {

VolumeAnalysis::VolumeAnalysis(std::shared_ptr<const Volume> volume) : volume_(std::move(volume)) {
  if (!volume_) throw std::invalid_argument("VolumeAnalysis needs a volume");
  volume_->range();  // computed now, so that later (concurrent) calls only read it
}

VolumeAnalysis::VolumeAnalysis(Volume volume) : VolumeAnalysis(std::make_shared<const Volume>(std::move(volume))) {}

const GradientField& VolumeAnalysis::gradient(const std::function<void(double)>& progress) {
  std::lock_guard lock(mutex_);
  return gradient_locked(progress);
}

std::span<const float> VolumeAnalysis::gradient_magnitudes(const std::function<void(double)>& progress) {
  std::lock_guard lock(mutex_);
  return magnitude_field_locked(progress).magnitudes();
}

double VolumeAnalysis::gradient_max(double percentile) {
  std::lock_guard lock(mutex_);
  return gradient_max_locked(percentile);
}

std::span<const float> VolumeAnalysis::normalized_gradient(double g_max) {
  std::lock_guard lock(mutex_);
  return normalized_gradient_locked(g_max);
}

const Histogram1D& VolumeAnalysis::histogram_1d(const Histogram1DParams& params) {
  std::lock_guard lock(mutex_);
  return histogram_1d_locked(params);
}

const Histogram1D& VolumeAnalysis::histogram_1d_locked(const Histogram1DParams& params) {
  const ValueWindow window = params.window.value_or(default_window());
  const auto key = std::make_tuple(params.bins, window.lo, window.hi);
  if (auto it = histogram_1d_.find(key); it != histogram_1d_.end()) return it->second;
  Histogram1D h = compute_histogram_1d(*volume_, params.bins, window);
  ++counts_.histogram_1d;
  return histogram_1d_.emplace(key, std::move(h)).first->second;
}

const Histogram2D& VolumeAnalysis::histogram_2d(const Histogram2DParams& params) {
  std::lock_guard lock(mutex_);
  const ValueWindow window = params.window.value_or(default_window());
  const double g_max = params.gradient_max ? *params.gradient_max : gradient_max_locked(kDefaultGradientPercentile);
  const auto key = std::make_tuple(params.value_bins, params.gradient_bins, window.lo, window.hi, g_max);
  if (auto it = histogram_2d_.find(key); it != histogram_2d_.end()) return it->second;
  Histogram2D h = compute_histogram_2d(*volume_, magnitude_source_locked(), g_max, params.value_bins,
                                       params.gradient_bins, window);
  ++counts_.histogram_2d;
  return histogram_2d_.emplace(key, std::move(h)).first->second;
}

const ContourSpectrum& VolumeAnalysis::contour_spectrum(const Histogram1DParams& params) {
  std::lock_guard lock(mutex_);
  const ValueWindow window = params.window.value_or(default_window());
  const auto key = std::make_tuple(params.bins, window.lo, window.hi);
  if (auto it = contour_spectrum_.find(key); it != contour_spectrum_.end()) return it->second;
  const Histogram1D& h = histogram_1d_locked({.bins = params.bins, .window = window});
  ContourSpectrum s = compute_contour_spectrum(*volume_, magnitude_source_locked(), h);
  ++counts_.contour_spectrum;
  return contour_spectrum_.emplace(key, std::move(s)).first->second;
}

void VolumeAnalysis::set_y_volume(std::shared_ptr<const Volume> y) {
  if (!y) throw std::invalid_argument("set_y_volume needs a volume");
  if (y->voxel_count() != volume_->voxel_count())
    throw std::invalid_argument("a y volume of " + std::to_string(y->voxel_count()) + " voxels for a volume of " +
                                std::to_string(volume_->voxel_count()));
  y->range();
  std::lock_guard lock(mutex_);
  y_volume_ = std::move(y);
  normalized_y_.clear();
  joint_histogram_.clear();
}

ValueWindow VolumeAnalysis::default_y_range() const {
  std::lock_guard lock(mutex_);
  if (!y_volume_) throw std::logic_error("default_y_range: no y volume");
  return tfwb::default_y_range(*y_volume_);
}

std::span<const float> VolumeAnalysis::normalized_y(const ValueWindow& range) {
  std::lock_guard lock(mutex_);
  if (!y_volume_) throw std::logic_error("normalized_y: no y volume");
  const auto key = std::make_pair(range.lo, range.hi);
  auto it = normalized_y_.find(key);
  if (it == normalized_y_.end()) {
    it = normalized_y_.emplace(key, tfwb::normalized_y(*y_volume_, range)).first;
    ++counts_.normalized_y;
  }
  return {it->second.data(), it->second.size()};
}

const Histogram2D& VolumeAnalysis::joint_histogram(const Histogram2DParams& params) {
  std::lock_guard lock(mutex_);
  if (!y_volume_) throw std::logic_error("joint_histogram: no y volume");
  const ValueWindow window = params.window.value_or(default_window());
  const ValueWindow y_range = params.y_range.value_or(tfwb::default_y_range(*y_volume_));
  const auto key =
      std::make_tuple(params.value_bins, params.gradient_bins, window.lo, window.hi, y_range.lo, y_range.hi);
  if (auto it = joint_histogram_.find(key); it != joint_histogram_.end()) return it->second;
  Histogram2D h =
      compute_joint_histogram(*volume_, *y_volume_, y_range, params.value_bins, params.gradient_bins, window);
  ++counts_.joint_histogram;
  return joint_histogram_.emplace(key, std::move(h)).first->second;
}

void VolumeAnalysis::release_gradient_data() {
  std::lock_guard lock(mutex_);
  gradient_.reset();
  magnitudes_only_.reset();
  normalized_gradient_.clear();
}

VolumeAnalysis::ComputeCounts VolumeAnalysis::compute_counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

const GradientField& VolumeAnalysis::gradient_locked(const std::function<void(double)>& progress) {
  if (!gradient_) {
    gradient_ = std::make_unique<GradientField>(
        GradientField::compute(*volume_, GradientParts::VectorsAndMagnitudes, progress));
    ++counts_.gradient;
  }
  return *gradient_;
}

MagnitudeSource VolumeAnalysis::magnitude_source() {
  std::lock_guard lock(mutex_);
  return magnitude_source_locked();
}

MagnitudeSource VolumeAnalysis::magnitude_source_locked() const {
  if (gradient_) return gradient_->magnitudes();
  if (magnitudes_only_) return magnitudes_only_->magnitudes();
  return MagnitudeSource::computed_from(*volume_);
}

const GradientField& VolumeAnalysis::magnitude_field_locked(const std::function<void(double)>& progress) {
  if (gradient_) return *gradient_;
  if (!magnitudes_only_) {
    magnitudes_only_ = std::make_unique<GradientField>(
        GradientField::compute(*volume_, GradientParts::MagnitudesOnly, progress));
    ++counts_.gradient_magnitudes;
  }
  return *magnitudes_only_;
}

double VolumeAnalysis::gradient_max_locked(double percentile) {
  if (auto it = gradient_max_.find(percentile); it != gradient_max_.end()) return it->second;
  // From the magnitudes when they are held (the histograms keep them); else streamed from the
  // volume, the same number without a magnitude per voxel (4 bytes each).
  const GradientField* held = gradient_ ? gradient_.get() : magnitudes_only_.get();
  const double g_max = held ? held->percentile(percentile) : streamed_gradient_percentile(*volume_, percentile);
  ++counts_.gradient_max;
  gradient_max_.emplace(percentile, g_max);
  return g_max;
}

const LargeArray<float>& VolumeAnalysis::normalized_gradient_locked(double g_max) {
  if (!(std::isfinite(g_max) && g_max >= 0.0))
    throw std::invalid_argument("g_max must be finite and >= 0, got " + std::to_string(g_max));
  if (auto it = normalized_gradient_.find(g_max); it != normalized_gradient_.end()) return it->second;
  const std::span<const float> m = magnitude_field_locked({}).magnitudes();
  LargeArray<float> g(m.size());
  const GradientNormalizer normalize(g_max);
  parallel_for(
      0, m.size(),
      [&](std::size_t i0, std::size_t i1) {
        for (std::size_t i = i0; i < i1; ++i) g[i] = normalize(m[i]);
      },
      1 << 16);
  ++counts_.normalized_gradient;
  return normalized_gradient_.emplace(g_max, std::move(g)).first->second;
}

}  // namespace tfwb
