// The CPU reference with lighting: single scattering of a directional or point light, a shadow
// ray integrated toward the light from every sample. Analytic shadows, convergence under step
// halving, and what it does not model.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "render/reference/reference_integrator.h"
#include "support/lighting_test_scenes.h"

namespace tfwb {
namespace {

FrameSettings lit(LightingModel model, glm::dvec3 light_in_view, int size = 64) {
  FrameSettings s;
  s.width = s.height = size;
  s.local_shading.light_in_view = light_in_view;
  s.global_light.model = model;
  return s;
}

TEST(ReferenceLighting, AHomogeneousBoxLitFromTheSideHasTheAnalyticImage) {
  // Eye from +z, light from +x: a sample at x gets exp(-tau (12 - x)) of the light, the same
  // along the whole eye ray, so the pixel is that times 1 - exp(-tau 24).
  const ScalarField box = test::homogeneous_field({24, 24, 24}, 0.5);
  const TfTable1D tf = test::constant_tf(0.05f, {1.f, 0.5f, 0.25f});
  FrameSettings s = lit(LightingModel::Shadows, {1, 0, 0}, 65);
  s.camera = *axis_view("+z");
  s.global_light.color = {1.0, 1.0, 0.5};
  const RgbaImage image = render_reference({.volume = &box, .tf_1d = &tf}, s, {.step_voxels = 0.25});
  const CameraFrame frame = make_camera_frame(s.camera, box.extent_mm(), box.spacing_mm, 65, 65);
  const double tau = -std::log(0.95);
  for (int x = 15; x < 50; x += 4) {
    const double wx = frame.ray(x + 0.5, 32.5).origin.x;
    const double expected = std::exp(-tau * (12.0 - wx)) * (1.0 - std::exp(-24.0 * tau));
    EXPECT_NEAR(image.at(x, 32)[0], expected, 2e-6) << "x = " << wx;
    EXPECT_NEAR(image.at(x, 32)[1], 0.5 * expected, 2e-6);
    EXPECT_NEAR(image.at(x, 32)[2], 0.125 * expected, 2e-6);  // colour 0.25 times light 0.5
    EXPECT_NEAR(image.at(x, 32)[3], 1.0 - std::exp(-24.0 * tau), 2e-6);
  }
}

TEST(ReferenceLighting, HalvingTheStepChangesLitImagesByLessThan1e4) {
  const ScalarField field = test::blob_field(32);
  TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  for (TfSample& e : tf.entries) e.indirect = {0.2f * e.alpha, 0.5f * e.alpha, 0.8f * e.alpha};
  const TfTable2D tf_2d = test::boundary_tf_2d();
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(32), 0.1);
  auto spot = std::make_shared<RgbaImage>(16, 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) std::fill_n(spot->pixel(x, y), 4, static_cast<float>(0.5 + 0.5 * std::sin(0.3 * (x + y))));
  struct Case {
    const char* name;
    LightingModel model;
    bool two_d;
    double point_mm;
    bool map;
  };
  for (const Case& c : {Case{"shadows", LightingModel::Shadows, false, 0.0, false},
                        Case{"translucent", LightingModel::Translucent, false, 0.0, false},
                        Case{"shadows, 2D TF", LightingModel::Shadows, true, 0.0, false},
                        Case{"shadows, point light", LightingModel::Shadows, false, 60.0, false},
                        Case{"translucent, light map", LightingModel::Translucent, false, 0.0, true}}) {
    FrameSettings s = lit(c.model, {1.0, 0.3, 0.2});
    s.shading = true;
    s.global_light.point_distance_mm = c.point_mm;
    s.global_light.phase_g = 0.4;
    if (c.map) s.global_light.light_map = spot;
    const SceneData scene{.volume = &field, .gradients = &gradients, .tf_1d = c.two_d ? nullptr : &tf,
                          .tf_2d = c.two_d ? &tf_2d : nullptr};
    const RgbaImage coarse = render_reference(scene, s, {.step_voxels = 0.25});
    const RgbaImage fine = render_reference(scene, s, {.step_voxels = 0.125});
    const ImageError e = compare_images(coarse, fine);
    std::printf("  %s: step 1/4 -> 1/8 voxel changes RMSE %.3g, max abs %.3g\n", c.name, e.rmse, e.max_abs);
    EXPECT_LT(e.rmse, 1e-4) << c.name;
  }
}

TEST(ReferenceLighting, ShadowsNeverAddLightAndTranslucencyLiesBetweenShadowsAndFullLight) {
  // Per pixel: shadows <= translucent (g = 0, the indirect light only adds what the direct one
  // lost) <= unshadowed, with the same local shading.
  const ScalarField field = test::blob_field(24);
  TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.5);
  for (TfSample& e : tf.entries) e.indirect = {0.1f * e.alpha, 0.4f * e.alpha, 0.9f * e.alpha};
  const SceneData scene{.volume = &field, .tf_1d = &tf};
  FrameSettings s = lit(LightingModel::Shadows, {1.0, 0.0, 0.0}, 48);
  const RgbaImage shadows = render_reference(scene, s, {.step_voxels = 0.25});
  s.global_light.model = LightingModel::Translucent;
  const RgbaImage translucent = render_reference(scene, s, {.step_voxels = 0.25});
  s.global_light.model = LightingModel::None;
  const RgbaImage unlit = render_reference(scene, s, {.step_voxels = 0.25});
  double gained = 0.0;
  for (std::size_t i = 0; i < shadows.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) {
      EXPECT_LE(shadows.pixels[4 * i + c], translucent.pixels[4 * i + c] + 1e-7);
      EXPECT_LE(translucent.pixels[4 * i + c], unlit.pixels[4 * i + c] + 1e-7);
      gained += translucent.pixels[4 * i + c] - shadows.pixels[4 * i + c];
    }
  EXPECT_GT(gained, 1.0);  // the indirect light does show
  // The transport colour tints it: red (least attenuated) gains most.
  double red = 0.0, blue = 0.0;
  for (std::size_t i = 0; i < shadows.pixel_count(); ++i) {
    red += translucent.pixels[4 * i] - shadows.pixels[4 * i];
    blue += translucent.pixels[4 * i + 2] - shadows.pixels[4 * i + 2];
  }
  EXPECT_GT(red, 1.5 * blue);
}

