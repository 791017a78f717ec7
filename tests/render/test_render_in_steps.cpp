// Frames drawn in steps (SliceRenderer::begin_frame / draw_step, render/slicer/frame_steps.h):
// whatever the step size, and with other GL work between the steps (another program, framebuffer,
// blending, textures on every unit, as a GUI's own drawing does), the image is bit for bit the one
// draw() gives, for every compositor and the ways each draws (whole slices, skipping's polygons,
// the three slab passes, front to back with early termination, half-angle shadows and
// translucency, MIP); an unfinished frame is dropped by a new upload or frame.
#include <gtest/gtest.h>

#include <random>

#include "render/gl/gl_api.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_objects.h"
#include "render/gl/render_target.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class RenderInSteps : public test::GlContextTest {};

struct BlobScene {
  ScalarField field = test::blob_field(48);
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(48), 0.05);
  TfTable1D tf = test::sparse_peak_tf(0.55, 0.08, 0.5f, 256);
};

// What a GUI does between two steps: its own framebuffer, program, blending, depth and scissor
// state, and textures bound on the units the renderer uses.
void disturb(GlContext& context, RenderTarget& other, GLuint texture_2d, GLuint texture_3d) {
  const GlApi& gl = context.gl();
  other.bind();
  gl.Enable(GL_BLEND);
  gl.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  gl.BlendEquation(GL_FUNC_SUBTRACT);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthFunc(GL_ALWAYS);
  gl.Enable(GL_CULL_FACE);
  gl.ClearColor(0.3f, 0.2f, 0.1f, 1.f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
  for (GLuint unit = 0; unit < 16; ++unit) gl.BindTextureUnit(unit, unit % 2 ? texture_2d : texture_3d);
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

// The frame drawn `step` slices at a time with disturb() between the steps; the number of steps.
int draw_in_steps(GlContext& context, SliceRenderer& renderer, const FrameSettings& s, int step) {
  RenderTarget other(context, 16, 16);
  const GlApi& gl = context.gl();
  const GlTexture t2 = make_texture(gl, GL_TEXTURE_2D), t3 = make_texture(gl, GL_TEXTURE_3D);
  gl.TextureStorage2D(t2.id(), 1, GL_RGBA8, 4, 4);
  gl.TextureStorage3D(t3.id(), 1, GL_R8, 4, 4, 4);
  const FrameInfo planned = renderer.begin_frame(s);
  EXPECT_TRUE(renderer.frame_pending());
  int steps = 0;
  double progress = 0.0;
  for (;;) {
    ++steps;
    const std::optional<FrameInfo> done = renderer.draw_step(step);
    if (done) {
      EXPECT_EQ(done->slice_count, planned.slice_count);
      break;
    }
    EXPECT_GE(renderer.frame_progress(), progress);
    progress = renderer.frame_progress();
    disturb(context, other, t2.id(), t3.id());
    if (steps > 100000) ADD_FAILURE() << "the frame never ends";
  }
  EXPECT_FALSE(renderer.frame_pending());
  return steps;
}

// The frame of `s` in steps of 1, 3 and 17 slices equals draw()'s bit for bit.
void expect_same_in_steps(GlContext& context, SliceRenderer& renderer, const FrameSettings& s, const char* what) {
  const FrameInfo whole = renderer.draw(s);
  const RgbaImage expected = renderer.read();
  double peak = 0.0;
  for (float v : expected.pixels) peak = std::max(peak, double(v));
  EXPECT_GT(peak, 0.02) << what << ": the frame must show something";
  for (int step : {1, 3, 17}) {
    const int steps = draw_in_steps(context, renderer, s, step);
    EXPECT_GE(steps, whole.slice_count / step) << what << ": drawn in steps of " << step;
    const RgbaImage image = renderer.read();
    ASSERT_EQ(image.pixels.size(), expected.pixels.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < image.pixels.size(); ++i) differing += image.pixels[i] != expected.pixels[i];
    EXPECT_EQ(differing, 0u) << what << ": drawn in steps of " << step;
  }
}

FrameSettings view(RenderMode mode, bool shading, EmptySpaceSkipping skipping) {
  FrameSettings s = test::oblique_view(mode, shading, 1.0);
  s.width = 80;
  s.height = 64;
  s.skipping = skipping;
  return s;
}

TEST_F(RenderInSteps, UnlitFramesEqualTheWholeFrameInEveryWayTheyAreDrawn) {
  const BlobScene b;
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf}, view(RenderMode::Post, true, EmptySpaceSkipping::Off));
  FrameSettings s = view(RenderMode::Post, true, EmptySpaceSkipping::Off);
  s.interior_slabs = false;
  ASSERT_FALSE(renderer.draw(s).skipped_empty_space);
  expect_same_in_steps(context(), renderer, s, "whole slices");
  s.skipping = EmptySpaceSkipping::On;
  ASSERT_TRUE(renderer.draw(s).skipped_empty_space);
  ASSERT_FALSE(renderer.draw(s).interior_slab_passes);
  expect_same_in_steps(context(), renderer, s, "skipping's polygons");
  s = view(RenderMode::Post, false, EmptySpaceSkipping::On);
  ASSERT_TRUE(renderer.draw(s).interior_slab_passes);
  expect_same_in_steps(context(), renderer, s, "the three slab passes");
  s.early_termination = {.enabled = true, .opacity = 0.6, .check_every_samples = 4};
  ASSERT_GT(renderer.draw(s).termination_checks, 2);
  expect_same_in_steps(context(), renderer, s, "front to back, slab passes");
  s.interior_slabs = false;
  expect_same_in_steps(context(), renderer, s, "front to back, skipping");
  s.skipping = EmptySpaceSkipping::Off;
  expect_same_in_steps(context(), renderer, s, "front to back, whole slices");
  expect_same_in_steps(context(), renderer, view(RenderMode::Mip, false, EmptySpaceSkipping::Off), "MIP");
}

