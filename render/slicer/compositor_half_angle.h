#pragma once
// Lit frames by half-angle slicing (seed 16.4): per slice from the light's side, the eye pass
// lit by the light buffer, then the light pass attenuating it for the next slice (shadows: one
// buffer, additive optical depth; translucency: two, ping-pong, the indirect light blurred).
#include "render/slicer/light_resources.h"
#include "render/slicer/frame_steps.h"
#include "render/slicer/slice_frame.h"

namespace tfwb {

// Draws the frame; `lights` holds the plan's light buffers and keeps the light map. Afterwards
// lights.last_buffer is the one holding the final light.
FrameSteps composite_half_angle(const SliceFrame& frame, LightResources& lights);

}  // namespace tfwb
