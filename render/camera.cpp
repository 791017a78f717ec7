#include "render/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace tfwb {

std::optional<CameraSpec> axis_view(const std::string& name) {
  if (name.size() != 2 || (name[0] != '+' && name[0] != '-') || name[1] < 'x' || name[1] > 'z') return std::nullopt;
  CameraSpec spec;
  spec.axis = AxisView{.axis = name[1] - 'x', .sign = name[0] == '+' ? 1 : -1};
  return spec;
}

namespace {

glm::dvec3 unit_axis(int axis, double sign) {
  glm::dvec3 v(0.0);
  v[axis] = sign;
  return v;
}

// Forward and up of an axis view, as camera.h's table says (up = -down), up turned by up_sign.
std::pair<glm::dvec3, glm::dvec3> axis_view_directions(const AxisView& view) {
  const glm::dvec3 forward = unit_axis(view.axis, view.sign);
  glm::dvec3 up = view.axis != 2 ? glm::dvec3(0.0, 0.0, 1.0) : glm::dvec3(0.0, -view.sign, 0.0);
  if (view.up_sign != 0) up = glm::abs(up) * static_cast<double>(view.up_sign);
  return {forward, up};
}

void check_orthonormal(const glm::dmat3& axes) {
  const glm::dmat3 p = glm::transpose(axes) * axes;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (!(std::abs(p[i][j] - (i == j ? 1.0 : 0.0)) < 1e-6)) throw std::invalid_argument("the box axes must be orthonormal");
}

// The extent along the world axes of a box of `v` along the columns of `axes`: its bounding
// box in world space.
glm::dvec3 world_bounds(const glm::dmat3& axes, const glm::dvec3& v) {
  glm::dvec3 w(0.0);
  for (int c = 0; c < 3; ++c) w += glm::abs(axes[c]) * v[c];
  return w;
}

// The world's camera carried into the box's frame: every point and direction times axes^T.
void to_box_frame(CameraFrame& f, const glm::dmat3& axes) {
  const glm::dmat3 to_box = glm::transpose(axes);
  for (glm::dvec3* v : {&f.eye, &f.target, &f.forward, &f.right, &f.up}) *v = to_box * *v;
  f.mirrored = glm::determinant(axes) < 0.0;
}

}  // namespace

CameraFrame make_camera_frame(const CameraSpec& spec, const glm::dvec3& box_extent_mm, const glm::dvec3& voxel_spacing_mm,
                              int width, int height) {
  if (!(spec.zoom > 0.0) || !std::isfinite(spec.zoom)) throw std::invalid_argument("zoom must be positive");
  if (width <= 0 || height <= 0) throw std::invalid_argument("image size must be positive");
  if (spec.projection == Projection::Perspective && !(spec.fov_deg > 0.0 && spec.fov_deg < 170.0))
    throw std::invalid_argument("perspective field of view must be in (0, 170) degrees");
  if (!(spec.eye_distance_mm >= 0.0) || !std::isfinite(spec.eye_distance_mm))
    throw std::invalid_argument("the eye distance must be zero (automatic) or positive");
  const double deg = std::numbers::pi / 180.0;
  const bool oriented = spec.box_axes != glm::dmat3(1.0);
  if (oriented) check_orthonormal(spec.box_axes);
  // Axis views fit the box's bounding box in world space; orbits its bounding sphere.
  const glm::dvec3 extent_mm = oriented && spec.axis ? world_bounds(spec.box_axes, box_extent_mm) : box_extent_mm;
  const glm::dvec3 spacing_mm = oriented && spec.axis ? world_bounds(spec.box_axes, voxel_spacing_mm) : voxel_spacing_mm;

  CameraFrame f;
  f.projection = spec.projection;
  f.width = width;
  f.height = height;
  if (spec.axis) {
    std::tie(f.forward, f.up) = axis_view_directions(*spec.axis);
  } else {
    const double a = spec.azimuth_deg * deg, e = spec.elevation_deg * deg;
    const glm::dvec3 to_eye(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
    const glm::dvec3 up_hint = std::abs(to_eye.z) > 0.999 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
    f.forward = -glm::normalize(to_eye);
    f.up = up_hint;
  }
  f.right = glm::normalize(glm::cross(f.forward, f.up));
  f.up = glm::cross(f.right, f.forward);

  const double radius = 0.5 * glm::length(extent_mm);  // bounding sphere of the box
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  double eye_distance = 0.0;
  if (spec.projection == Projection::Orthographic) {
    eye_distance = 2.0 * radius;
    if (spec.axis) {
      // The face's extent along the image axes; its size in voxels decides whether pixels sit
      // on voxel centres (then they take the voxels' shape) or the face is fitted.
      const double face_w = std::abs(glm::dot(extent_mm, f.right)), face_h = std::abs(glm::dot(extent_mm, f.up));
      const double voxels_w = face_w / std::abs(glm::dot(spacing_mm, f.right));
      const double voxels_h = face_h / std::abs(glm::dot(spacing_mm, f.up));
      const bool on_voxels = std::abs(voxels_w - width) < 1e-6 * width && std::abs(voxels_h - height) < 1e-6 * height;
      const double pixel_w = on_voxels ? face_w / width : std::max(face_w / width, face_h / height);
      const double pixel_h = on_voxels ? face_h / height : pixel_w;
      f.half_width = 0.5 * pixel_w * width / spec.zoom;
      f.half_height = 0.5 * pixel_h * height / spec.zoom;
    } else {
      f.half_width = aspect >= 1.0 ? radius * aspect / spec.zoom : radius / spec.zoom;
      f.half_height = aspect >= 1.0 ? radius / spec.zoom : radius / (aspect * spec.zoom);
    }
  } else {
    // Half extent of the smaller image side as a tangent; the larger one follows the aspect.
    const double half_angle = 0.5 * spec.fov_deg * deg;
    const double half_small = std::tan(half_angle) / spec.zoom;
    eye_distance = spec.eye_distance_mm > 0.0 ? spec.eye_distance_mm
                                              : radius / std::sin(half_angle);  // the sphere touches the cone
    f.half_width = aspect >= 1.0 ? half_small * aspect : half_small;
    f.half_height = aspect >= 1.0 ? half_small : half_small / aspect;
  }
  if (!std::isfinite(spec.pan_mm.x) || !std::isfinite(spec.pan_mm.y)) throw std::invalid_argument("pan must be finite");
  f.target = f.right * spec.pan_mm.x + f.up * spec.pan_mm.y;
  f.eye = f.target - f.forward * eye_distance;
  f.near_mm = std::max(eye_distance - 1.01 * radius, 1e-3 * radius);
  f.far_mm = eye_distance + 1.01 * radius;
  if (oriented) to_box_frame(f, spec.box_axes);
  return f;
}

glm::dmat4 CameraFrame::view() const {
  if (!mirrored) return glm::lookAt(eye, target, up);
  // lookAt would take up x forward for the eye's +x; a mirrored frame's right is the other way.
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i) {
    m[i][0] = right[i];
    m[i][1] = up[i];
    m[i][2] = -forward[i];
  }
  m[3][0] = -glm::dot(right, eye);
  m[3][1] = -glm::dot(up, eye);
  m[3][2] = glm::dot(forward, eye);
  return m;
}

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
