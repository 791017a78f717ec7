#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tfwb {

std::optional<CameraSpec> axis_view(const std::string& name) {
  CameraSpec spec;
  spec.azimuth_deg = 0.0;
  spec.elevation_deg = 0.0;
  if (name == "+x") return spec;
  if (name == "-x") spec.azimuth_deg = 180.0;
  else if (name == "+y") spec.azimuth_deg = 90.0;
  else if (name == "-y") spec.azimuth_deg = -90.0;
  else if (name == "+z") spec.elevation_deg = 90.0;
  else if (name == "-z") spec.elevation_deg = -90.0;
  else return std::nullopt;
  return spec;
}

CameraFrame make_camera_frame(const CameraSpec& spec, const glm::dvec3& box_extent_mm, int width, int height) {
  if (!(spec.zoom > 0.0) || !std::isfinite(spec.zoom)) throw std::invalid_argument("zoom must be positive");
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  if (spec.projection == Projection::Perspective && !(spec.fov_deg > 0.0 && spec.fov_deg < 170.0))
    throw std::invalid_argument("perspective field of view must be in (0, 170) degrees");
  const double deg = std::numbers::pi / 180.0;
  const double a = spec.azimuth_deg * deg, e = spec.elevation_deg * deg;
  const glm::dvec3 to_eye(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  const glm::dvec3 up_hint = std::abs(to_eye.z) > 0.999 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);

  CameraFrame f;
  f.projection = spec.projection;
  f.width = width;
  f.height = height;
  f.forward = -glm::normalize(to_eye);
  f.right = glm::normalize(glm::cross(f.forward, up_hint));
  f.up = glm::cross(f.right, f.forward);

  const double radius = 0.5 * glm::length(box_extent_mm);  // bounding sphere of the box
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  // Half extent of the smaller image side; the larger one follows the aspect ratio.
  double half_small = 0.0, eye_distance = 0.0;
  if (spec.projection == Projection::Orthographic) {
    half_small = radius / spec.zoom;
    eye_distance = 2.0 * radius;
  } else {
    const double half_angle = 0.5 * spec.fov_deg * deg;
    half_small = std::tan(half_angle) / spec.zoom;
    eye_distance = radius / std::sin(half_angle);  // the sphere touches the cone at zoom 1
  }
  f.half_width = aspect >= 1.0 ? half_small * aspect : half_small;
  f.half_height = aspect >= 1.0 ? half_small : half_small / aspect;
  if (!std::isfinite(spec.pan_mm.x) || !std::isfinite(spec.pan_mm.y)) throw std::invalid_argument("pan must be finite");
  f.target = f.right * spec.pan_mm.x + f.up * spec.pan_mm.y;
  f.eye = f.target - f.forward * eye_distance;
  f.near_mm = std::max(eye_distance - 1.01 * radius, 1e-3 * radius);
  f.far_mm = eye_distance + 1.01 * radius;
  return f;
}

glm::dmat4 CameraFrame::view() const { return glm::lookAt(eye, target, up); }

glm::dmat4 CameraFrame::projection_matrix() const {
  if (projection == Projection::Orthographic)
    return glm::ortho(-half_width, half_width, -half_height, half_height, near_mm, far_mm);
  return glm::frustum(-near_mm * half_width, near_mm * half_width, -near_mm * half_height, near_mm * half_height,
                      near_mm, far_mm);
}

Ray CameraFrame::ray(double x, double y) const {
  const double nx = 2.0 * x / width - 1.0;   // -1 at the left edge
  const double ny = 1.0 - 2.0 * y / height;  // +1 at the top edge
  if (projection == Projection::Orthographic)
    return {eye + right * (nx * half_width) + up * (ny * half_height), forward};
  return {eye, glm::normalize(forward + right * (nx * half_width) + up * (ny * half_height))};
}

}  // namespace tfwb
