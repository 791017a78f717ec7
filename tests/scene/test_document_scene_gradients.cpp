// A scene whose gradient texels stay off the CPU (DocumentScene::set_gradients_on_cpu(false),
// tfwb render without a CPU reader) keeps no texels, yet its renderer draws exactly what a
// scene with CPU texels draws, in every mode that reads gradients; preclass, which reads them on
// the CPU, still gets them.
#include <gtest/gtest.h>

#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "widgets/edit_action.h"

namespace tfwb {
namespace {

TEST(DocumentSceneGradients, TexelsOffTheCpuDrawWhatCpuTexelsDraw) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:28"));
  const auto context = create_osmesa_context();
  TfDocument doc = default_document();
  apply(doc, SetResolution{TableResolution{.entries_1d = 64, .value_bins = 64, .gradient_bins = 16}});  // quick tables
  DocumentScene streamed(analysis);
  streamed.set_gradients_on_cpu(false);
  streamed.set_document(doc);
  SliceRenderer renderer(*context);
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Iso, RenderMode::Preclass}) {
    FrameSettings settings;
    settings.mode = mode;
    settings.shading = true;
    settings.width = settings.height = 32;
    settings.camera.azimuth_deg = 35.0;
    settings.iso_value = 0.5;
    const SceneData& data = streamed.prepare(settings);
    EXPECT_EQ(data.gradients != nullptr, mode == RenderMode::Preclass) << mode_name(mode);
    streamed.upload(renderer, settings);
    const RgbaImage image = renderer.render(settings);

    DocumentScene cpu(analysis);
    cpu.set_document(doc);
    SliceRenderer cpu_renderer(*context);
    const SceneData& cpu_data = cpu.prepare(settings);
    ASSERT_NE(cpu_data.gradients, nullptr);
    load_scene(cpu_renderer, cpu_data, settings);
    const RgbaImage expected = cpu_renderer.render(settings);
    EXPECT_EQ(compare_images(image, expected).max_abs, 0.0) << mode_name(mode);
    double sum = 0.0;
    for (float v : expected.pixels) sum += v;
    EXPECT_GT(sum, 1.0) << mode_name(mode) << ": the phantom shows";
  }
  EXPECT_EQ(streamed.build_counts().gradients, 1);  // g_max once; the texels made as they were sent
}

}  // namespace
}  // namespace tfwb
