// The frame plan's gradient source (render/slicer/frame_plan.h, gradient_source.h): the gradient
// texture where one is loaded, the shader's differences (SHADER_GRADIENTS) where only those are,
// for every pass that reads gradients; none for frames that read none; auto's voxel rule and the
// source names.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "render/slicer/frame_plan.h"
#include "render/slicer/gradient_source.h"

namespace tfwb {
namespace {

LoadedScene loaded(bool texture, bool shader, bool tf_2d = false) {
  LoadedScene l;
  l.volume = true;
  l.dims = {32, 32, 32};
  l.tf = true;
  l.tf_2d = tf_2d;
  l.gradients = texture;
  l.shader_gradients = shader;
  l.preint = true;
  l.preint_integrals = true;
  l.preint_gradient_bins = tf_2d ? 16 : 1;
  l.preint_size = 64;
  l.preint_l0_mm = l.tf_l0_mm;
  return l;
}

FramePlan plan(const FrameSettings& s, const LoadedScene& l) {
  return plan_frame(s, l, {.visible_brick_fraction = [](RenderMode, ReconstructionFilter) { return std::optional<double>(1.0); },
                           .corrected_tf_table = [](double) { return CorrectedTfTableChoice{}; }});
}

bool has(const std::vector<std::string>& defines, const std::string& d) {
  return std::find(defines.begin(), defines.end(), d) != defines.end();
}

TEST(FramePlanGradients, ShaderGradientsWhereNoTextureIsLoadedInEveryPassThatReadsThem) {
  FrameSettings shaded;
  shaded.shading = true;
  const FramePlan p = plan(shaded, loaded(false, true));
  EXPECT_TRUE(p.variant.shader_gradients);
  for (ShaderPass pass : {ShaderPass::Eye, ShaderPass::SlabExit, ShaderPass::SlabInterior, ShaderPass::SlabEntry, ShaderPass::Light})
    EXPECT_TRUE(has(shader_defines(p.variant, pass), "SHADER_GRADIENTS")) << static_cast<int>(pass);
  EXPECT_FALSE(has(shader_defines(p.variant, ShaderPass::LightInit), "SHADER_GRADIENTS"));  // reads no volume
  // A texture loaded as well: the texture.
  EXPECT_FALSE(plan(shaded, loaded(true, true)).variant.shader_gradients);
  EXPECT_FALSE(has(shader_defines(plan(shaded, loaded(true, false)).variant, ShaderPass::Eye), "SHADER_GRADIENTS"));
}

TEST(FramePlanGradients, TwoDTfsIsoAndLitFramesTakeThemAndUnshaded1DFramesReadNone) {
  FrameSettings two_d;
  EXPECT_TRUE(plan(two_d, loaded(false, true, true)).variant.shader_gradients);
  FrameSettings preint_2d;
  preint_2d.mode = RenderMode::Preint;
  EXPECT_TRUE(plan(preint_2d, loaded(false, true, true)).variant.shader_gradients);
  FrameSettings iso;
  iso.mode = RenderMode::Iso;
  EXPECT_TRUE(plan(iso, loaded(false, true)).variant.shader_gradients);
  FrameSettings lit;
  lit.mode = RenderMode::Preint;
  lit.global_light.model = LightingModel::Shadows;
  const FramePlan p = plan(lit, loaded(false, true, true));
  EXPECT_TRUE(p.variant.shader_gradients);
  EXPECT_TRUE(has(shader_defines(p.variant, ShaderPass::Light), "SHADER_GRADIENTS"));
  FrameSettings unshaded;
  EXPECT_FALSE(plan(unshaded, loaded(false, true)).variant.shader_gradients);
  EXPECT_FALSE(has(shader_defines(plan(unshaded, loaded(false, true)).variant, ShaderPass::Eye), "SHADER_GRADIENTS"));
}

TEST(FramePlanGradients, AFrameThatReadsGradientsNeedsOneSource) {
  FrameSettings shaded;
  shaded.shading = true;
  try {
    plan(shaded, loaded(false, false));
    FAIL() << "no gradients loaded";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("needs gradients"), std::string::npos) << e.what();
  }
}

TEST(GradientSource, AutoTakesTheShaderAbove256CubedVoxels) {
  EXPECT_FALSE(uses_shader_gradients(GradientSource::Auto, {256, 256, 256}));
  EXPECT_TRUE(uses_shader_gradients(GradientSource::Auto, {257, 256, 256}));
  EXPECT_TRUE(uses_shader_gradients(GradientSource::Auto, {512, 512, 512}));
  EXPECT_FALSE(uses_shader_gradients(GradientSource::Auto, {4096, 4096, 1}));  // 2^24 voxels exactly
  EXPECT_TRUE(uses_shader_gradients(GradientSource::Shader, {2, 2, 2}));
  EXPECT_FALSE(uses_shader_gradients(GradientSource::Texture, {1024, 1024, 512}));
}

TEST(GradientSource, NamesRoundTripAndUnknownOnesAreNone) {
  for (const GradientSourceInfo& s : kGradientSources) EXPECT_EQ(parse_gradient_source(gradient_source_name(s.source)), s.source);
  EXPECT_EQ(parse_gradient_source("Shader"), std::nullopt);
  EXPECT_EQ(parse_gradient_source(""), std::nullopt);
  EXPECT_EQ(gradient_source_list(" | "), "auto | texture | shader");
}

}  // namespace
}  // namespace tfwb
