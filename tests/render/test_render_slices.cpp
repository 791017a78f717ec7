// The slice renderer against analytic answers: empty TFs, homogeneous slabs of known optical
// depth (orthographic and perspective), and opacity correction under a changing slice rate.
#include <gtest/gtest.h>

#include <cmath>

#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class SliceRendererTest : public test::GlContextTest {};

FrameSettings axis_settings(const char* view, int size = 64) {
  FrameSettings s;
  s.camera = *axis_view(view);
  s.width = size;
  s.height = size;
  return s;
}

TEST_F(SliceRendererTest, EmptyTfLeavesEveryPixelTransparent) {
  const ScalarField field = test::blob_field(32);
  const TfTable1D tf = test::constant_tf(0.f, {1.f, 1.f, 1.f});
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, FrameSettings{});
  FrameSettings settings;
  settings.width = settings.height = 48;
  const RgbaImage image = renderer.render(settings);
  for (float v : image.pixels) ASSERT_EQ(v, 0.f);
  // ... so composited over any background it is that background exactly.
  const RgbaImage shown = composite_over(image, {0.2f, 0.4f, 0.6f});
  EXPECT_EQ(shown.at(24, 24), (Rgbaf{0.2f, 0.4f, 0.6f, 1.f}));
}

TEST_F(SliceRendererTest, HomogeneousSlabHasAnalyticOpacityOrthographic) {
  // 32 voxels of 1 mm deep along z, alpha 0.05 per mm: alpha = 1 - exp(-tau 32).
  const ScalarField field = test::homogeneous_field({32, 32, 32}, 0.5);
  const TfTable1D tf = test::constant_tf(0.05f, {1.f, 0.5f, 0.25f});
  const double tau = -std::log(1.0 - 0.05);
  const double expected = 1.0 - std::exp(-tau * 32.0);
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, FrameSettings{});
  for (double rate : {1.0, 2.0, 0.5}) {
    FrameSettings settings = axis_settings("+z");
    settings.slices_per_voxel = rate;
    const RgbaImage image = renderer.render(settings);
    const Rgbaf c = image.at(32, 32);
    EXPECT_NEAR(c[3], expected, 2e-5) << "slices per voxel " << rate;
    EXPECT_NEAR(c[0], 1.0 * expected, 2e-5);
    EXPECT_NEAR(c[1], 0.5 * expected, 2e-5);
    EXPECT_NEAR(c[2], 0.25 * expected, 2e-5);
  }
}

TEST_F(SliceRendererTest, SlabThicknessFollowsTheVoxelSpacing) {
  // Spacing 2 mm along z: 16 voxels are 32 mm deep; alpha is per l0 = 1 mm.
  const ScalarField field = test::homogeneous_field({16, 16, 16}, 0.5, {1.0, 1.0, 2.0});
  const TfTable1D tf = test::constant_tf(0.05f, {1.f, 1.f, 1.f});
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, FrameSettings{});
  const double expected = 1.0 - std::exp(std::log(0.95) * 32.0);
  EXPECT_NEAR(renderer.render(axis_settings("-z")).at(32, 32)[3], expected, 2e-5);
  // Along x the box is 16 mm deep.
  EXPECT_NEAR(renderer.render(axis_settings("+x")).at(32, 32)[3], 1.0 - std::exp(std::log(0.95) * 16.0), 2e-5);
}

TEST_F(SliceRendererTest, DoublingTheSlicesLeavesAHomogeneousImageUnchanged) {
  // An oblique view: every pixel's optical depth is corrected for its own slab lengths, and the
  // slabs of every ray tile its box interval, so the slice rate does not matter at all, not
  // even at the silhouette.
  const ScalarField field = test::homogeneous_field({32, 32, 32}, 0.5);
  const TfTable1D tf = test::constant_tf(0.03f, {0.8f, 0.6f, 0.4f});
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, FrameSettings{});
  FrameSettings settings;
  settings.width = settings.height = 64;
  settings.camera.azimuth_deg = 35.0;
  settings.camera.elevation_deg = 25.0;
  settings.slices_per_voxel = 1.0;
  const RgbaImage one = renderer.render(settings);
  for (double rate : {2.0, 4.0, 0.7}) {
    settings.slices_per_voxel = rate;
    const ImageError e = compare_images(renderer.render(settings), one);
    EXPECT_LT(e.max_abs, 2e-5) << "rate " << rate;  // float rounding; one slice's alpha is 0.03
  }
  // ... and it is the reference's image of the same box.
  EXPECT_LT(compare_images(one, render_reference({.volume = &field, .tf_1d = &tf}, settings)).max_abs, 2e-5);
}

