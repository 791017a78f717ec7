#include "scene/progressive_render.h"

#include <filesystem>
#include <iostream>
#include <memory>

#include "classify/error.h"
#include "classify/io/output_batch.h"
#include "render/gl/gl_error.h"
#include "render/image/image_io.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/interactive_settings.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "scene/progress.h"
#include "scene/timed_frame.h"
#include "scene/timed_frame.h"

namespace tfwb {
namespace {

std::string describe(const FrameSettings& s) {
  std::string text = std::string(mode_name(s.mode)) + (s.shading ? " shaded" : "");
  if (s.global_light.enabled()) text += std::string(", ") + lighting_model_name(s.global_light.model);
  return text;
}

void print_frame(const char* label, const FrameSettings& s, const TimedFrame& frame, const ImageError& error,
                 const std::string& measured_at) {
  std::cout << label << frame.frame_ms << " ms, " << slices_phrase(frame.info) << ", " << s.width << "x" << s.height
            << " " << describe(s) << measured_at << "; RMSE " << error.rmse << ", max abs " << error.max_abs << ", PSNR "
            << error.psnr_db << " dB\n";
}

}  // namespace

std::string interactive_path(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() / (p.stem().string() + "_interactive" + p.extension().string())).string();
}

void render_progressive(DocumentScene& scene, const FrameSettings& full, const ProgressiveOptions& options) {
  const FrameSettings reduced = interactive_settings(full);
  RgbaImage reference;
  {
    const SceneData& data = scene.prepare(full);
    ProgressLine progress("reference integration");
    reference = render_reference(data, full, {.step_voxels = options.reference_step_voxels, .progress = progress.callback()});
  }
  std::unique_ptr<GlContext> context;
  try {
    context = create_headless_context(options.backend);
  } catch (const GlError& e) {
    throw Error("", "--backend", "no OpenGL context through " + options.backend_name + ": " + e.what());
  }
  SliceRenderer renderer(*context);
  const TimedFrame interactive = draw_timed(scene, renderer, reduced, options.frames);
  const TimedFrame quality = draw_timed(scene, renderer, full, options.frames);
  const ImageError full_error = compare_images(quality.image, reference);
  const ImageError interactive_error = compare_images(resize_bilinear(interactive.image, full.width, full.height), reference);

  const PngDepth depth = options.bit_depth == 16 ? PngDepth::Bits16 : PngDepth::Bits8;
  const std::pair<const TimedFrame*, std::string> outputs[] = {{&quality, options.output},
                                                               {&interactive, interactive_path(options.output)}};
  OutputBatch batch;  // the two images (and their PFMs) together, or none of them
  for (const auto& [frame, path] : outputs) {
    const RgbaImage shown = composite_over(frame->image, options.background);
    batch.stage_with(path, [&](const std::filesystem::path& p) { write_png(p, shown, depth); });
    if (!options.float_output.empty())
      batch.stage_with(frame == &quality ? options.float_output : interactive_path(options.float_output),
                       [&](const std::filesystem::path& p) { write_pfm(p, shown); });
  }
  batch.commit();

  std::cout << "wrote " << options.output << " and " << interactive_path(options.output) << "\n"
            << "GL: " << context->backend_name() << ", " << context->info().renderer << "\n";
  print_frame("full quality: ", full, quality, full_error, "");
  print_frame("interactive: ", reduced, interactive, interactive_error,
              " (upscaled to " + std::to_string(full.width) + "x" + std::to_string(full.height) + ", bilinear)");
  std::cout << "times: median of " << options.frames << " frames, glFinish; errors: premultiplied RGBA against the CPU "
            << "reference (step " << options.reference_step_voxels << " voxel)\n";
}

}  // namespace tfwb
