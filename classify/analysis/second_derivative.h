#pragma once
// The second directional derivative of the data along the gradient direction (Kindlmann and
// Durkin 1998), in physical units (data units per mm^2):
//
//   f'' = (grad f)^T H (grad f) / |grad f|^2
//
// grad f is the gradient of gradient.h (central differences, one-sided at the borders, the same
// numbers), H the Hessian from central differences with the same spacing:
//   H_aa = (f(i+1) - 2 f(i) + f(i-1)) / h_a^2         along axis a; at a border the nearest
//                                                     inside voxel's difference; 0 when n_a < 3
//   H_ab = D_a D_b f   (a != b)                       the gradient's stencil along a applied to
//                                                     its stencil along b (one-sided at borders)
// Both are exact for quadratics inside the volume: f = x^2 gives H_xx = 2, f linear gives H = 0.
// Where |grad f| == 0 (homogeneous regions, extrema) f'' is 0. A non-finite voxel, or one whose
// stencil reads one, has a NaN f''. H is formed voxel by voxel and never stored.
#include <cstddef>
#include <functional>
#include <span>

#include "classify/large_array.h"
#include "classify/volume.h"

namespace tfwb {

// The f'' of every voxel, row by row without a full-size field: sink(row, values) gets each row
// of x (row = y + ny z, values.size() == nx) from the worker threads, each row once. `progress`
// (fraction 0..1) may be called from worker threads.
using SecondDerivativeRowSink = std::function<void(std::size_t row, std::span<const float> values)>;
void for_each_second_derivative_row(const Volume& volume, const SecondDerivativeRowSink& sink,
                                    const std::function<void(double)>& progress = {});

// f'' per voxel (4 bytes each), x fastest, as the rows above.
LargeArray<float> compute_second_derivative(const Volume& volume, const std::function<void(double)>& progress = {});

// The p-th percentile (0..100) of |f''| over the finite values, as GradientField::percentile
// (linear between order statistics); 0 when there is none. Throws std::invalid_argument unless
// 0 <= p <= 100.
double absolute_percentile(std::span<const float> values, double p);

// The default f'' range of the histograms: [-H, H] with H this percentile of |f''|. Higher than
// g_max's 99.9: f'' is extreme over a broad band at one sigma from each boundary, and clamping
// those voxels shrinks max h - min h, which inflates sigma (a little: docs/guidance.md).
inline constexpr double kDefaultSecondDerivativePercentile = 99.99;

}  // namespace tfwb
