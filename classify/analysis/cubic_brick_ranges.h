#pragma once
// Empty-space skipping's bricks for the cubic reconstruction filters (classify/reconstruction_filter.h):
// bounds on what the filter returns, value and derivative, anywhere in a brick's region, from the
// range [lo, hi] of the values it weights over the brick's voxels grown by 2 (brick_ranges with
// halo_voxels 2: every tap of every point of the region), w = hi - lo. Per axis f in [0, 1) is
// the point's fraction past its tap i; the weights are classify/analysis/bspline_prefilter.h's.
//
// B-spline (of the prefiltered coefficients c):
//   s = sum_abc wx_a wy_b wz_c c_abc, each weight >= 0, along each axis summing to 1: a convex
//   combination, s in [lo, hi] of the coefficients.
//   ds/du_x = sum_bc wy_b wz_c sum_a dw_a c_abc with sum_a dw_a = 0; only dw_2 = 1/2 + f - 3/2 f^2
//   and dw_3 = f^2 / 2 are positive, together 1/2 + f - f^2 <= 3/4 (f = 1/2), so |ds/du| <= 3/4 w.
//   (The shader's paired linear fetches keep both: convex pairs, derivative weights d1 = -d0.)
// Catmull-Rom (of the voxels):
//   w_0 = -f (1 - f)^2 / 2 and w_3 = -f^2 (1 - f) / 2 are <= 0, w_1, w_2 >= 0: the positive part
//   p = 1 + f (1 - f) / 2, the negative n = p - 1, p + n = 1 + f (1 - f) <= 5/4. A tensor weight is
//   positive where an even number of its three factors is negative, so the positive weights sum
//   to P = (prod_axes (p + n) + prod_axes (p - n)) / 2 = (prod_axes (1 + f (1 - f)) + 1) / 2
//   <= ((5/4)^3 + 1) / 2 = 189/128, at f = 1/2 on every axis. With the taps v in [lo, hi] and the
//   weights W summing to 1: s - lo = sum W (v - lo) <= P w and hi - s <= P w, so
//   s in [lo - (P - 1) w, hi + (P - 1) w], P - 1 = 61/128.
//   ds/du_x is a combination of the taps with coefficients dwx_a wy_b wz_c summing to 0: at most
//   half the sum of their magnitudes times w, (sum |dw|)(sum |w_y|)(sum |w_z|) / 2 w. sum |dw| is
//   twice its positive part: dw_2 for f < 1/3 (<= 4/3), dw_0 + dw_2 = 6 f (1 - f) for f in
//   [1/3, 2/3] (<= 3/2), dw_0 + dw_2 + dw_3 = 5 f - 9/2 f^2 above (<= 4/3); sum |w| = p + n <= 5/4:
//   |ds/du| <= 3 (5/4)^2 / 2 w = 75/32 w.
#include <cstddef>
#include <span>

#include "classify/analysis/brick_occupancy.h"
#include "classify/reconstruction_filter.h"

namespace tfwb {

// Catmull-Rom's overshoot past its taps' range on either side, per unit of that range's width.
inline constexpr double kCatmullRomOvershoot = 61.0 / 128.0;

// A cubic filter's bound on |ds/du| (s per voxel, along any axis) per unit of its taps' range
// width: 3/4 for the B-spline, 75/32 for Catmull-Rom. Trilinear has none here (0).
constexpr double cubic_slope_per_range(ReconstructionFilter filter) {
  return filter == ReconstructionFilter::BSpline ? 0.75 : filter == ReconstructionFilter::CatmullRom ? 75.0 / 32.0 : 0.0;
}

// The ranges of the taps the cubic `filter` weights in each brick's region (halo 2): the
// B-spline's coefficients or Catmull-Rom's voxels, x fastest, one per voxel.
BrickRanges cubic_tap_ranges(const Dims& dims, std::span<const float> taps, std::size_t brick_voxels = 16);

// The bricks' s ranges of what `filter` returns in their regions, from its taps' ranges (halo 2,
// else std::invalid_argument): the B-spline's as they are, Catmull-Rom's widened by
// kCatmullRomOvershoot of their width on either side. With gradients_per_slope > 0 also g's
// ranges: g = min(1, |grad f| / g_max) where grad f / g_max = ds/du_a * scale_a per axis and
// gradients_per_slope = |scale|; g <= min(1, cubic_slope_per_range * w * |scale|), and 0 where
// the taps are all equal (a flat neighbourhood's derivative is exactly 0).
BrickRanges cubic_brick_ranges(ReconstructionFilter filter, const BrickRanges& taps, double gradients_per_slope = 0.0);

}  // namespace tfwb
