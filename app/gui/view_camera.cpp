#include "app/gui/view_camera.h"

#include <algorithm>
#include <cmath>

namespace tfwb::app::gui {

CameraSpec default_view_camera() {
  CameraSpec camera;
  camera.azimuth_deg = 30.0;
  camera.elevation_deg = 20.0;
  return camera;
}

void orbit(CameraSpec& camera, double dx_px, double dy_px) {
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

}  // namespace tfwb::app::gui
