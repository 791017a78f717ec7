#include "scene/timed_frame.h"

#include <algorithm>
#include <chrono>
#include <vector>

namespace tfwb {

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

TimedFrame draw_timed(DocumentScene& scene, SliceRenderer& renderer, const FrameSettings& settings, int frames) {
  scene.prepare(settings);
  scene.upload(renderer, settings);
  return draw_timed(renderer, settings, frames);
}

TimedFrame draw_timed(SliceRenderer& renderer, const FrameSettings& settings, int frames) {
  TimedFrame t;
  t.info = renderer.draw(settings);  // the first frame compiles the shader variant
  renderer.finish();
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) {
    const auto start = std::chrono::steady_clock::now();
    renderer.draw(settings);
    renderer.finish();
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  if (!times.empty()) t.frame_ms = median(times);
  t.image = renderer.read();
  return t;
}

std::string slices_phrase(const FrameInfo& info) {
  std::string text = std::to_string(info.slice_count) + " slices";
  if (info.samples_per_slab > 1) text += " of " + std::to_string(info.samples_per_slab) + " samples";
  return text;
}

}  // namespace tfwb
