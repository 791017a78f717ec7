#pragma once
// View-aligned slice proxy geometry (seed ch. 5.4, 6.8): planes perpendicular to the viewing
// axis at d_min + (k + 1/2) spacing, computed each frame, drawn back to front.
//
// Slice k stands for its depth cell [d_k - spacing/2, d_k + spacing/2] of the box (the back-most
// cell reaches down to d_min, the front-most up to d_max), so the cells partition the box. The
// polygon drawn for slice k is not only the plane's cut through the box but covers every ray
// that passes through the box within that cell (plus a margin against rasterization rounding):
// the fragment shader clips each fragment's slab to its ray's box interval and its cell, so
// every ray's slabs tile its box interval exactly, at the silhouette too.
#include <glm/glm.hpp>

#include <vector>

#include "render/camera.h"

namespace tfwb {

struct SliceStack {
  glm::dvec3 axis{0.0, 0.0, 1.0};  // unit, pointing toward the viewer; depth d = dot(p, axis)
  double spacing_mm = 1.0;
  std::vector<double> depths;                       // back to front (increasing d)
  std::vector<std::vector<glm::dvec3>> polygons;    // per depth: convex, vertices in order around it
  // covering_slices_along under perspective with the eye's near plane inside the box: the last
  // polygon is the view frustum's section, not a cover of the box's part.
  bool last_is_frustum_section = false;
};

// The box [-extent/2, extent/2] cut by the plane dot(p, axis) = depth: 3 to 6 vertices in order
// around the polygon, or none when the plane misses the box.
std::vector<glm::dvec3> box_plane_polygon(const glm::dvec3& extent_mm, const glm::dvec3& axis, double depth);

// The box's depth range along `axis`: {d_min, d_max}.
glm::dvec2 box_depth_range(const glm::dvec3& extent_mm, const glm::dvec3& axis);

// All slices at d_min + (k + 1/2) spacing inside the box's depth range, or, for a box no deeper
// than half a spacing along the axis (none of those inside it), one slice at the middle of its depth range. Throws
// std::invalid_argument for a spacing that is not positive or would give over 100000 slices.
SliceStack view_aligned_slices(const glm::dvec3& extent_mm, const glm::dvec3& axis, double spacing_mm);

// An axis-aligned box in world space (mm).
struct Box {
  glm::dvec3 lo{0.0};
  glm::dvec3 hi{0.0};
};

// The polygon in the plane dot(p, axis) = depth that covers, as seen from `frame`, the part of
// `box` with depth in [cell_lo, cell_hi], grown by margin_mm in its plane (projected along the
// rays, as slab_cover_polygon). Empty when that part is empty.
std::vector<glm::dvec3> box_cell_cover_polygon(const Box& box, const CameraFrame& frame, const glm::dvec3& axis,
                                               double depth, double cell_lo, double cell_hi, double margin_mm);

// The polygon for slice k of `stack` that covers, as seen from `frame`, the part of the box in
// slice k's depth cell, grown by margin_mm in its plane. Empty when that part is empty. The
// stack's axis may be any direction the frame's rays cross (half-angle slicing): the box's part
// is projected along the rays onto plane k. Under perspective the eye must lie outside the
// box's depth range along the axis.
std::vector<glm::dvec3> slab_cover_polygon(const glm::dvec3& extent_mm, const CameraFrame& frame,
                                           const SliceStack& stack, std::size_t k, double margin_mm);

// view_aligned_slices with every polygon replaced by its slab_cover_polygon.
SliceStack covering_slices(const glm::dvec3& extent_mm, const CameraFrame& frame, double spacing_mm, double margin_mm);

// covering_slices for slices perpendicular to an arbitrary unit `axis` (half-angle slicing): the
// polygons cover the cells as `frame` sees them.
SliceStack covering_slices_along(const glm::dvec3& extent_mm, const CameraFrame& frame, const glm::dvec3& axis,
                                 double spacing_mm, double margin_mm);

// Appends the fans of the convex `polygon` (x y z per vertex) without its zero-area triangles
// (nearly collinear vertices): Mesa's llvmpipe (22.3) drops a whole small draw whose triangle
// list holds a collinear one.
void append_polygon_fan(const std::vector<glm::dvec3>& polygon, std::vector<float>& xyz);

// The stack as a triangle list (fans of each polygon, back to front), x y z per vertex.
std::vector<float> slice_triangles(const SliceStack& stack);

// Slice k's polygons in [k] (skipping's box polygons, or the slice's own polygon alone).
using SlicePolygons = std::vector<std::vector<std::vector<glm::dvec3>>>;
SlicePolygons per_slice_polygons(const SliceStack& stack);

// The stack as one triangle list with the vertex range of each slice, so that a multi-pass
// renderer can draw slice k alone: slice k's vertices are [first[k], first[k] + count[k]).
struct SliceTriangles {
  std::vector<float> xyz;  // x y z per vertex
  std::vector<int> first;  // per slice, in the stack's order
  std::vector<int> count;
};
SliceTriangles slice_triangle_ranges(const SliceStack& stack);
SliceTriangles slice_triangle_ranges(const SlicePolygons& slices);

// Empty-space skipping: the slices of `stack` (covering_slices_along's, for the box of
// `extent_mm`) drawn only where `boxes` are: slice k as the cover polygons of each box's part in
// k's depth cell. Polygons of one slice may overlap; the renderer draws each pixel at most once
// per slice (a depth value per slice). A ray's slab in cell k is drawn wherever the ray meets a
// box inside that cell.
SliceTriangles box_slice_triangles(const glm::dvec3& extent_mm, const CameraFrame& frame, const SliceStack& stack,
                                   const std::vector<Box>& boxes, double margin_mm);
// The same polygons per slice, before they become triangles.
SlicePolygons box_slice_polygons(const glm::dvec3& extent_mm, const CameraFrame& frame, const SliceStack& stack,
                                 const std::vector<Box>& boxes, double margin_mm);

}  // namespace tfwb
