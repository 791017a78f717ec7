#pragma once
// The data derived from one volume, computed lazily, once, and cached by what it depends on
// (DESIGN.md): the gradient field, g_max per percentile, the normalized gradient magnitude per
// g_max, and the histograms per parameters. Returned references stay valid as long as the
// VolumeAnalysis lives. Thread safe: concurrent callers wait for the one computation.
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <tuple>
#include <utility>
#include <vector>

#include "classify/analysis/contour_spectrum.h"
#include "classify/analysis/gradient.h"
#include "classify/analysis/histogram.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/large_array.h"
#include "classify/volume.h"

namespace tfwb {

struct Histogram1DParams {
  std::size_t bins = kDefaultHistogramBins;
  std::optional<ValueWindow> window = std::nullopt;  // default: the volume's min..max
};

struct Histogram2DParams {
  std::size_t value_bins = kDefaultHistogramBins;
  std::size_t gradient_bins = kDefaultGradientHistogramBins;
  std::optional<ValueWindow> window = std::nullopt;   // default: the volume's min..max
  std::optional<double> gradient_max = std::nullopt;  // g_max; default: gradient_max(kDefaultGradientPercentile)
  std::optional<ValueWindow> y_range = std::nullopt;  // joint_histogram: y's range; default: default_y_range()
};

class VolumeAnalysis {
 public:
  explicit VolumeAnalysis(std::shared_ptr<const Volume> volume);
  explicit VolumeAnalysis(Volume volume);

  const Volume& volume() const { return *volume_; }
  const std::shared_ptr<const Volume>& shared_volume() const { return volume_; }
  ValueWindow default_window() const { return volume_->default_window(); }

  // The full field (vectors and magnitudes), for shading. `progress` (fraction 0..1) is only
  // called when this call computes the field.
  const GradientField& gradient(const std::function<void(double)>& progress = {});
  // |grad f| per voxel: the full field's when it exists, else a magnitudes-only field (a quarter
  // of the memory), which is all that g_max and the histograms need.
  std::span<const float> gradient_magnitudes(const std::function<void(double)>& progress = {});
  // Where the 2D histogram, the contour spectrum and probing read |grad f|: the magnitudes
  // above when they are held (someone asked for them), else computed from the volume as read
  // (no 4 bytes a voxel held, a gradient pass per reader instead). Valid while this lives and
  // until release_gradient_data.
  MagnitudeSource magnitude_source();
  // g_max: the `percentile`-th percentile of |grad f| (see GradientField::percentile): from the
  // magnitudes when they are held, else streamed (classify/analysis/gradient_percentile.h, the
  // same number) without keeping them.
  double gradient_max(double percentile = kDefaultGradientPercentile);
  // g = GradientNormalizer(g_max)(|grad f|) per voxel: min(|grad f| / g_max, 1), NaN where
  // |grad f| is NaN, 0 when g_max == 0. Each distinct g_max keeps one float per voxel.
  // Throws std::invalid_argument for a negative or non-finite g_max.
  std::span<const float> normalized_gradient(double g_max);
  std::span<const float> normalized_gradient() { return normalized_gradient(gradient_max()); }

  // Frees the per-voxel gradient data (the field, the magnitudes, g per g_max) and keeps g_max
  // and the histograms, for a caller that needs no more of it (tfwb render, once its gradient
  // texels are made). References and spans returned before become invalid; a later call that
  // needs the data computes it again.
  void release_gradient_data();

  const Histogram1D& histogram_1d(const Histogram1DParams& params = {});
  const Histogram2D& histogram_2d(const Histogram2DParams& params = {});
  // Over the bins and window of histogram_1d(params), with |grad f| from magnitude_source().
  // Cached per bins and window, and kept by release_gradient_data. histogram_2d reads
  // magnitude_source() too.
  const ContourSpectrum& contour_spectrum(const Histogram1DParams& params = {});

  // The y axis of a multivariate 2D TF (classify/analysis/y_axis.h): a second volume on this
  // volume's grid, which the caller has checked with check_y_volume_grid. Setting it drops the y
  // data cached before. Throws std::invalid_argument for a null volume or another voxel count.
  void set_y_volume(std::shared_ptr<const Volume> y);
  const std::shared_ptr<const Volume>& y_volume() const { return y_volume_; }  // null without one
  // The y volume's min..max (the default y range); throws std::logic_error without a y volume.
  ValueWindow default_y_range() const;
  // y per voxel over `range` (classify/analysis/y_axis.h normalized_y), cached per range.
  std::span<const float> normalized_y(const ValueWindow& range);
  // The joint histogram of (value, y): params.gradient_bins y bins over params.y_range, cached.
  // Throws std::logic_error without a y volume.
  const Histogram2D& joint_histogram(const Histogram2DParams& params = {});

  // How many times each derived quantity was computed (for tests of the cache).
  struct ComputeCounts {
    int gradient = 0, gradient_magnitudes = 0, gradient_max = 0, normalized_gradient = 0, histogram_1d = 0,
        histogram_2d = 0, contour_spectrum = 0, normalized_y = 0, joint_histogram = 0;
  };
  ComputeCounts compute_counts() const;

 private:
  const GradientField& gradient_locked(const std::function<void(double)>& progress);
  const GradientField& magnitude_field_locked(const std::function<void(double)>& progress);
  MagnitudeSource magnitude_source_locked() const;
  double gradient_max_locked(double percentile);
  const Histogram1D& histogram_1d_locked(const Histogram1DParams& params);
  const LargeArray<float>& normalized_gradient_locked(double g_max);

  std::shared_ptr<const Volume> volume_;
  mutable std::mutex mutex_;
  std::unique_ptr<GradientField> gradient_;            // vectors and magnitudes
  std::unique_ptr<GradientField> magnitudes_only_;    // when magnitudes were needed first
  std::map<double, double> gradient_max_;                            // by percentile
  std::map<double, LargeArray<float>> normalized_gradient_;          // by g_max
  std::map<std::tuple<std::size_t, double, double>, Histogram1D> histogram_1d_;  // bins, lo, hi
  std::map<std::tuple<std::size_t, std::size_t, double, double, double>, Histogram2D>
      histogram_2d_;  // value bins, gradient bins, lo, hi, g_max
  std::map<std::tuple<std::size_t, double, double>, ContourSpectrum> contour_spectrum_;  // bins, lo, hi
  std::shared_ptr<const Volume> y_volume_;
  std::map<std::pair<double, double>, LargeArray<float>> normalized_y_;  // by y range
  std::map<std::tuple<std::size_t, std::size_t, double, double, double, double>, Histogram2D>
      joint_histogram_;  // value bins, y bins, lo, hi, y lo, y hi
  ComputeCounts counts_;
};

}  // namespace tfwb
