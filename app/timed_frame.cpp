#include "app/timed_frame.h"

#include <chrono>
#include <vector>

#include "app/cli_parse.h"

namespace tfwb::app {

TimedFrame draw_timed(DocumentScene& scene, SliceRenderer& renderer, const FrameSettings& settings, int frames) {
  scene.prepare(settings);
  scene.upload(renderer, settings);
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

}  // namespace tfwb::app
