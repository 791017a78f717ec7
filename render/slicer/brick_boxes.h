#pragma once
// Visible bricks (classify/analysis/brick_occupancy.h) as a few world-space boxes for the slicer:
// neighbouring visible bricks merge greedily into larger boxes (runs along x, grown along y,
// then z), so a frame cuts fewer boxes per slice.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "classify/analysis/brick_occupancy.h"
#include "render/slicer/slice_geometry.h"

namespace tfwb {

// Boxes, disjoint, whose union is exactly the visible bricks' regions (a brick of voxels
// [first, end) covers [first, end) * spacing; the volume's box is centred at the origin).
std::vector<Box> visible_boxes(const BrickRanges& bricks, const std::vector<std::uint8_t>& visible,
                               const glm::dvec3& spacing_mm);

// The parts of `boxes` inside the crop box [lo, hi] (empty ones dropped): what a cropped frame
// slices (FrameSettings::clip; the shaders leave the rest out anyway).
std::vector<Box> cropped_boxes(const std::vector<Box>& boxes, const glm::dvec3& lo, const glm::dvec3& hi);

}  // namespace tfwb
