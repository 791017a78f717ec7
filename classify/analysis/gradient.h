#pragma once
// Gradient of the data values in physical units (data units per mm): central differences,
// one-sided at the borders, spacing-aware. Computed multi-threaded.
//
//   inside:   df/dx = (f(x+1) - f(x-1)) / (2 h_x)      (seed eq. 9.3, divided by the distance)
//   borders:  df/dx = (f(1) - f(0)) / h_x,  (f(n-1) - f(n-2)) / h_x
//   an axis of size 1 has df/dx = 0.
// A non-finite voxel (NaN, +-Inf) has a NaN gradient, and the differences of its neighbours
// that read it are NaN or infinite; users exclude non-finite magnitudes (percentile() ignores
// them, the 2D histogram counts them apart).
#include <algorithm>
#include <array>
#include <functional>
#include <span>

#include "classify/large_array.h"
#include "classify/volume.h"

namespace tfwb {

// Histograms and g_max need only the magnitudes; shading needs the vectors (three times the memory).
enum class GradientParts { VectorsAndMagnitudes, MagnitudesOnly };

class GradientField {
 public:
  // `progress`, when set, is called with the fraction done (0..1), possibly from worker threads.
  static GradientField compute(const Volume& volume, GradientParts parts = GradientParts::VectorsAndMagnitudes,
                               const std::function<void(double)>& progress = {});

  const Dims& dims() const { return dims_; }
  bool has_vectors() const { return vectors_.size() != 0; }
  // Empty when computed with GradientParts::MagnitudesOnly.
  std::span<const std::array<float, 3>> vectors() const { return vectors_; }
  std::span<const float> magnitudes() const { return magnitudes_; }  // |grad f| (seed eq. 9.2)

  // The p-th percentile (0..100) of the finite gradient magnitudes; 0 when there is none.
  // Rule: linear interpolation between order statistics (Hyndman & Fan type 7, numpy's default):
  // with the n finite magnitudes sorted, x_0 <= ... <= x_{n-1}, q = p/100 (n - 1), k = floor(q):
  // result = x_k + (q - k) (x_{k+1} - x_k). So p = 0 is the minimum and p = 100 the maximum.
  // Exact (no binning error), found without a full sort. Throws std::invalid_argument unless
  // 0 <= p <= 100.
  double percentile(double p) const;

 private:
  Dims dims_{};
  LargeArray<std::array<float, 3>> vectors_;
  LargeArray<float> magnitudes_;
};

// The gradient vectors of every voxel without a full-size field: sink(row, vectors) gets each row
// of x (row = y + ny z, vectors.size() == nx) from the worker threads, each row once, with the
// same numbers as GradientField::vectors(). `progress` as in GradientField::compute.
using GradientRowSink = std::function<void(std::size_t row, std::span<const std::array<float, 3>> vectors)>;
void for_each_gradient_row(const Volume& volume, const GradientRowSink& sink,
                           const std::function<void(double)>& progress = {});
// The same for rows [row_begin, row_end) only (whole slices of a slab: row = y + ny z), in
// parallel.
void for_each_gradient_row(const Volume& volume, std::size_t row_begin, std::size_t row_end, const GradientRowSink& sink);

// The magnitudes |grad f| of every row the same way, bit for bit GradientField::magnitudes()
// (computed in the differences' type, then rounded to float; for_each_gradient_row's float
// vectors would round first), without a full-size field of them.
using GradientMagnitudeRowSink = std::function<void(std::size_t row, std::span<const float> magnitudes)>;
void for_each_gradient_magnitude_row(const Volume& volume, const GradientMagnitudeRowSink& sink,
                                     const std::function<void(double)>& progress = {});

// g_max default of DESIGN.md.
inline constexpr double kDefaultGradientPercentile = 99.9;

// DESIGN.md's gradient-magnitude domain: g = min(|grad f| / g_max, 1). NaN stays NaN; g_max == 0
// gives g = 0 (also for an infinite magnitude). The one definition the 2D histogram and
// VolumeAnalysis::normalized_gradient share, so that both bin the same g.
class GradientNormalizer {
 public:
  explicit GradientNormalizer(double g_max) : inverse_(g_max > 0.0 ? static_cast<float>(1.0 / g_max) : 0.0f) {}
  float operator()(float magnitude) const {
    if (magnitude != magnitude) return magnitude;  // NaN
    return inverse_ > 0.0f ? std::min(magnitude * inverse_, 1.0f) : 0.0f;
  }

 private:
  float inverse_;
};

}  // namespace tfwb
