#pragma once
// Tricubic reconstruction on the voxel grid as the slice shaders do it
// (render/slicer/shaders/slice/filters.glsl): world position (mm, box centred at the origin) ->
// voxel coordinate u (centres at whole u), the 4 x 4 x 4 taps i-1 .. i+2 around i = floor(u),
// each clamped to the volume (the texture's clamp to edge), weighted by a cubic's weights at
// f = u - i (classify/analysis/bspline_prefilter.h). The value and its derivative along each
// axis (per voxel) come from the same taps.
#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "classify/analysis/bspline_prefilter.h"
#include "classify/reconstruction_filter.h"
#include "classify/volume.h"

namespace tfwb {

struct CubicCell {
  std::array<std::size_t, 4> index[3];  // per axis the taps' indices (clamped)
  CubicWeights weight[3];
  std::size_t stride[3];

  // sum_abc w_a w_b w_c v and, with `derivative`, its derivatives d/du per axis.
  template <class T>
  double sample(const T* values, glm::dvec3* derivative = nullptr) const {
    double v = 0.0;
    glm::dvec3 d(0.0);
    for (int c = 0; c < 4; ++c) {
      for (int b = 0; b < 4; ++b) {
        const std::size_t row = index[1][b] * stride[1] + index[2][c] * stride[2];
        double vx = 0.0, dx = 0.0;
        for (int a = 0; a < 4; ++a) {
          const double x = static_cast<double>(values[row + index[0][a]]);
          vx += weight[0].w[a] * x;
          dx += weight[0].dw[a] * x;
        }
        const double wy = weight[1].w[b], wz = weight[2].w[c];
        v += wy * wz * vx;
        if (derivative) {
          d.x += wy * wz * dx;
          d.y += weight[1].dw[b] * wz * vx;
          d.z += wy * weight[2].dw[c] * vx;
        }
      }
    }
    if (derivative) *derivative = d;
    return v;
  }

  // A bound on |ds/du_a| anywhere in the cell, per axis a: the cubic's derivative is a
  // combination of the differences of neighbouring taps along a, whose weights' magnitudes sum
  // to at most 1 for the B-spline (non-negative, summing to 1, across the other axes too) and
  // 2.25 along a times 1.25 per other axis for Catmull-Rom.
  template <class T>
  glm::dvec3 slope_bound(ReconstructionFilter filter, const T* values) const {
    const double factor = filter == ReconstructionFilter::BSpline ? 1.0 : 2.25 * 1.25 * 1.25;
    glm::dvec3 bound(0.0);
    for (int c = 0; c < 4; ++c)
      for (int b = 0; b < 4; ++b)
        for (int a = 0; a < 4; ++a) {
          const double v = values[index[0][a] + index[1][b] * stride[1] + index[2][c] * stride[2]];
          if (a < 3) bound.x = std::max(bound.x, std::abs(values[index[0][a + 1] + index[1][b] * stride[1] + index[2][c] * stride[2]] - v));
          if (b < 3) bound.y = std::max(bound.y, std::abs(values[index[0][a] + index[1][b + 1] * stride[1] + index[2][c] * stride[2]] - v));
          if (c < 3) bound.z = std::max(bound.z, std::abs(values[index[0][a] + index[1][b] * stride[1] + index[2][c + 1] * stride[2]] - v));
        }
    return factor * bound;
  }
};

inline CubicCell cubic_cell(ReconstructionFilter filter, const Dims& dims, const glm::dvec3& spacing_mm, const glm::dvec3& p_mm) {
  CubicCell cell;
  cell.stride[0] = 1;
  cell.stride[1] = dims[0];
  cell.stride[2] = dims[0] * dims[1];
  for (int a = 0; a < 3; ++a) {
    const double n = static_cast<double>(dims[a]);
    const double u = (p_mm[a] + 0.5 * n * spacing_mm[a]) / spacing_mm[a] - 0.5;
    const double i = std::floor(u);
    cell.weight[a] = filter == ReconstructionFilter::BSpline ? bspline_weights(u - i) : catmull_rom_weights(u - i);
    for (int k = 0; k < 4; ++k) {
      const double tap = std::clamp(i - 1.0 + k, 0.0, n - 1.0);
      cell.index[a][k] = static_cast<std::size_t>(tap);
    }
  }
  return cell;
}

}  // namespace tfwb
