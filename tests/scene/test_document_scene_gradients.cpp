// A scene whose gradient texels stay off the CPU (DocumentScene::set_gradients_on_cpu(false),
// tfwb render without a CPU reader) keeps no texels, yet its renderer draws exactly what a
// scene with CPU texels draws, in every mode that reads gradients.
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
    EXPECT_EQ(data.gradients, nullptr) << mode_name(mode);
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

// --gradients shader (and auto above 256^3): the scene makes no texels and sets its shader
// gradients (g_max and the window's width), which the renderer draws with, in preclass too; the
// scene's reference and GPU frames follow the same source.
TEST(DocumentSceneGradients, ShaderGradientsMakeNoTexelsInAnyMode) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:28"));
  const auto context = create_osmesa_context();
  TfDocument doc = default_document();
  apply(doc, SetResolution{TableResolution{.entries_1d = 64, .value_bins = 64, .gradient_bins = 16}});
  DocumentScene scene(analysis);
  EXPECT_EQ(scene.gradient_source(), GradientSource::Auto);
  scene.set_gradient_source(GradientSource::Shader);
  scene.set_document(doc);
  SliceRenderer renderer(*context);
  FrameSettings settings;
  settings.shading = true;
  settings.width = settings.height = 32;
  EXPECT_TRUE(scene.uses_shader_gradients(settings));
  const SceneData& data = scene.prepare(settings);
  EXPECT_EQ(data.gradients, nullptr);
  ASSERT_NE(data.shader_gradients, nullptr);
  EXPECT_EQ(data.shader_gradients->g_max, analysis.gradient_max());
  EXPECT_EQ(data.shader_gradients->data_per_s, scene.window().hi - scene.window().lo);
  scene.upload(renderer, settings);
  EXPECT_TRUE(renderer.draw(settings).shader_gradients);
  settings.mode = RenderMode::Preclass;
  EXPECT_TRUE(scene.uses_shader_gradients(settings));
  EXPECT_EQ(scene.prepare(settings).gradients, nullptr);
  scene.upload(renderer, settings);
  EXPECT_TRUE(renderer.draw(settings).shader_gradients);
  // Auto on this 28^3 volume: the texture.
  DocumentScene automatic(analysis);
  automatic.set_document(doc);
  settings.mode = RenderMode::Post;
  EXPECT_FALSE(automatic.uses_shader_gradients(settings));
  EXPECT_NE(automatic.prepare(settings).gradients, nullptr);
}

}  // namespace
}  // namespace tfwb
