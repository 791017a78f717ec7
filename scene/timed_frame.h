#pragma once
// A frame drawn from a DocumentScene and timed as tfwb's reports time frames: the first draw
// compiles the shader variant and is not timed, then the median of `frames` draws, each followed
// by glFinish (0 frames: not timed).
#include <string>
#include <vector>

#include "render/image/image.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"

namespace tfwb {

struct TimedFrame {
  RgbaImage image;
  FrameInfo info;
  double frame_ms = 0.0;
};

// The median (upper median for an even count); 0 for none.
double median(std::vector<double> values);

TimedFrame draw_timed(DocumentScene& scene, SliceRenderer& renderer, const FrameSettings& settings, int frames);
// The same of what `renderer` holds already.
TimedFrame draw_timed(SliceRenderer& renderer, const FrameSettings& settings, int frames);

// How a report names a frame's slices: "93 slices", or "93 slices of 8 samples".
std::string slices_phrase(const FrameInfo& info);

}  // namespace tfwb