TEST_F(RenderInSteps, LitFramesEqualTheWholeFrameWithShadowsAndTranslucency) {
  const BlobScene b;
  SliceRenderer renderer(context());
  FrameSettings s = view(RenderMode::Post, true, EmptySpaceSkipping::Off);
  s.global_light.model = LightingModel::Shadows;
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf}, s);
  ASSERT_EQ(renderer.draw(s).slice_count > 10, true);
  ASSERT_EQ(renderer.light_buffer_count(), 1);
  expect_same_in_steps(context(), renderer, s, "shadows");
  const RgbaImage light = renderer.read_light_buffer();
  s.global_light.model = LightingModel::Translucent;
  expect_same_in_steps(context(), renderer, s, "translucency");
  ASSERT_EQ(renderer.light_buffer_count(), 2);
  s.global_light.model = LightingModel::Shadows;
  draw_in_steps(context(), renderer, s, 5);
  EXPECT_EQ(renderer.read_light_buffer().pixels, light.pixels) << "the light buffer the frame ends with";
}

TEST_F(RenderInSteps, AnUnfinishedFrameIsDroppedByAnUploadOrAnotherFrame) {
  const BlobScene b;
  SliceRenderer renderer(context());
  const FrameSettings s = view(RenderMode::Post, false, EmptySpaceSkipping::Off);
  load_scene(renderer, {.volume = &b.field, .tf_1d = &b.tf}, s);
  EXPECT_THROW(renderer.draw_step(1), std::logic_error) << "no frame begun";
  EXPECT_EQ(renderer.frame_progress(), 1.0);
  renderer.begin_frame(s);
  EXPECT_FALSE(renderer.draw_step(2).has_value());
  EXPECT_GT(renderer.frame_progress(), 0.0);
  EXPECT_LT(renderer.frame_progress(), 1.0);
  renderer.set_transfer_function(test::ramp_tf(0.2, 0.9, 0.3f));
  EXPECT_FALSE(renderer.frame_pending()) << "planned for the TF before";
  EXPECT_THROW(renderer.draw_step(1), std::logic_error);
  renderer.begin_frame(s);
  renderer.draw_step(2);
  const FrameInfo whole = renderer.draw(s);
  EXPECT_FALSE(renderer.frame_pending()) << "draw() draws its own frame and leaves none pending";
  EXPECT_GT(whole.slice_count, 2);
  renderer.begin_frame(s);
  renderer.cancel_frame();
  EXPECT_FALSE(renderer.frame_pending());
  // A frame the loaded scene cannot serve is refused when it is begun, and none is pending.
  FrameSettings preint = s;
  preint.mode = RenderMode::Preint;
  EXPECT_THROW(renderer.begin_frame(preint), std::invalid_argument);
  EXPECT_FALSE(renderer.frame_pending());
}

}  // namespace
}  // namespace tfwb
