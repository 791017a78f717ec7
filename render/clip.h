#pragma once
// The part of a ray inside the clip region (render/frame_settings.h ClipSettings): the crop box's
// slab interval intersected with the plane's half-space, one interval because both are convex.
// The reference integrator cuts its rays with it; the slice shaders' clip_interval
// (render/slicer/shaders/slice/sampling.glsl) is the same computation in GLSL.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "render/frame_settings.h"

namespace tfwb {

// The crop box of voxels [begin, end) along each axis (voxel i's cell is [i, i + 1) spacings from
// the box's corner at -extent / 2); `begin < end <= dims` is the caller's to check.
inline void set_crop_voxels(ClipSettings& clip, const std::array<std::size_t, 3>& begin, const std::array<std::size_t, 3>& end,
                            const std::array<std::size_t, 3>& dims, const glm::dvec3& spacing_mm) {
  for (int a = 0; a < 3; ++a) {
    const double half = 0.5 * double(dims[a]) * spacing_mm[a];
    clip.crop_lo[a] = double(begin[a]) * spacing_mm[a] - half;
    clip.crop_hi[a] = double(end[a]) * spacing_mm[a] - half;
  }
  clip.crop = true;
}

// The plane dot(n, p) <= d with n scaled to unit length (d with it); n must not be 0.
inline void set_clip_plane(ClipSettings& clip, const glm::dvec3& n, double d) {
  const double length = glm::length(n);
  clip.plane = true;
  clip.plane_normal = n / length;
  clip.plane_offset = d / length;
}

// [t_in, t_out] of origin + t dir inside the region; t_in >= t_out when the ray misses it.
inline glm::dvec2 clip_interval(const ClipSettings& clip, const glm::dvec3& origin, const glm::dvec3& dir) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  glm::dvec2 keep(-kInf, kInf);
  if (clip.crop) {
    for (int a = 0; a < 3; ++a) {
      if (dir[a] == 0.0) {
        if (origin[a] < clip.crop_lo[a] || origin[a] > clip.crop_hi[a]) return {1.0, 0.0};
        continue;
      }
      double lo = (clip.crop_lo[a] - origin[a]) / dir[a], hi = (clip.crop_hi[a] - origin[a]) / dir[a];
      if (lo > hi) std::swap(lo, hi);
      keep.x = std::max(keep.x, lo);
      keep.y = std::min(keep.y, hi);
    }
  }
  if (clip.plane) {
    const double along = glm::dot(clip.plane_normal, dir), at = clip.plane_offset - glm::dot(clip.plane_normal, origin);
    if (along > 0.0) keep.y = std::min(keep.y, at / along);
    else if (along < 0.0) keep.x = std::max(keep.x, at / along);
    else if (at < 0.0) return {1.0, 0.0};
  }
  return keep;
}

}  // namespace tfwb