TEST_F(SliceRendererTest, PerspectiveCorrectsEveryRaysStepLength) {
  // Looking along -z at a 32 mm deep homogeneous slab, wide field of view: a ray at angle theta
  // to the axis crosses 32 / cos(theta) mm.
  const ScalarField field = test::homogeneous_field({32, 32, 32}, 0.5);
  const TfTable1D tf = test::constant_tf(0.02f, {1.f, 1.f, 1.f});
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, FrameSettings{});
  FrameSettings settings = axis_settings("-z", 96);
  settings.camera.projection = Projection::Perspective;
  settings.camera.fov_deg = 60.0;
  settings.camera.zoom = 1.0;
  const RgbaImage image = renderer.render(settings);
  const CameraFrame frame = make_camera_frame(settings.camera, field.extent_mm(), glm::dvec3(1.0), 96, 96);
  const double tau = -std::log(1.0 - 0.02);
  int checked = 0;
  double longest = 1.0;
  for (int y = 2; y < 96; y += 5)
    for (int x = 2; x < 96; x += 5) {
      const Ray ray = frame.ray(x + 0.5, y + 0.5);
      // Where does the ray cross the front (z = 16) and back (z = -16) faces?
      const double t_front = (16.0 - ray.origin.z) / ray.direction.z, t_back = (-16.0 - ray.origin.z) / ray.direction.z;
      const glm::dvec3 a = ray.origin + t_front * ray.direction, b = ray.origin + t_back * ray.direction;
      const double margin = 1.5;  // stay away from the side faces
      if (std::max({std::abs(a.x), std::abs(a.y), std::abs(b.x), std::abs(b.y)}) > 16.0 - margin) continue;
      const double cos_theta = -ray.direction.z;
      const double expected = 1.0 - std::exp(-tau * 32.0 / cos_theta);
      EXPECT_NEAR(image.at(x, y)[3], expected, 3e-5) << x << "," << y;
      ++checked;
      longest = std::max(longest, 1.0 / cos_theta);
    }
  EXPECT_GT(checked, 40);
  // Some checked rays are clearly longer than the axial one: 1% more optical depth there is
  // 30 times the tolerance, so a renderer using the slice spacing as the step would fail.
  EXPECT_GT(longest, 1.01) << longest;
}

TEST_F(SliceRendererTest, ASceneLoadsOnlyWhatItsModeNeeds) {
  FrameSettings post;
  EXPECT_FALSE(scene_needs(post, false).gradients);
  EXPECT_TRUE(scene_needs(post, true).gradients);  // the g axis of a 2D TF
  FrameSettings shaded;
  shaded.shading = true;
  EXPECT_TRUE(scene_needs(shaded, false).gradients);
  FrameSettings iso;
  iso.mode = RenderMode::Iso;
  EXPECT_TRUE(scene_needs(iso, false).gradients);
  FrameSettings mip;
  mip.mode = RenderMode::Mip;
  mip.shading = true;  // MIP is never shaded
  EXPECT_FALSE(scene_needs(mip, false).gradients);
  FrameSettings preint;
  preint.mode = RenderMode::Preint;
  EXPECT_TRUE(scene_needs(preint, false).preintegration_table);
  EXPECT_FALSE(scene_needs(post, false).preintegration_table);

  // Post without shading renders from the volume and the TF alone ...
  const ScalarField field = test::blob_field(16);
  const TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, post);
  post.width = post.height = 16;
  EXPECT_GT(renderer.render(post).at(8, 8)[3], 0.1f);
  // ... and a mode that needs more refuses to draw without it.
  shaded.width = shaded.height = 16;
  EXPECT_THROW(renderer.draw(shaded), std::invalid_argument);
  EXPECT_THROW(load_scene(renderer, {.volume = &field, .tf_1d = &tf}, shaded), std::invalid_argument);
  preint.width = preint.height = 16;
  EXPECT_THROW(renderer.draw(preint), std::invalid_argument);
}

}  // namespace
}  // namespace tfwb
