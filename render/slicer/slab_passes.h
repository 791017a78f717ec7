#pragma once
// Orthographic, unlit frames with empty-space skipping in three passes, so that most slabs skip
// the shader's clipping to the box (and preint's rescaling of table entries to another slab
// length).
//
// With parallel rays along the slice axis, pixel x's ray is inside the box at depth d exactly
// when x lies in the box's cross-section P(d) (every plane seen straight on). Slice k's slab is
// then the whole cell [d_k - h, d_k + h] (h = half the spacing) exactly on the interior
// I_k = P(d_k - h) n P(d_k + h) (convex: the box is); the rest of slice k, its ring, holds rays
// that enter or leave the box inside the cell. Rays run toward falling depth, so a ray leaves the
// box inside cell k exactly where x is outside P(d_k - h) (the exit ring), and enters it there
// where x is inside P(d_k - h) but outside P(d_k + h) (the entry ring); the extreme cells, which
// reach to the box's faces, are all ring (the back-most all exit). A ray's exit slab is its
// back-most and its entry slab its front-most, so
//   1. the exit ring, drawing only exit slabs,
//   2. the interior, back to front,
//   3. the entry ring, drawing only entry slabs (not those that are also the exit),
// composites every ray's slabs back to front as the slices do. Each ring piece is drawn in one
// pass only: the rasterizer shades a fragment that the shader then discards at nearly the full
// cost. All three passes keep the per-slice depth test of skipping (slice.vert.glsl's
// SLICE_DEPTH_ORDER): a pixel takes each slice once, whichever pass reaches it first.
//
// With every brick visible the rings may come from the box's faces instead (box_face_triangles
// below): the same slabs, each pixel's entry and exit once.
//
// Rounding: neighbouring pieces overlap by a fraction of a pixel across the edges between them,
// so that no pixel falls between them, and each pass's shader discards a slab that is not its
// own (the interior's one whose front or back end lies outside the box, the exit ring's one that
// is not the ray's last, the entry ring's one that is not the first or is also the last), which
// the pass it belongs to then draws. Where two passes draw the same slab, the depth test keeps
// the first.
#include <glm/glm.hpp>

#include <vector>

#include "render/slicer/slice_geometry.h"

namespace tfwb {

struct SlabPassTriangles {
  std::vector<float> exit_ring;   // triangles, x y z per vertex, back to front
  std::vector<float> interior;    // the same
  std::vector<float> entry_ring;  // the same
  // Slice k's interior triangles are vertices [interior_first[k], interior_first[k + 1]) of
  // `interior` (one entry per slice and one more).
  std::vector<int> interior_first;
};

// Splits slice k's polygons of `slices` into convex pieces: outside P(d_k - h) (the exit ring),
// inside it but outside P(d_k + h) (the entry ring), and inside both, I_k (the interior); each
// piece reaches overlap_mm across the edges it was cut along. `stack` must be
// covering_slices_along's for the box of extent_mm with orthographic rays along its axis.
SlabPassTriangles split_slab_passes(const glm::dvec3& extent_mm, const SliceStack& stack, const SlicePolygons& slices,
                                    double overlap_mm);

// The rings from the box's faces instead, for frames that draw the whole box (every brick
// visible): a ray enters the box on a face that faces the eye and leaves it on one that faces
// away, once each, so the faces toward the eye (`toward_eye`; else those away from it) cover
// every ray's entry (exit) exactly once, in as many fragments as the box's silhouette has pixels
// and with no edges but the faces' own. The slices' rings cover the same pixels once per cell
// boundary they cross, in thin pieces whose many edges llvmpipe shades as whole SIMD groups:
// on Marschner-Lobb 0.42 M ring fragments shaded for 0.27 M drawn. Triangles of the faces whose
// outward normal points against (toward_eye) or along `forward`, x y z per vertex.
std::vector<float> box_face_triangles(const glm::dvec3& extent_mm, const glm::dvec3& forward, bool toward_eye);

// The box's cross-section P(d_k + offset) seen along the axis in slice k's plane (empty where
// the plane misses the box).
std::vector<glm::dvec3> cell_cross_section(const glm::dvec3& extent_mm, const SliceStack& stack, std::size_t k,
                                           double offset_mm);

// Slice k's interior I_k in slice k's plane: empty for the extreme cells and wherever the cell
// leaves the box.
std::vector<glm::dvec3> slab_interior(const glm::dvec3& extent_mm, const SliceStack& stack, std::size_t k);

// The convex polygon's part where dot(normal, p) <= offset (Sutherland-Hodgman, one plane).
std::vector<glm::dvec3> clip_polygon(const std::vector<glm::dvec3>& polygon, const glm::dvec3& normal, double offset);

}  // namespace tfwb
