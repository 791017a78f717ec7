#include "classify/analysis/derivative_histograms.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>

#include "classify/analysis/gradient.h"
#include "classify/parallel.h"

namespace tfwb {
namespace {

void check_bins(std::size_t bins, const char* axis) {
  if (bins < 1 || bins > kMaxHistogramVolumeBins)
    throw std::invalid_argument(std::string(axis) + " bins must lie in [1, " + std::to_string(kMaxHistogramVolumeBins) +
                                "], got " + std::to_string(bins));
}

void check_window(const ValueWindow& w) {
  if (!std::isfinite(w.lo) || !std::isfinite(w.hi) || w.hi < w.lo)
    throw std::invalid_argument("the histogram window must be finite with lo <= hi");
}

void check_max(double max, const char* what) {
  if (!(std::isfinite(max) && max >= 0.0)) throw std::invalid_argument(std::string(what) + " must be finite and >= 0");
}

void check_size(std::span<const float> values, const Volume& volume, const char* what) {
  if (values.size() != volume.voxel_count())
    throw std::invalid_argument(std::string(what) + " must hold one value per voxel");
}

// floor((v - lo) N / (hi - lo)) clamped to the last bin, as histogram.h; -1 outside the window.
struct ValueBins {
  double lo, hi, n, width;
  std::size_t bins;
  ValueBins(const ValueWindow& w, std::size_t b)
      : lo(w.lo), hi(w.hi), n(static_cast<double>(b)), width(w.hi > w.lo ? w.hi - w.lo : 1.0), bins(b) {}
  bool inside(double v) const { return v >= lo && v <= hi; }
  std::size_t bin(double v) const { return std::min(static_cast<std::size_t>((v - lo) * n / width), bins - 1); }
};

// Counts the voxels into `cells` cells: cell(i, c) says where voxel i goes and, when binned, sets
// its cell c. At most four partial histograms at once, so that a big histogram volume is not
// copied once per thread.
struct Tally {
  std::vector<double> counts;
  std::size_t outside = 0, nonfinite = 0;
};
enum class Where { Binned, Outside, Nonfinite };
template <class Cell>
Tally tally(std::size_t voxels, std::size_t cells, Cell&& cell) {
  Tally total;
  total.counts.assign(cells, 0.0);
  std::mutex merge;
  parallel_for(
      0, voxels,
      [&](std::size_t i0, std::size_t i1) {
        Tally local;
        local.counts.assign(cells, 0.0);
        for (std::size_t i = i0; i < i1; ++i) {
          std::size_t c = 0;
          switch (cell(i, c)) {
            case Where::Binned: local.counts[c] += 1.0; break;
            case Where::Outside: ++local.outside; break;
            case Where::Nonfinite: ++local.nonfinite; break;
          }
        }
        std::lock_guard lock(merge);
        for (std::size_t c = 0; c < cells; ++c) total.counts[c] += local.counts[c];
        total.outside += local.outside, total.nonfinite += local.nonfinite;
      },
      std::max<std::size_t>(1 << 16, (voxels + 3) / 4));
  return total;
}

}  // namespace

std::size_t SecondDerivativeBins::bin_of(double f2) const {
  if (!(max > 0.0)) return bins / 2;
  const double q = std::clamp(f2 / max, -1.0, 1.0);
  return std::min(static_cast<std::size_t>((q + 1.0) * 0.5 * static_cast<double>(bins)), bins - 1);
}

double HistogramValueSecondDerivative::binned() const { return std::accumulate(counts.begin(), counts.end(), 0.0); }
double HistogramVolume::binned() const { return std::accumulate(counts.begin(), counts.end(), 0.0); }

double HistogramVolume::value_centre(std::size_t i) const {
  return window.lo + (window.hi - window.lo) * (static_cast<double>(i) + 0.5) / static_cast<double>(value_bins);
}

HistogramValueSecondDerivative compute_histogram_value_second_derivative(const Volume& volume,
                                                                         std::span<const float> second_derivatives,
                                                                         double second_derivative_max,
                                                                         std::size_t value_bins,
                                                                         std::size_t second_derivative_bins,
                                                                         const ValueWindow& window) {
  check_bins(value_bins, "value");
  check_bins(second_derivative_bins, "f''");
  check_window(window);
  check_max(second_derivative_max, "f''_max");
  check_size(second_derivatives, volume, "the f'' values");
  HistogramValueSecondDerivative h;
  h.window = window;
  h.value_bins = value_bins;
  h.second_derivative = {second_derivative_max, second_derivative_bins};
  const ValueBins vb(window, value_bins);
  Tally t = tally(volume.voxel_count(), value_bins * second_derivative_bins, [&](std::size_t i, std::size_t& c) {
    const double v = volume.value(i);
    const float f2 = second_derivatives[i];
    if (!std::isfinite(v) || !std::isfinite(f2)) return Where::Nonfinite;
    if (!vb.inside(v)) return Where::Outside;
    c = vb.bin(v) + value_bins * h.second_derivative.bin_of(f2);
    return Where::Binned;
  });
  h.counts = std::move(t.counts);
  h.outside_window = t.outside;
  h.nonfinite = t.nonfinite;
  return h;
}

HistogramVolume compute_histogram_volume(const Volume& volume, std::span<const float> gradient_magnitudes,
                                         double g_max, std::span<const float> second_derivatives,
                                         double second_derivative_max, std::size_t value_bins,
                                         std::size_t gradient_bins, std::size_t second_derivative_bins,
                                         const ValueWindow& window) {
  check_bins(value_bins, "value");
  check_bins(gradient_bins, "gradient");
  check_bins(second_derivative_bins, "f''");
  if (value_bins * gradient_bins * second_derivative_bins > kMaxHistogramVolumeCells)
    throw std::invalid_argument("the histogram volume may have at most " + std::to_string(kMaxHistogramVolumeCells) +
                                " cells");
  check_window(window);
  check_max(g_max, "g_max");
  check_max(second_derivative_max, "f''_max");
  check_size(gradient_magnitudes, volume, "the gradient magnitudes");
  check_size(second_derivatives, volume, "the f'' values");
  HistogramVolume h;
  h.window = window;
  h.gradient_max = g_max;
  h.value_bins = value_bins;
  h.gradient_bins = gradient_bins;
  h.second_derivative = {second_derivative_max, second_derivative_bins};
  const ValueBins vb(window, value_bins);
  const GradientNormalizer normalize(g_max);
  const double gb = static_cast<double>(gradient_bins);
  Tally t = tally(volume.voxel_count(), value_bins * gradient_bins * second_derivative_bins,
                  [&](std::size_t i, std::size_t& c) {
                    const double v = volume.value(i);
                    const float m = gradient_magnitudes[i], f2 = second_derivatives[i];
                    if (!std::isfinite(v) || !std::isfinite(m) || !std::isfinite(f2)) return Where::Nonfinite;
                    if (!vb.inside(v)) return Where::Outside;
                    const std::size_t j =
                        std::min(static_cast<std::size_t>(static_cast<double>(normalize(m)) * gb), gradient_bins - 1);
                    c = vb.bin(v) + value_bins * (j + gradient_bins * h.second_derivative.bin_of(f2));
                    return Where::Binned;
                  });
  h.counts = std::move(t.counts);
  h.outside_window = t.outside;
  h.nonfinite = t.nonfinite;
  return h;
}

}  // namespace tfwb
