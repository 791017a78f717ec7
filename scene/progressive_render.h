#pragma once
// `tfwb render --progressive`: the frame the workbench draws while a person drags
// (render/slicer/interactive_settings.h) and the full-quality frame, each timed (median of the given
// frames, glFinish) and measured against the CPU reference at full size, the interactive frame
// upscaled bilinearly as the view shows it; both images are written.
#include <string>

#include "render/frame_settings.h"
#include "render/gl/gl_context.h"
#include "render/image/image.h"

namespace tfwb {

class DocumentScene;

struct ProgressiveOptions {
  std::string output;        // PNG of the full frame; the interactive frame's path: interactive_path(output)
  std::string float_output;  // PFMs the same way, when not empty
  int bit_depth = 8;
  Rgbf background{0.f, 0.f, 0.f};
  int frames = 5;
  double reference_step_voxels = 1.0 / 16.0;
  HeadlessBackend backend = HeadlessBackend::Auto;
  std::string backend_name = "auto";  // as given on the command line, for messages
};

// Renders, measures and writes both frames of `scene` (its TF and window set) for `full`, and
// prints a line per frame: time, slices, size, RMSE, max abs, PSNR. Throws tfwb::Error when no
// GL context can be made.
void render_progressive(DocumentScene& scene, const FrameSettings& full, const ProgressiveOptions& options);

// `path` with "_interactive" before its extension: out/a.png -> out/a_interactive.png.
std::string interactive_path(const std::string& path);

}  // namespace tfwb
