#pragma once
// Half-angle slicing (seed ch. 16.4, Kniss et al.): the slice axis half-way between the light
// and the view, so that each slice can be drawn for the eye and then for the light. Shared by
// the slice renderer and the CPU reference (the light's view places the light map).
//
// With l the unit vector toward the light and v the one toward the eye (the viewing axis):
//   dot(l, v) >= 0: axis h = normalize(l + v), slices front to back for the eye;
//   dot(l, v) <  0: axis h = normalize(l - v), slices back to front for the eye;
// always front to back for the light (from the largest depth dot(p, h) down). theta is the angle
// between l and v (or -v), cos(theta / 2) = dot(h, l), and the slice spacing is
// ds = cos(theta / 2) dv for the requested spacing dv along the view, so that both the eye's and
// the light's rays cross slabs of length dv.
#include <glm/glm.hpp>

#include "render/camera.h"
#include "render/frame_settings.h"

namespace tfwb {

struct HalfAngleSlicing {
  glm::dvec3 light_direction{0.0, 0.0, 1.0};  // unit, world space, toward the light (from the box centre)
  bool point_light = false;
  glm::dvec3 light_position_mm{0.0};          // point light: where it is
  glm::dvec3 axis{0.0, 0.0, 1.0};             // h; the light lies toward larger depth
  bool eye_front_to_back = true;
  double view_spacing_mm = 1.0;               // dv
  double slice_spacing_mm = 1.0;              // ds = cos(theta / 2) dv
  CameraFrame light_frame;                    // the light's view of the box's bounding sphere
};

// The light buffer's side in texels: light_buffer_scale * max(width, height), in [16, 8192].
// Throws std::invalid_argument for a scale outside (0, 8].
int light_buffer_size(const FrameSettings& settings);

// The light's view: orthographic along the light direction for a directional light, perspective
// from the light for a point light, framing the box's bounding sphere in a size x size image
// (the light map covers it). Throws std::invalid_argument for a point light inside (or within
// 0.5% of) the bounding sphere.
CameraFrame light_camera_frame(const glm::dvec3& light_direction, double point_distance_mm,
                               const glm::dvec3& box_extent_mm, int size);

// The slicing for `settings` seen through `eye`, for a box of `box_extent_mm` and the view
// spacing dv. Throws std::invalid_argument where half-angle slicing cannot serve the geometry: a
// perspective eye or a point light inside the box's depth range along the slice axis.
HalfAngleSlicing half_angle_slicing(const FrameSettings& settings, const CameraFrame& eye,
                                    const glm::dvec3& box_extent_mm, double view_spacing_mm);

}  // namespace tfwb
