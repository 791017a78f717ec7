#pragma once
// View-aligned slice proxy geometry (seed ch. 5.4, 6.8): planes perpendicular to the viewing
// axis, intersected with the volume's box each frame, drawn back to front. Each slice stands for
// the slab of thickness `spacing_mm` centred on it, so the slices of a stack cover the box's depth
// range [d_min, d_min + n spacing] with planes at d_min + (k + 1/2) spacing.
#include <glm/glm.hpp>

#include <vector>

namespace tfwb {

struct SliceStack {
  glm::dvec3 axis{0.0, 0.0, 1.0};  // unit, pointing toward the viewer; depth d = dot(p, axis)
  double spacing_mm = 1.0;
  std::vector<double> depths;                       // back to front (increasing d)
  std::vector<std::vector<glm::dvec3>> polygons;    // per depth: convex, vertices in order around it
};

// The box [-extent/2, extent/2] cut by the plane dot(p, axis) = depth: 3 to 6 vertices in order
// around the polygon, or none when the plane misses the box.
std::vector<glm::dvec3> box_plane_polygon(const glm::dvec3& extent_mm, const glm::dvec3& axis, double depth);

// The box's depth range along `axis`: {d_min, d_max}.
glm::dvec2 box_depth_range(const glm::dvec3& extent_mm, const glm::dvec3& axis);

// All slices at d_min + (k + 1/2) spacing inside the box's depth range. Throws
// std::invalid_argument for a spacing that is not positive or would give over 100000 slices.
SliceStack view_aligned_slices(const glm::dvec3& extent_mm, const glm::dvec3& axis, double spacing_mm);

// The stack as a triangle list (fans of each polygon, back to front), x y z per vertex.
std::vector<float> slice_triangles(const SliceStack& stack);

}  // namespace tfwb
