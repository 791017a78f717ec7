#pragma once
// The render view's camera interaction as plain functions on CameraSpec: orbit by dragging,
// zoom by the wheel, pan by a middle or shift drag, and reset; the camera is in the volume's world
// space (docs/orientation.md): the anatomical views and the labels of the view's edges.
#include <glm/glm.hpp>

#include <string>

#include "classify/volume.h"
#include "render/camera.h"

namespace tfwb::app::gui {

inline constexpr double kOrbitDegreesPerPixel = 0.4;
inline constexpr double kZoomPerWheelStep = 1.12;
inline constexpr double kMaxElevationDeg = 89.0;

CameraSpec default_view_camera();

// Dragging by (dx, dy) pixels (y down): the volume turns with the pointer. An axis view turns
// into the orbit looking the same way first (elevation clamped to +-kMaxElevationDeg).
void orbit(CameraSpec& camera, double dx_px, double dy_px);
// Wheel steps (positive: away from the user) zoom in; zoom stays in [0.05, 50].
void zoom(CameraSpec& camera, double wheel_steps);
// Dragging by (dx, dy) pixels moves the volume with the pointer in an image of `height_px`
// pixels of the box of `extent_mm` (exact for orthographic views, at the box centre for
// perspective ones).
void pan(CameraSpec& camera, double dx_px, double dy_px, const glm::dvec3& extent_mm, int width_px, int height_px);

// `camera` with the box axes of the volume's orientation (render/anatomical_view.h): the camera
// the view draws with and probes through.
CameraSpec oriented_camera(const CameraSpec& camera, const VolumeMetadata& metadata);

// Turns `camera` into the anatomical view `name` (anterior ... inferior) in the volume's space,
// keeping zoom and projection, pan reset. Returns false (camera unchanged) when the volume has no
// anatomical space or the name is not a view.
bool set_anatomical_view(CameraSpec& camera, const std::string& name, const VolumeMetadata& metadata);

// The patient directions at the view's edges for `camera` in `space` ("LPS", "RAS"): one or two
// letters of L R A P S I each (the second where the edge's direction leans over 22.5 degrees
// toward it); all empty when the space is neither.
struct EdgeLabels {
  std::string left, right, top, bottom;
};
EdgeLabels edge_labels(const CameraSpec& camera, const std::string& space);

}  // namespace tfwb::app::gui
