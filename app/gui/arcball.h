#pragma once
// A small arcball (Shoemake) for the light direction: dragging on a disc rotates the direction by
// the rotation that takes the point under the pointer at the press to the point under it now, both
// on the unit sphere over the disc (outside the disc: its rim).
#include <glm/glm.hpp>

#include <array>

namespace tfwb::app::gui {

// The sphere point over disc position (u, v) in [-1, 1]^2 (v up): z = sqrt(1 - u^2 - v^2) inside the
// disc, the rim point in that direction outside.
glm::dvec3 arcball_point(double u, double v);
// `direction` rotated by the rotation that takes `from` to `to` (both unit); unit length.
glm::dvec3 arcball_rotate(const glm::dvec3& direction, const glm::dvec3& from, const glm::dvec3& to);

// The ImGui item: a disc of `radius_px` showing the direction (eye space: x right, y up, z toward
// the viewer; filled when it points toward the viewer). True while it changes `direction`.
bool light_arcball(const char* id, std::array<double, 3>& direction, float radius_px);

}  // namespace tfwb::app::gui
