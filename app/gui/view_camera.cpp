#include "app/gui/view_camera.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "render/anatomical_view.h"

namespace tfwb::app::gui {

CameraSpec default_view_camera() {
  CameraSpec camera;
  camera.azimuth_deg = 30.0;
  camera.elevation_deg = 20.0;
  return camera;
}

void orbit(CameraSpec& camera, double dx_px, double dy_px) {
  if (camera.axis) {
    const CameraFrame f = make_camera_frame(CameraSpec{.axis = camera.axis}, glm::dvec3(1.0), glm::dvec3(1.0), 1, 1);
    const double deg = 180.0 / std::numbers::pi;
    camera.azimuth_deg = std::atan2(-f.forward.y, -f.forward.x) * deg;
    camera.elevation_deg = std::clamp(std::asin(std::clamp(-f.forward.z, -1.0, 1.0)) * deg, -kMaxElevationDeg, kMaxElevationDeg);
    camera.axis.reset();
  }
  camera.azimuth_deg = std::remainder(camera.azimuth_deg - dx_px * kOrbitDegreesPerPixel, 360.0);
  camera.elevation_deg = std::clamp(camera.elevation_deg + dy_px * kOrbitDegreesPerPixel, -kMaxElevationDeg, kMaxElevationDeg);
}

void zoom(CameraSpec& camera, double wheel_steps) {
  camera.zoom = std::clamp(camera.zoom * std::pow(kZoomPerWheelStep, wheel_steps), 0.05, 50.0);
}

void pan(CameraSpec& camera, double dx_px, double dy_px, const glm::dvec3& extent_mm, int width_px, int height_px) {
  // The workbench's camera orbits (no axis view), so the voxel spacing does not enter the frame.
  const CameraFrame frame = make_camera_frame(camera, extent_mm, glm::dvec3(1.0), std::max(width_px, 1), std::max(height_px, 1));
  // Size of a pixel at the box centre: the image plane's half height over half the pixels.
  double mm_per_px = 2.0 * frame.half_height / frame.height;
  if (frame.projection == Projection::Perspective) mm_per_px *= glm::length(frame.eye - frame.target);
  camera.pan_mm.x -= dx_px * mm_per_px;  // the camera goes left when the volume follows the pointer right
  camera.pan_mm.y += dy_px * mm_per_px;  // y down on screen, up in the image
}

CameraSpec oriented_camera(const CameraSpec& camera, const VolumeMetadata& metadata) {
  CameraSpec c = camera;
  c.box_axes = box_orientation(metadata).axes;
  return c;
}

bool set_anatomical_view(CameraSpec& camera, const std::string& name, const VolumeMetadata& metadata) {
  const std::optional<CameraSpec> view = anatomical_view(name, metadata.space);
  if (!view) return false;
  camera.axis = view->axis;
  camera.pan_mm = glm::dvec2(0.0);
  return true;
}

namespace {

// The letters of world direction d in `space`: the largest component's, then the next one's
// where it is over tan(22.5 degrees) of the largest.
std::string direction_letters(const glm::dvec3& d, bool lps) {
  const char* positive = lps ? "LPS" : "RAS";
  const char* negative = lps ? "RAI" : "LPI";
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::abs(d[a]) > std::abs(d[b]); });
  const auto letter = [&](int axis) { return d[axis] >= 0.0 ? positive[axis] : negative[axis]; };
  std::string s(1, letter(order[0]));
  if (std::abs(d[order[1]]) > 0.41421356 * std::abs(d[order[0]])) s += letter(order[1]);
  return s;
}

}  // namespace

EdgeLabels edge_labels(const CameraSpec& camera, const std::string& space) {
  if (space != "LPS" && space != "RAS") return {};
  CameraSpec world = camera;
  world.box_axes = glm::dmat3(1.0);  // the image's directions in world space
  const CameraFrame f = make_camera_frame(world, glm::dvec3(1.0), glm::dvec3(1.0), 2, 2);
  const bool lps = space == "LPS";
  return {direction_letters(-f.right, lps), direction_letters(f.right, lps), direction_letters(f.up, lps),
          direction_letters(-f.up, lps)};
}

}  // namespace tfwb::app::gui
