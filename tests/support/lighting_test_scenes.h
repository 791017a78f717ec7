#pragma once
// Scenes for the lighting tests: a sphere behind an absorbing slab (analytic shadow), and lit
// settings on the blob of render_test_scenes.h.
#include <algorithm>
#include <cmath>

#include "render/frame_settings.h"
#include "render/reference/trilinear_sampler.h"
#include "support/render_test_scenes.h"

namespace tfwb::test {

// s at p (mm, box centred at the origin), trilinear as the GL samples it.
inline double sample(const ScalarField& f, const glm::dvec3& p) {
  return trilinear_cell(f.dims, f.spacing_mm, p).sample(f.s.data());
}

// A TF whose extinction is linear in s: alpha(s) = 1 - exp(-k s) per l0 = 1 mm, so the optical
// depth along any path is k times the integral of s, white, n entries.
inline TfTable1D linear_extinction_tf(double k, std::size_t n = 1024) {
  TfTable1D tf;
  tf.l0 = 1.0;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);
    tf.entries[i].alpha = static_cast<float>(-std::expm1(-k * s));
    tf.entries[i].color = {1.f, 1.f, 1.f};
  }
  return tf;
}

// n^3 voxels of 1 mm: a ball of s = 1 (radius `radius` voxels, a one-voxel soft edge) centred
// at voxel x = ball_x, y = z = n / 2, and, with `slab`, a plate of s = slab_s over the voxels
// x in [slab_x0, slab_x0 + slab_voxels) through the whole box in y and z.
struct SlabAndBall {
  std::size_t n = 48;
  double ball_x = 18.0, radius = 8.0;
  std::size_t slab_x0 = 34, slab_voxels = 4;
  double slab_s = 0.5;

  ScalarField field(bool slab) const {
    ScalarField f;
    f.dims = {n, n, n};
    f.spacing_mm = glm::dvec3(1.0);
    f.s.assign(n * n * n, 0.f);
    const double c = 0.5 * static_cast<double>(n);
    for (std::size_t z = 0; z < n; ++z)
      for (std::size_t y = 0; y < n; ++y)
        for (std::size_t x = 0; x < n; ++x) {
          const double dx = x + 0.5 - ball_x, dy = y + 0.5 - c, dz = z + 0.5 - c;
          const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
          float s = static_cast<float>(std::clamp(radius + 0.5 - r, 0.0, 1.0));
          if (slab && x >= slab_x0 && x < slab_x0 + slab_voxels) s = static_cast<float>(slab_s);
          f.s[x + n * (y + n * z)] = s;
        }
    return f;
  }
  // The slab's optical depth along x for the TF linear_extinction_tf(k): the trilinear profile
  // of s across the plate integrates to slab_s * slab_voxels mm.
  double slab_transmittance(double k) const { return std::exp(-k * slab_s * static_cast<double>(slab_voxels)); }
};

}  // namespace tfwb::test
