#pragma once
// A frame drawn from a DocumentScene and timed as tfwb's reports time frames: the first draw
// compiles the shader variant and is not timed, then the median of `frames` draws, each followed
// by glFinish (0 frames: not timed).
#include "app/document_scene.h"
#include "render/image.h"
#include "render/slice_renderer.h"

namespace tfwb::app {

struct TimedFrame {
  RgbaImage image;
  FrameInfo info;
  double frame_ms = 0.0;
};

TimedFrame draw_timed(DocumentScene& scene, SliceRenderer& renderer, const FrameSettings& settings, int frames);

}  // namespace tfwb::app
