#pragma once
// The prefilter that makes the cubic B-spline interpolate the voxels (seed ch. 18; Unser,
// Aldroubi and Eden 1991): coefficients c with sum_k c_k beta3(i - k) = f_i at every voxel i,
// so that the spline s(p) = sum_k c_k beta3(p - k) passes through the data.
//
// The spline is evaluated with the edge coefficients repeated beyond the volume (the texture's
// clamp to edge), so the coefficients solve that system exactly: along each axis and line,
// (c_(i-1) + 4 c_i + c_(i+1)) / 6 = f_i with c_(-1) = c_0 and c_n = c_(n-1), a tridiagonal,
// strictly diagonally dominant system solved in double by elimination (Thomas), axis by axis
// (the 3D system is the tensor product of the three). A line of one voxel keeps its value.
#include <span>

#include "classify/volume.h"

namespace tfwb {

// Replaces `values` (dims[0] * dims[1] * dims[2], x fastest) by their B-spline coefficients,
// lines in parallel. Throws std::invalid_argument when the sizes disagree.
void bspline_prefilter(std::span<float> values, const Dims& dims);

// The cubic B-spline's weights for the four taps i-1 .. i+2 around a point at fraction f in
// [0, 1] past tap i, and their derivatives d/df.
struct CubicWeights {
  double w[4];
  double dw[4];
};
inline CubicWeights bspline_weights(double f) {
  const double g = 1.0 - f, f2 = f * f, f3 = f2 * f;
  return {{g * g * g / 6.0, (4.0 - 6.0 * f2 + 3.0 * f3) / 6.0, (1.0 + 3.0 * f + 3.0 * f2 - 3.0 * f3) / 6.0, f3 / 6.0},
          {-0.5 * g * g, 1.5 * f2 - 2.0 * f, 0.5 + f - 1.5 * f2, 0.5 * f2}};
}
// The Catmull-Rom spline's (the interpolating cubic with tangents (f_(i+1) - f_(i-1)) / 2).
inline CubicWeights catmull_rom_weights(double f) {
  const double f2 = f * f, f3 = f2 * f;
  return {{0.5 * (-f3 + 2.0 * f2 - f), 0.5 * (3.0 * f3 - 5.0 * f2 + 2.0), 0.5 * (-3.0 * f3 + 4.0 * f2 + f), 0.5 * (f3 - f2)},
          {0.5 * (-3.0 * f2 + 4.0 * f - 1.0), 0.5 * (9.0 * f2 - 10.0 * f), 0.5 * (-9.0 * f2 + 8.0 * f + 1.0),
           0.5 * (3.0 * f2 - 2.0 * f)}};
}

}  // namespace tfwb