TEST(ReferenceLighting, ThePhaseFunctionFavoursLightScatteredTowardTheEye) {
  // Light from behind the volume (forward scattering to the eye) with g > 0 is brighter than
  // with g < 0; g = 0 leaves the direct light as it is (P = 1).
  const ScalarField field = test::blob_field(24);
  TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.3);
  for (TfSample& e : tf.entries) e.indirect = {e.alpha, e.alpha, e.alpha};  // only the direct light
  const SceneData scene{.volume = &field, .tf_1d = &tf};
  FrameSettings s = lit(LightingModel::Translucent, {0.2, 0.1, -1.0}, 40);
  auto total = [&](double g) {
    s.global_light.phase_g = g;
    const RgbaImage image = render_reference(scene, s, {.step_voxels = 0.5});
    double sum = 0.0;
    for (std::size_t i = 0; i < image.pixel_count(); ++i) sum += image.pixels[4 * i];
    return sum;
  };
  const double forward = total(0.6), none = total(0.0), backward = total(-0.6);
  EXPECT_GT(forward, 3.0 * backward);
  s.global_light.model = LightingModel::Shadows;
  const RgbaImage shadows = render_reference(scene, s, {.step_voxels = 0.5});
  double sum = 0.0;
  for (std::size_t i = 0; i < shadows.pixel_count(); ++i) sum += shadows.pixels[4 * i];
  EXPECT_NEAR(none, sum, 1e-6 * sum);
  EXPECT_LE(forward, sum * (1.0 + 1e-9));  // P <= 1: never more than the light that arrives
}

TEST(ReferenceLighting, LightingOutsidePostAndPreintIsRefused) {
  const ScalarField field = test::blob_field(16);
  const TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.3);
  FrameSettings s = lit(LightingModel::Shadows, {1, 0, 0}, 8);
  for (const RenderMode mode : {RenderMode::Mip, RenderMode::Iso, RenderMode::Preclass}) {
    s.mode = mode;
    EXPECT_THROW(render_reference({.volume = &field, .tf_1d = &tf}, s), std::invalid_argument);
  }
  s.mode = RenderMode::Post;
  s.global_light.point_distance_mm = 5.0;  // inside the bounding sphere
  EXPECT_THROW(render_reference({.volume = &field, .tf_1d = &tf}, s), std::invalid_argument);
}

}  // namespace
}  // namespace tfwb
