#pragma once
// The slice renderer's image of a scene, with what the mode needs loaded and, for preint, the
// 1D TF's pre-integration table built for the frame's slab length: the fixture of the render
// tests that compare one frame against the reference.
#include <optional>

#include "classify/preintegration/preintegration_table.h"
#include "render/frame_settings.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_renderer.h"

namespace tfwb::test {

inline RgbaImage render_scene_image(GlContext& context, SceneData scene, const FrameSettings& settings) {
  std::optional<PreintegrationTexture> table;
  if (settings.mode == RenderMode::Preint) {
    const double length = slice_spacing_mm(settings, scene.volume->extent_mm(), scene.volume->spacing_mm);
    table = PreintegrationTexture::from_table(build_preintegration_table(*scene.tf_1d, length));
    scene.preintegration = &*table;
  }
  SliceRenderer renderer(context);
  load_scene(renderer, scene, settings);
  return renderer.render(settings);
}

}  // namespace tfwb::test
