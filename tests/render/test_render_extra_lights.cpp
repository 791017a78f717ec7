// Local shading with more lights than the key light (seed ch. 12; render/frame_settings.h
// ShadingSettings): the slice renderer against the CPU reference in the shaded modes (and lit,
// where the extra lights are unshadowed), and the model's invariants: lights add (the image is
// linear in each light's colour), a white light along the key light doubles its diffuse and
// specular terms, a black light changes nothing. Bounds are RMSE over premultiplied RGBA at
// 64x64 on llvmpipe.
#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/render_test_scenes.h"
#include "support/shaded_blob_test.h"

namespace tfwb {
namespace {

class RenderExtraLights : public test::ShadedBlobTest {};

// Three coloured lights from the right, from below and from behind-left.
std::vector<ShadingLight> three_lights() {
  return {{{1.0, 0.0, 0.2}, {0.9, 0.2, 0.1}}, {{0.0, -1.0, 0.5}, {0.1, 0.3, 0.9}}, {{-0.6, 0.3, -0.7}, {0.2, 0.8, 0.2}}};
}

FrameSettings shaded(RenderMode mode) {
  FrameSettings s = test::oblique_square(64);
  s.mode = mode;
  s.shading = true;
  s.slices_per_voxel = 2.0;
  s.iso_value = 0.5;
  return s;
}

double largest_difference(const RgbaImage& a, const RgbaImage& b) { return compare_images(a, b).max_abs; }

TEST_F(RenderExtraLights, ShadedModesMatchTheReferenceAsTheKeyLightAloneDoes) {
  const ReferenceOptions reference{.step_voxels = 0.25};
  for (RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Iso}) {
    FrameSettings key = shaded(mode);
    FrameSettings four = key;
    four.local_shading.extra_lights = three_lights();
    const double e_key = compare_images(render(key), render_reference(scene(), key, reference)).rmse;
    const double e_four = compare_images(render(four), render_reference(scene(), four, reference)).rmse;
    std::printf("  %s: key light alone RMSE %.3g, with three more %.3g\n", mode_name(mode), e_key, e_four);
    // The reference sees the lights: the four-light image is another image.
    EXPECT_GT(compare_images(render_reference(scene(), key, reference), render_reference(scene(), four, reference)).rmse, 1e-2);
    EXPECT_LT(e_four, 1.5 * e_key + 1e-4) << mode_name(mode);
  }
}

TEST_F(RenderExtraLights, LitFramesShadowTheKeyLightAndAddTheOthersUnshadowed) {
  const ReferenceOptions reference{.step_voxels = 0.25};
  FrameSettings s = shaded(RenderMode::Post);
  s.local_shading.light_in_view = {1.0, 0.0, 0.0};
  s.global_light.model = LightingModel::Shadows;
  s.local_shading.extra_lights = three_lights();
  const double e = compare_images(render(s), render_reference(scene(), s, reference)).rmse;
  std::printf("  post, shadows, four lights: RMSE %.3g\n", e);
  EXPECT_LT(e, 3e-4);  // the lit frames' bound of test_render_lighting
}

TEST_F(RenderExtraLights, LightsAddTheirImages) {
  FrameSettings key = shaded(RenderMode::Post);
  const std::vector<ShadingLight> lights = three_lights();
  FrameSettings a = key, b = key, ab = key;
  a.local_shading.extra_lights = {lights[0]};
  b.local_shading.extra_lights = {lights[1]};
  ab.local_shading.extra_lights = {lights[0], lights[1]};
  const RgbaImage i0 = render(key), ia = render(a), ib = render(b), iab = render(ab);
  double worst = 0.0;
  for (std::size_t i = 0; i < i0.pixels.size(); ++i)
    worst = std::max(worst, std::abs(double(iab.pixels[i]) - (double(ia.pixels[i]) + ib.pixels[i] - i0.pixels[i])));
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(largest_difference(iab, i0), 1e-2);  // the lights do light the volume
}

TEST_F(RenderExtraLights, AWhiteLightAlongTheKeyLightDoublesItsDiffuseAndSpecularTerms) {
  for (RenderMode mode : {RenderMode::Post, RenderMode::Iso}) {
    FrameSettings twice = shaded(mode);
    twice.local_shading.extra_lights = {{twice.local_shading.light_in_view, {1.0, 1.0, 1.0}}};
    FrameSettings doubled = shaded(mode);
    doubled.local_shading.diffuse *= 2.0;
    doubled.local_shading.specular *= 2.0;
    EXPECT_LT(largest_difference(render(twice), render(doubled)), 2e-6) << mode_name(mode);
  }
}

TEST_F(RenderExtraLights, ABlackLightChangesNothing) {
  FrameSettings key = shaded(RenderMode::Preint);
  FrameSettings black = key;
  black.local_shading.extra_lights = {{{0.3, 0.2, 1.0}, {0.0, 0.0, 0.0}}};
  EXPECT_LT(largest_difference(render(key), render(black)), 1e-6);
}

TEST_F(RenderExtraLights, UnshadedFramesIgnoreThem) {
  FrameSettings key = shaded(RenderMode::Post);
  key.shading = false;
  FrameSettings more = key;
  more.local_shading.extra_lights = three_lights();
  EXPECT_EQ(largest_difference(render(key), render(more)), 0.0);
}

TEST_F(RenderExtraLights, MoreThanFourLightsAreRefused) {
  FrameSettings s = shaded(RenderMode::Post);
  s.local_shading.extra_lights = three_lights();
  s.local_shading.extra_lights.push_back({});
  EXPECT_THROW(render(s), std::invalid_argument);
}

}  // namespace
}  // namespace tfwb
