#pragma once
// Trilinear reconstruction on the voxel grid exactly as GL_LINEAR + GL_CLAMP_TO_EDGE does it on a
// 3D texture: world position (mm, box centred at the origin) -> voxel coordinate, clamped to the
// outermost voxel centres, eight weights.
#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "classify/volume.h"

namespace tfwb {

struct TrilinearCell {
  std::array<std::size_t, 8> index{};
  std::array<double, 8> weight{};

  template <class T>
  double sample(const T* values) const {
    double v = 0.0;
    for (int k = 0; k < 8; ++k) v += weight[k] * static_cast<double>(values[index[k]]);
    return v;
  }
  template <class T, std::size_t N>
  std::array<double, N> sample(const std::array<T, N>* values) const {
    std::array<double, N> v{};
    for (int k = 0; k < 8; ++k)
      for (std::size_t c = 0; c < N; ++c) v[c] += weight[k] * static_cast<double>(values[index[k]][c]);
    return v;
  }
};

inline TrilinearCell trilinear_cell(const Dims& dims, const glm::dvec3& spacing_mm, const glm::dvec3& p_mm) {
  std::array<std::size_t, 2> i[3];
  std::array<double, 2> w[3];
  for (int a = 0; a < 3; ++a) {
    const double n = static_cast<double>(dims[a]);
    // Voxel centres at (i + 1/2) spacing from the box's low face.
    const double u = std::clamp((p_mm[a] + 0.5 * n * spacing_mm[a]) / spacing_mm[a] - 0.5, 0.0, n - 1.0);
    const std::size_t i0 = std::min(static_cast<std::size_t>(u), dims[a] > 1 ? dims[a] - 2 : 0);
    const double f = dims[a] > 1 ? u - static_cast<double>(i0) : 0.0;
    i[a] = {i0, std::min(i0 + 1, dims[a] - 1)};
    w[a] = {1.0 - f, f};
  }
  TrilinearCell cell;
  for (int k = 0; k < 8; ++k) {
    const int bx = k & 1, by = (k >> 1) & 1, bz = (k >> 2) & 1;
    cell.index[k] = i[0][bx] + dims[0] * (i[1][by] + dims[1] * i[2][bz]);
    cell.weight[k] = w[0][bx] * w[1][by] * w[2][bz];
  }
  return cell;
}

}  // namespace tfwb
