#pragma once
// Small volumes built in the test itself for the probe and dual-domain tests: concentric
// material shells with blurred boundaries (CT-like: air, soft tissue, bone), and the
// gradient-magnitude field computed here by central differences.
#include <cmath>
#include <cstddef>
#include <vector>

#include "classify/volume.h"

namespace tfwb::test {

// Shells around the volume's centre: `inner` value inside radius r_inner, `middle` out to
// r_outer, `outer` beyond; each boundary blurred by a Gaussian of sigma_mm (a step convolved
// with it is an erfc ramp). Radii in mm.
struct Shells {
  std::size_t n = 48;
  double spacing_mm = 1.0;
  double r_inner = 8.0, r_outer = 16.0;
  double inner = 1000.0, middle = 400.0, outer = 0.0;
  double sigma_mm = 1.2;
};

inline double blurred_step(double r, double radius, double sigma) {  // 1 inside, 0 outside
  return 0.5 * std::erfc((r - radius) / (std::sqrt(2.0) * sigma));
}

inline double shells_value(const Shells& p, double r) {
  return p.outer + (p.middle - p.outer) * blurred_step(r, p.r_outer, p.sigma_mm) +
         (p.inner - p.middle) * blurred_step(r, p.r_inner, p.sigma_mm);
}

inline Vec3d shells_centre(const Shells& p) {
  const double c = 0.5 * static_cast<double>(p.n - 1) * p.spacing_mm;
  return {c, c, c};
}

inline Volume make_shells(const Shells& p) {
  Volume v({p.n, p.n, p.n}, ScalarType::F32, {p.spacing_mm, p.spacing_mm, p.spacing_mm});
  auto vox = v.mutable_voxels<float>();
  const Vec3d c = shells_centre(p);
  for (std::size_t z = 0; z < p.n; ++z)
    for (std::size_t y = 0; y < p.n; ++y)
      for (std::size_t x = 0; x < p.n; ++x) {
        const double dx = x * p.spacing_mm - c[0], dy = y * p.spacing_mm - c[1], dz = z * p.spacing_mm - c[2];
        vox[v.index(x, y, z)] = static_cast<float>(shells_value(p, std::sqrt(dx * dx + dy * dy + dz * dz)));
      }
  return v;
}

// |grad f| per voxel in data units per mm: central differences, one-sided at the borders.
inline std::vector<float> gradient_magnitudes(const Volume& v) {
  const Dims& d = v.dims();
  std::vector<float> out(v.voxel_count());
  for (std::size_t z = 0; z < d[2]; ++z)
    for (std::size_t y = 0; y < d[1]; ++y)
      for (std::size_t x = 0; x < d[0]; ++x) {
        const std::size_t i[3] = {x, y, z};
        double g2 = 0.0;
        for (int a = 0; a < 3; ++a) {
          std::size_t lo[3] = {x, y, z}, hi[3] = {x, y, z};
          if (i[a] > 0) --lo[a];
          if (i[a] + 1 < d[a]) ++hi[a];
          if (lo[a] == hi[a]) continue;
          const double diff = v.value(hi[0], hi[1], hi[2]) - v.value(lo[0], lo[1], lo[2]);
          const double g = diff / (static_cast<double>(hi[a] - lo[a]) * v.spacing_mm()[a]);
          g2 += g * g;
        }
        out[v.index(x, y, z)] = static_cast<float>(std::sqrt(g2));
      }
  return out;
}

inline float max_of(const std::vector<float>& v) {
  float m = 0.f;
  for (float x : v) m = std::max(m, x);
  return m;
}

}  // namespace tfwb::test
