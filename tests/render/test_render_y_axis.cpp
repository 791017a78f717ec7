// A multivariate 2D TF's y axis in the slice renderer (SceneData::y_axis, the Y_AXIS shader
// switch): post, preint (tables and integrals) and preclass, shaded and unshaded, against the CPU
// reference of the same scene, and the image follows y, not g.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_integrals.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class RenderYAxis : public test::GlContextTest {};

FrameSettings oblique(int size = 64) { return test::oblique_square(size); }

// y per voxel on the blob's grid: `at(x, y, z)` with coordinates in [0, 1] across the box.
template <class F>
ScalarField y_field(std::size_t n, F&& at) {
  ScalarField f;
  f.dims = {n, n, n};
  f.s.resize(n * n * n);
  for (std::size_t z = 0; z < n; ++z)
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t x = 0; x < n; ++x) {
        const auto c = [&](std::size_t i) { return (static_cast<double>(i) + 0.5) / static_cast<double>(n); };
        f.s[x + n * (y + n * z)] = static_cast<float>(at(c(x), c(y), c(z)));
      }
  return f;
}

// The blob (s) with its analytic gradients, a y that rises across x and z, and a 2D TF whose
// opacity and colour follow its second coordinate (test::boundary_tf_2d: alpha grows with it).
struct YAxisScene {
  test::GradientBlob blob{32};
  ScalarField y = y_field(32, [](double x, double, double z) { return 0.15 + 0.7 * (0.6 * x + 0.4 * z); });
  TfTable2D tf = test::boundary_tf_2d();
  SceneData scene() const { return {.volume = &blob.field, .gradients = &blob.gradients, .y_axis = &y, .tf_2d = &tf}; }
};

// The slicer at 1, 2 and 4 slices per voxel against one reference; preint gets the table (or the
// integrals) for each rate's slab length.
std::vector<double> errors(GlContext& context, const SceneData& base, FrameSettings s, bool integrals = false,
                           const ReferenceOptions& options = {}) {
  const RgbaImage reference = render_reference(base, s, options);
  SliceRenderer renderer(context);
  std::vector<double> out;
  for (double r : {1.0, 2.0, 4.0}) {
    s.slices_per_voxel = r;
    SceneData scene = base;
    PreintegrationTexture table;
    if (s.mode == RenderMode::Preint) {
      const double spacing = slice_spacing_mm(s, base.volume->extent_mm(), base.volume->spacing_mm);
      table = integrals ? PreintegrationTexture::from_integrals(build_preintegration_integrals(*base.tf_2d, false))
                        : PreintegrationTexture::from_table(
                              build_preintegration_table_2d(*base.tf_2d, spacing, base.tf_2d->gradient_bins));
      scene.preintegration = &table;
    }
    load_scene(renderer, scene, s);
    out.push_back(compare_images(renderer.render(s), reference).rmse);
    std::printf("  %s%s shading=%d r=%g: RMSE %.3g\n", mode_name(s.mode), integrals ? " (integrals)" : "", s.shading, r,
                out.back());
  }
  return out;
}

void expect_below(const std::vector<double>& rmse, const std::vector<double>& bounds) {
  for (std::size_t i = 0; i < rmse.size(); ++i) EXPECT_LT(rmse[i], bounds[i]) << "rate index " << i;
  EXPECT_LT(rmse[2], 0.5 * rmse[0]);
}

// The bounds of tests/render/test_render_vs_reference.cpp for the same blob, view and rates.
const std::vector<double> kPostBounds{4e-4, 1.2e-4, 3e-5};
// Preint over y: the slab's y is the mean of its ends as g's is; measured 2.8e-4, 8.2e-5, 5.4e-5
// unshaded and 2.3e-4, 6.0e-5, 3.1e-5 shaded (llvmpipe), a little above g's at 4 slices per voxel.
const std::vector<double> kPreintYBounds{6e-4, 1.5e-4, 8e-5};

}  // namespace

TEST_F(RenderYAxis, PostUnshadedAndShadedConverge) {
  const YAxisScene y;
  FrameSettings s = oblique();
  expect_below(errors(context(), y.scene(), s), kPostBounds);
  s.shading = true;
  expect_below(errors(context(), y.scene(), s), kPostBounds);
}

