#pragma once
// Unlit frames front to back with early ray termination (FrameSettings::early_termination):
// the slices nearest first (or the three passes in reverse) under the "under" operator, with
// masks of the saturated pixels drawn into the depth buffer between chunks of slices.
#include "render/slicer/frame_steps.h"
#include "render/slicer/slice_frame.h"

namespace tfwb {

// Sets info.termination_checks.
FrameSteps composite_front_to_back(const SliceFrame& frame, FrameInfo& info);

}  // namespace tfwb
