#pragma once
// The render view's camera interaction as plain functions on CameraSpec: orbit by dragging,
// zoom by the wheel, pan by a middle or shift drag, and reset.
#include <glm/glm.hpp>

#include "render/camera.h"

namespace tfwb::app::gui {

inline constexpr double kOrbitDegreesPerPixel = 0.4;
inline constexpr double kZoomPerWheelStep = 1.12;
inline constexpr double kMaxElevationDeg = 89.0;

CameraSpec default_view_camera();

// Dragging by (dx, dy) pixels (y down): the volume turns with the pointer.
void orbit(CameraSpec& camera, double dx_px, double dy_px);
// Wheel steps (positive: away from the user) zoom in; zoom stays in [0.05, 50].
void zoom(CameraSpec& camera, double wheel_steps);
// Dragging by (dx, dy) pixels moves the volume with the pointer in an image of `height_px`
// pixels of the box of `extent_mm` (exact for orthographic views, at the box centre for
// perspective ones).
void pan(CameraSpec& camera, double dx_px, double dy_px, const glm::dvec3& extent_mm, int width_px, int height_px);

}  // namespace tfwb::app::gui
