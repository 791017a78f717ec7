// A second volume as the 2D TF's y axis (classify/analysis/y_axis.h).
#include "classify/analysis/y_axis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "classify/analysis/value_binner.h"
#include "classify/error.h"
#include "classify/parallel.h"

namespace tfwb {
namespace {

std::string triple(const Vec3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%g x %g x %g", v[0], v[1], v[2]);
  return text;
}

std::string dims_text(const Dims& d) {
  return std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]);
}

}  // namespace

void check_y_volume_grid(const Volume& primary, const Volume& y, const std::string& y_file) {
  if (y.dims() != primary.dims())
    throw Error(y_file, "", "the y volume has dims " + dims_text(y.dims()) + " but the volume has " +
                                dims_text(primary.dims()) + "; a y volume must lie on the volume's grid");
  const double tolerance =
      kYAxisGridTolerance * *std::min_element(primary.spacing_mm().begin(), primary.spacing_mm().end());
  for (int a = 0; a < 3; ++a) {
    if (std::abs(y.spacing_mm()[a] - primary.spacing_mm()[a]) > tolerance)
      throw Error(y_file, "", "the y volume has spacing " + triple(y.spacing_mm()) + " mm but the volume has " +
                                  triple(primary.spacing_mm()) + " mm; a y volume must lie on the volume's grid");
    if (std::abs(y.origin_mm()[a] - primary.origin_mm()[a]) > tolerance)
      throw Error(y_file, "", "the y volume has origin " + triple(y.origin_mm()) + " mm but the volume has " +
                                  triple(primary.origin_mm()) + " mm; a y volume must lie on the volume's grid");
  }
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      if (std::abs(y.metadata().axes[a][c] - primary.metadata().axes[a][c]) > kYAxisGridTolerance)
        throw Error(y_file, "", std::string("the y volume's index axis ") + "xyz"[a] + " points along " +
                                    triple(y.metadata().axes[a]) + " but the volume's along " +
                                    triple(primary.metadata().axes[a]) + "; a y volume must lie on the volume's grid");
}

ValueWindow default_y_range(const Volume& y) { return {y.range().min, y.range().max}; }

LargeArray<float> normalized_y(const Volume& y, const ValueWindow& range) {
  LargeArray<float> out(y.voxel_count());
  float* o = out.data();
  parallel_for(0, y.voxel_count(), [&](std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i) {
      const double v = y.value(i);
      o[i] = std::isfinite(v) ? range.normalize(v) : std::numeric_limits<float>::quiet_NaN();
    }
  });
  return out;
}

Histogram2D compute_joint_histogram(const Volume& volume, const Volume& y, const ValueWindow& y_range,
                                    std::size_t value_bins, std::size_t y_bins, const ValueWindow& window) {
  if (y.voxel_count() != volume.voxel_count())
    throw std::invalid_argument("joint histogram: a y volume of " + std::to_string(y.voxel_count()) + " voxels for " +
                                std::to_string(volume.voxel_count()));
  if (!std::isfinite(y_range.lo) || !std::isfinite(y_range.hi) || y_range.hi < y_range.lo)
    throw std::invalid_argument("joint histogram: the y range must be finite with lo <= hi");
  if (y_bins < 1 || y_bins > kMaxHistogram2DBins)
    throw std::invalid_argument("2D histogram y bins must lie in [1, " + std::to_string(kMaxHistogram2DBins) +
                                "], got " + std::to_string(y_bins));
  // Each voxel's y bin by the value bins' exact rule, handed to the 2D count as the bin's centre
  // on [0, 1] with g_max 1, which puts it back into the same bin.
  const ValueBinner binner(y_range, y_bins);
  LargeArray<float> centres(y.voxel_count());
  float* c = centres.data();
  const double bins = static_cast<double>(y_bins);
  parallel_for(0, y.voxel_count(), [&](std::size_t i0, std::size_t i1) {
    for (std::size_t i = i0; i < i1; ++i) {
      const std::uint16_t code = binner.code(y.value(i));
      const std::size_t bin = code == binner.below() ? 0 : code == binner.above() ? y_bins - 1 : code;
      c[i] = code == binner.nonfinite() ? std::numeric_limits<float>::quiet_NaN()
                                        : static_cast<float>((static_cast<double>(bin) + 0.5) / bins);
    }
  });
  Histogram2D h = compute_histogram_2d(volume, std::span<const float>(c, y.voxel_count()), 1.0, value_bins, y_bins,
                                       window);
  h.gradient_max = 0.0;
  h.y_range = y_range;
  return h;
}

}  // namespace tfwb