TEST_F(RenderYAxis, PreintTablesAndIntegralsConverge) {
  const YAxisScene y;
  FrameSettings s = oblique();
  s.mode = RenderMode::Preint;
  expect_below(errors(context(), y.scene(), s), kPreintYBounds);
  s.shading = true;
  expect_below(errors(context(), y.scene(), s), kPreintYBounds);
  expect_below(errors(context(), y.scene(), s, /*integrals=*/true), kPreintYBounds);
}

TEST_F(RenderYAxis, PreclassConvergesToItsOwnLimit) {
  const YAxisScene y;
  FrameSettings s = oblique();
  s.mode = RenderMode::Preclass;
  expect_below(errors(context(), y.scene(), s, false, {.integrate_preclassified = true}), kPostBounds);
  s.shading = true;
  expect_below(errors(context(), y.scene(), s, false, {.integrate_preclassified = true}), kPostBounds);
}

TEST_F(RenderYAxis, TheImageFollowsYNotG) {
  // The TF's opacity grows with its second coordinate: y = 0 everywhere leaves every sample in
  // the TF's empty first row, whatever g is, while the same TF over g draws the blob.
  YAxisScene y;
  const ScalarField zero = y_field(32, [](double, double, double) { return 0.0; });
  FrameSettings s = oblique();
  s.shading = true;
  SliceRenderer renderer(context());
  SceneData scene = y.scene();
  scene.y_axis = &zero;
  load_scene(renderer, scene, s);
  const RgbaImage empty = renderer.render(s);
  float most = 0.0f;
  for (std::size_t i = 3; i < empty.pixels.size(); i += 4) most = std::max(most, empty.pixels[i]);
  EXPECT_EQ(most, 0.0f);
  scene.y_axis = nullptr;  // g again: load_scene drops the y axis
  load_scene(renderer, scene, s);
  const RgbaImage over_g = renderer.render(s);
  float g_most = 0.0f;
  for (std::size_t i = 3; i < over_g.pixels.size(); i += 4) g_most = std::max(g_most, over_g.pixels[i]);
  EXPECT_GT(g_most, 0.05f);
  // And a y that differs from g gives another image than g does: it is y's reference it matches.
  scene.y_axis = &y.y;
  load_scene(renderer, scene, s);
  const RgbaImage over_y = renderer.render(s);
  EXPECT_GT(compare_images(over_y, over_g).rmse, 1e-2);
  EXPECT_LT(compare_images(over_y, render_reference(scene, s)).rmse, kPostBounds[0]);
}

}  // namespace tfwb

namespace tfwb {

// Half-angle lighting reads the TF's y in the light pass too (its attenuation) and in the eye
// pass's light segments: shadows and translucency, post and preint (integrals), at 2 slices per
// voxel against the reference.
TEST_F(RenderYAxis, LitFramesMatchTheReference) {
  const YAxisScene y;
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint})
    for (const LightingModel model : {LightingModel::Shadows, LightingModel::Translucent}) {
      FrameSettings s = oblique(32);  // the lit reference is slow: a small image
      s.mode = mode;
      s.shading = true;
      s.slices_per_voxel = 2.0;
      s.local_shading.light_in_view = {1.0, 0.0, 0.0};
      s.global_light.model = model;
      s.global_light.blur_angle_deg = 0.0;  // the reference does not blur
      SceneData scene = y.scene();
      const PreintegrationTexture integrals =
          PreintegrationTexture::from_integrals(build_preintegration_integrals(y.tf, true));
      if (mode == RenderMode::Preint) scene.preintegration = &integrals;
      SliceRenderer renderer(context());
      load_scene(renderer, scene, s);
      const double rmse = compare_images(renderer.render(s), render_reference(scene, s)).rmse;
      std::printf("  lit %s %s: RMSE %.3g\n", mode_name(mode), lighting_model_name(model), rmse);
      // Measured 3.8e-4 and 4.0e-4 (shadows: the light buffer's resolution follows the small
      // image; 9.5e-5 and 1.3e-4 at 64 x 64), 7e-6 and 6.9e-5 (translucent).
      EXPECT_LT(rmse, 8e-4) << mode_name(mode) << " " << lighting_model_name(model);
    }
}

}  // namespace tfwb
