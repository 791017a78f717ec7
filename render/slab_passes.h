#pragma once
// Orthographic, unlit frames with empty-space skipping in three passes, so that most slabs skip
// the shader's clipping to the box (and preint's rescaling of table entries to another slab
// length).
//
// With parallel rays along the slice axis, pixel x's ray is inside the box at depth d exactly
// when x lies in the box's cross-section P(d) (every plane seen straight on). Slice k's slab is
// then the whole cell [d_k - h, d_k + h] (h = half the spacing) exactly on the interior
// I_k = P(d_k - h) n P(d_k + h) (convex: the box is); the rest of slice k, its ring, holds rays
// that enter or leave the box inside the cell. The extreme cells, which reach to the box's
// faces, are all ring. A ray's exit slab is its back-most and its entry slab its front-most, so
//   1. the ring, drawing only exit slabs,
//   2. the interior, back to front,
//   3. the ring, drawing only entry slabs (not those that are also the exit),
// composites every ray's slabs back to front as the slices do. All three passes keep the
// per-slice depth test of skipping (slice.vert.glsl's SLICE_DEPTH_ORDER): a pixel takes each
// slice once, whichever pass reaches it first.
//
// Rounding: the interior's and the ring's triangles overlap by a fraction of a pixel across
// I_k's edge, so that no pixel falls between them, and the interior's shader discards a slab
// whose front or back end lies outside the box, which the ring then draws. Where two passes
// draw the same slab, the depth test keeps the first.
#include <glm/glm.hpp>

#include <vector>

#include "render/slice_geometry.h"

namespace tfwb {

struct SlabPassTriangles {
  std::vector<float> ring;      // triangles, x y z per vertex, back to front
  std::vector<float> interior;  // the same
};

// Splits slice k's polygons of `slices` into their parts inside I_k (interior) and outside it
// (ring; convex pieces), both reaching overlap_mm across I_k's edges. `stack` must be covering_slices_along's
// for the box of extent_mm with orthographic rays along its axis.
SlabPassTriangles split_slab_passes(const glm::dvec3& extent_mm, const SliceStack& stack, const SlicePolygons& slices,
                                    double overlap_mm);

// Slice k's interior I_k in slice k's plane: empty for the extreme cells and wherever the cell
// leaves the box.
std::vector<glm::dvec3> slab_interior(const glm::dvec3& extent_mm, const SliceStack& stack, std::size_t k);

// The convex polygon's part where dot(normal, p) <= offset (Sutherland-Hodgman, one plane).
std::vector<glm::dvec3> clip_polygon(const std::vector<glm::dvec3>& polygon, const glm::dvec3& normal, double offset);

}  // namespace tfwb
