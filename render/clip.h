#pragma once
// The part of a ray inside the clip region (render/frame_settings.h ClipSettings): the crop box's
// slab interval intersected with the plane's half-space, one interval because both are convex.
// The reference integrator cuts its rays with it; the slice shaders' clip_interval
// (render/slicer/shaders/slice/sampling.glsl) is the same computation in GLSL.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/glm.hpp>

#include "render/frame_settings.h"

namespace tfwb {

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
