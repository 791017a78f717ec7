#pragma once
// Volumes of one asymmetric object stored in different index layouts, for the tests that render
// in world space: the object's density at a point of its box (mm from the box's low corner, in
// the layout with identity axes), and that layout mirrored in x or turned 90 degrees about z.
#include <cmath>
#include <string>

#include "classify/volume.h"
#include "render/image/image.h"

namespace tfwb::test {

inline constexpr Dims kOrientedDims{20, 16, 12};
inline constexpr Vec3d kOrientedSpacing{1.0, 1.25, 1.5};

// Two blobs of different size, off-centre along every axis.
inline double oriented_object(double x, double y, double z) {
  const auto blob = [&](double cx, double cy, double cz, double r) {
    const double d2 = (x - cx) * (x - cx) + (y - cy) * (y - cy) + (z - cz) * (z - cz);
    return std::exp(-d2 / (2.0 * r * r));
  };
  return 0.9 * blob(6.0, 8.0, 7.0, 3.0) + 0.7 * blob(15.0, 14.0, 12.0, 1.6);
}

// Voxel (i, j, k) of the identity layout holds the object at its centre.
inline double identity_layout(std::size_t i, std::size_t j, std::size_t k) {
  return oriented_object((i + 0.5) * kOrientedSpacing[0], (j + 0.5) * kOrientedSpacing[1], (k + 0.5) * kOrientedSpacing[2]);
}

enum class Layout {
  Identity,   // axes identity
  MirroredX,  // voxel (i, j, k) = identity (nx - 1 - i, j, k); index x points along world -x
  TurnedZ,    // dims (ny, nx, nz): voxel (i, j, k) = identity (nx - 1 - j, i, k); x along +y, y along -x
};

inline Volume oriented_volume(Layout layout, const std::string& space, bool with_axes = true) {
  const Dims& n = kOrientedDims;
  const Vec3d& s = kOrientedSpacing;
  const bool turned = layout == Layout::TurnedZ;
  const Dims dims = turned ? Dims{n[1], n[0], n[2]} : n;
  Volume v(dims, ScalarType::F32, turned ? Vec3d{s[1], s[0], s[2]} : s);
  auto voxels = v.mutable_voxels<float>();
  for (std::size_t k = 0; k < dims[2]; ++k)
    for (std::size_t j = 0; j < dims[1]; ++j)
      for (std::size_t i = 0; i < dims[0]; ++i) {
        const double value = layout == Layout::Identity    ? identity_layout(i, j, k)
                             : layout == Layout::MirroredX ? identity_layout(n[0] - 1 - i, j, k)
                                                           : identity_layout(n[0] - 1 - j, i, k);
        voxels[v.index(i, j, k)] = static_cast<float>(value);
      }
  v.mutable_metadata().space = space;
  if (with_axes && layout == Layout::MirroredX) v.mutable_metadata().axes = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  if (with_axes && turned) v.mutable_metadata().axes = {{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}};
  return v;
}

// Where the image's light sits over a black background: its mean pixel weighted by R + G + B
// (x right, y down; PFM files hold no alpha).
struct Centroid {
  double x = 0.0, y = 0.0;
};
inline Centroid light_centroid(const RgbaImage& image) {
  double sum = 0.0, sx = 0.0, sy = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgbaf p = image.at(x, y);
      const double a = p[0] + p[1] + p[2];
      sum += a;
      sx += a * (x + 0.5);
      sy += a * (y + 0.5);
    }
  return sum > 0.0 ? Centroid{sx / sum, sy / sum} : Centroid{};
}

}  // namespace tfwb::test
