// Empty-space skipping's bricks for the cubic filters (classify/analysis/cubic_brick_ranges.h).
#include "classify/analysis/cubic_brick_ranges.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tfwb {
namespace {

// x in float, rounded down (up) where the nearest float lies above (below) it.
float float_below(double x) {
  const float f = static_cast<float>(x);
  return f > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float float_above(double x) {
  const float f = static_cast<float>(x);
  return f < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

}  // namespace

BrickRanges cubic_tap_ranges(const Dims& dims, std::span<const float> taps, std::size_t brick_voxels) {
  return brick_ranges(dims, taps, brick_voxels, 2);
}

BrickRanges cubic_brick_ranges(ReconstructionFilter filter, const BrickRanges& taps, double gradients_per_slope) {
  if (!is_cubic(filter)) throw std::invalid_argument("cubic_brick_ranges: trilinear bricks are brick_ranges'");
  if (taps.halo_voxels != 2) throw std::invalid_argument("cubic_brick_ranges: the taps' ranges need a halo of 2 voxels");
  BrickRanges r = taps;
  const double overshoot = filter == ReconstructionFilter::CatmullRom ? kCatmullRomOvershoot : 0.0;
  const double slope = cubic_slope_per_range(filter);
  if (gradients_per_slope > 0.0) {
    r.g_min.assign(r.brick_count(), 0.f);
    r.g_max.assign(r.brick_count(), 0.f);
  } else {
    r.g_min.clear();
    r.g_max.clear();
  }
  for (std::size_t b = 0; b < r.brick_count(); ++b) {
    const double lo = taps.s_min[b], hi = taps.s_max[b], width = hi - lo;
    r.s_min[b] = float_below(lo - overshoot * width);
    r.s_max[b] = float_above(hi + overshoot * width);
    // A relative margin covers the shader's float rounding.
    if (gradients_per_slope > 0.0 && width > 0.0)
      r.g_max[b] = static_cast<float>(std::min(1.0, slope * width * gradients_per_slope * (1.0 + 1e-4)));
  }
  return r;
}

}  // namespace tfwb
