#pragma once
// A frame drawn in steps (render/slicer/steps.h): each compositor (render/slicer/compositor_*.h)
// is a coroutine that, when its frame is drawn in steps (SliceFrame::in_steps), suspends after
// each slice it has drawn (`co_yield SliceDrawn{}`), so that a view can draw a slow frame a few
// slices per UI frame. Drawn at once, it never suspends. A compositor sets its GL state again
// after each suspension.
#include "render/slicer/steps.h"

namespace tfwb {

struct SliceDrawn {};
using FrameSteps = Steps<SliceDrawn>;

}  // namespace tfwb
