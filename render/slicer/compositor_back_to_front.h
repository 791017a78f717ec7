#pragma once
// Unlit frames back to front: whole slices, skipping's polygons, or those cut for the three
// passes (render/slicer/slab_passes.h), composited "over" (premultiplied, seed eq. 2.11), MIP
// with max.
#include "render/slicer/frame_steps.h"
#include "render/slicer/slice_frame.h"

namespace tfwb {

FrameSteps composite_back_to_front(const SliceFrame& frame);

}  // namespace tfwb
