#include "render/slicer/half_angle.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "render/optics.h"
#include "render/slicer/slice_geometry.h"

namespace tfwb {

int light_buffer_size(const FrameSettings& settings) {
  const double scale = settings.global_light.light_buffer_scale;
  if (!(scale > 0.0 && scale <= 8.0)) throw std::invalid_argument("the light buffer scale must be in (0, 8]");
  const double side = std::round(scale * std::max(settings.width, settings.height));
  return static_cast<int>(std::clamp(side, 16.0, 8192.0));
}

CameraFrame light_camera_frame(const glm::dvec3& light_direction, double point_distance_mm,
                               const glm::dvec3& box_extent_mm, int size) {
  const glm::dvec3 l = glm::normalize(light_direction);
  CameraSpec spec;
  const double deg = 180.0 / std::numbers::pi;
  spec.azimuth_deg = std::atan2(l.y, l.x) * deg;
  spec.elevation_deg = std::asin(std::clamp(l.z, -1.0, 1.0)) * deg;
  if (point_distance_mm > 0.0) {
    const double radius = 0.5 * glm::length(box_extent_mm);
    if (!(point_distance_mm > 1.005 * radius))
      throw std::invalid_argument("a point light must lie outside the volume's bounding sphere (distance > " +
                                  std::to_string(1.005 * radius) + " mm)");
    spec.projection = Projection::Perspective;
    spec.fov_deg = 2.0 * std::asin(radius / point_distance_mm) * deg;  // the sphere touches the cone
  }
  CameraFrame frame = make_camera_frame(spec, box_extent_mm, glm::dvec3(1.0), size, size);  // an orbit, not an axis view: spacing unused
  return frame;
}

HalfAngleSlicing half_angle_slicing(const FrameSettings& settings, const CameraFrame& eye,
                                    const glm::dvec3& box_extent_mm, double view_spacing_mm) {
  HalfAngleSlicing h;
  h.light_direction = light_direction(eye, settings.local_shading);
  h.point_light = settings.global_light.point_distance_mm > 0.0;
  if (h.point_light) h.light_position_mm = h.light_direction * settings.global_light.point_distance_mm;
  h.light_frame = light_camera_frame(h.light_direction, settings.global_light.point_distance_mm, box_extent_mm,
                                     light_buffer_size(settings));
  const glm::dvec3 v = -eye.forward;
  const glm::dvec3& l = h.light_direction;
  h.eye_front_to_back = glm::dot(l, v) >= 0.0;
  const glm::dvec3 sum = h.eye_front_to_back ? l + v : l - v;
  // l = -v (or l = v) exactly: the half vector is the light direction itself.
  h.axis = glm::length(sum) > 1e-12 ? glm::normalize(sum) : l;
  h.view_spacing_mm = view_spacing_mm;
  h.slice_spacing_mm = glm::dot(h.axis, l) * view_spacing_mm;
  // Every ray must cross the slices in one order: the perspective eye and the point light lie
  // outside the box's depth range along the axis.
  const double reach = box_depth_range(box_extent_mm, h.axis).y;
  if (eye.projection == Projection::Perspective && std::abs(glm::dot(eye.eye, h.axis)) <= reach * 1.001)
    throw std::invalid_argument(
        "the perspective eye is too close to the volume for half-angle slicing; use a smaller field of view");
  if (h.point_light && glm::dot(h.light_position_mm, h.axis) <= reach * 1.001)
    throw std::invalid_argument("the point light is too close to the volume for half-angle slicing; move it farther away");
  return h;
}

}  // namespace tfwb
