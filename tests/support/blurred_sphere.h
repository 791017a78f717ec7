#pragma once
// A blurred sphere for the boundary tests: f = outside + (inside - outside) erfc((r - R) / (sigma sqrt 2)) / 2,
// r the physical distance (mm) from the volume's centre: an erf-blurred step with a known sigma
// in mm, over any spacing.
#include <cmath>
#include <numbers>

#include "classify/volume.h"

namespace tfwb::test {

struct BlurredSphere {
  Dims dims{64, 64, 64};
  Vec3d spacing_mm{1.0, 1.0, 1.0};
  double radius_mm = 18.0;
  double sigma_mm = 2.0;
  double inside = 500.0, outside = 100.0;
  // The centre off the voxel grid's symmetry (voxels), so that the voxels' distances spread.
  Vec3d centre_offset{0.31, 0.17, 0.23};

  double midpoint() const { return 0.5 * (inside + outside); }
  Volume make() const {
    Volume v(dims, ScalarType::F32, spacing_mm);
    auto voxels = v.mutable_voxels<float>();
    for (std::size_t z = 0; z < dims[2]; ++z)
      for (std::size_t y = 0; y < dims[1]; ++y)
        for (std::size_t x = 0; x < dims[0]; ++x) {
          auto d = [&](std::size_t i, int a) { return (static_cast<double>(i) - 0.5 * static_cast<double>(dims[a] - 1) - centre_offset[a]) * spacing_mm[a]; };
          const double r = std::sqrt(d(x, 0) * d(x, 0) + d(y, 1) * d(y, 1) + d(z, 2) * d(z, 2));
          voxels[v.index(x, y, z)] = static_cast<float>(
              outside + (inside - outside) * 0.5 * std::erfc((r - radius_mm) / (sigma_mm * std::numbers::sqrt2)));
        }
    return v;
  }
};

}  // namespace tfwb::test
