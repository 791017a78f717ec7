// Pre-integrated slabs evaluated from the TF's integrals in the fragment shader
// (classify/preintegration/preintegration_integrals.h): against the CPU reference as the tables are, one
// texture for every slab length, lit, and what the renderer refuses. Bounds are RMSE over
// premultiplied RGBA at 64x64 on llvmpipe.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_integrals.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"
#include "support/test_preintegration_support.h"

namespace tfwb {
namespace {

class RenderPreintIntegrals : public test::GlContextTest {};

struct BlobScene {
  ScalarField field = test::blob_field(32);
  TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  TfTable2D tf_2d = test::boundary_tf_2d();
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(32), 0.1);
  BlobScene() {
    // Indirect attenuation for translucency, least in red.
    for (TfSample& e : tf.entries) e.indirect = {0.2f * e.alpha, 0.5f * e.alpha, 0.8f * e.alpha};
    for (TfSample& e : tf_2d.entries) e.indirect = {0.2f * e.alpha, 0.5f * e.alpha, 0.8f * e.alpha};
  }
  SceneData scene_1d(const PreintegrationTexture* p) const {
    return {.volume = &field, .gradients = &gradients, .tf_1d = &tf, .preintegration = p};
  }
  SceneData scene_2d(const PreintegrationTexture* p) const {
    return {.volume = &field, .gradients = &gradients, .tf_2d = &tf_2d, .preintegration = p};
  }
};

FrameSettings oblique(RenderMode mode, bool shading) {
  FrameSettings s;
  s.width = s.height = 64;
  s.camera.azimuth_deg = 30.0;
  s.camera.elevation_deg = 20.0;
  s.mode = mode;
  s.shading = shading;
  return s;
}

double rmse(GlContext& context, const SceneData& scene, const FrameSettings& s, const RgbaImage& reference) {
  SliceRenderer renderer(context);
  load_scene(renderer, scene, s);
  return compare_images(renderer.render(s), reference).rmse;
}

// One texture of integrals serves every rate; at each, the error against the reference is the
// table's (the table built for that rate's sample spacing), and it falls with the rate.
TEST_F(RenderPreintIntegrals, TwoDimensionalTfConvergesAsTheTablesDoFromOneTexture) {
  const BlobScene b;
  for (const Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    FrameSettings s = oblique(RenderMode::Preint, true);
    s.camera.projection = projection;
    const RgbaImage reference = render_reference(b.scene_2d(nullptr), s);
    const auto integrals = PreintegrationTexture::from_integrals(build_preintegration_integrals(b.tf_2d, false));
    std::vector<double> errors;
    for (double r : {1.0, 2.0, 4.0}) {
      s.slices_per_voxel = r;
      const double spacing = sample_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
      const auto table = PreintegrationTexture::from_table(build_preintegration_table_2d(b.tf_2d, spacing, b.tf_2d.gradient_bins));
      const double from_table = rmse(context(), b.scene_2d(&table), s, reference);
      const double from_integrals = rmse(context(), b.scene_2d(&integrals), s, reference);
      std::printf("  2D preint r=%g %s: table RMSE %.3g, integrals %.3g\n", r,
                  projection == Projection::Perspective ? "perspective" : "orthographic", from_table, from_integrals);
      EXPECT_LT(from_integrals, 1.1 * from_table + 2e-6) << "rate " << r;
      errors.push_back(from_integrals);
    }
    EXPECT_LT(errors[0], 8e-4);  // the tables' bounds (test_render_vs_reference)
    EXPECT_LT(errors[1], 0.5 * errors[0]);
    EXPECT_LT(errors[2], 0.5 * errors[1]);
  }
}

// A 2D TF whose opacity steps between neighbouring nodes in s (a band over 256 nodes, the
// nucleon preset's kind of edge): slabs narrower in s than the integrals' node spacing take the
// TF at their mean s, so the error keeps falling with the rate; with the integrals' window of a
// whole node spacing it stood still from 4 samples per voxel on.
TEST_F(RenderPreintIntegrals, ASharpTwoDimensionalTfKeepsConvergingWithTheRate) {
  BlobScene b;
  b.tf_2d = test::boundary_band_tf_2d(256, 32, 0.8f, 0.15);
  FrameSettings s = oblique(RenderMode::Preint, false);
  const RgbaImage reference = render_reference(b.scene_2d(nullptr), s);
  const auto integrals = PreintegrationTexture::from_integrals(build_preintegration_integrals(b.tf_2d, false));
  std::vector<double> errors;
  for (double r : {2.0, 4.0, 8.0, 16.0}) {
    s.slices_per_voxel = r;
    errors.push_back(rmse(context(), b.scene_2d(&integrals), s, reference));
    std::printf("  sharp 2D preint r=%g: integrals RMSE %.3g\n", r, errors.back());
  }
  // Measured 5.3e-4, 6.8e-5, 5.8e-5, 4.0e-5; with the window alone 6.4e-4, 2.5e-4, 2.0e-4, 1.7e-4.
  EXPECT_LT(errors[1], 1.2e-4);
  EXPECT_LT(errors[2], 1e-4);
  EXPECT_LT(errors[3], 0.75 * errors[1]);
}

// A near-Dirac 1D TF (one node of opacity 0.999 among 256): the table's bilinear lookup between
// nodes blurs the spike by an error that stays as the rate rises, while the finely subdivided
// integrals the scene picks for a sharp TF (sharp_integral_subdivision) keep converging.
TEST_F(RenderPreintIntegrals, ANearDiracOneDimensionalTfConvergesFromFineIntegralsWhereTheTableStops) {
  BlobScene b;
  b.tf = test::spike_tf(256);
  ASSERT_TRUE(is_sharp_for_a_table(b.tf));
  FrameSettings s = oblique(RenderMode::Preint, false);
  const RgbaImage reference = render_reference(b.scene_1d(nullptr), s);
  const auto integrals = PreintegrationTexture::from_integrals(
      build_preintegration_integrals(b.tf, false, sharp_integral_subdivision(b.tf.size())));
  EXPECT_EQ(integrals.size, 255u * 64u + 1u);
  std::vector<double> from_table, from_integrals;
  for (double r : {2.0, 4.0, 8.0, 16.0}) {
    s.slices_per_voxel = r;
    const double spacing = sample_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
    const auto table = PreintegrationTexture::from_table(build_preintegration_table(b.tf, spacing));
    from_table.push_back(rmse(context(), b.scene_1d(&table), s, reference));
    from_integrals.push_back(rmse(context(), b.scene_1d(&integrals), s, reference));
    std::printf("  near-Dirac 1D preint r=%g: table RMSE %.3g, fine integrals %.3g\n", r, from_table.back(),
                from_integrals.back());
  }
  // Measured: table 1.4e-3, 4.7e-3, 1.2e-2, 2.1e-2; fine integrals 1.1e-3, 5.0e-4, 3.6e-4, 1.7e-4.
  EXPECT_LT(from_integrals[0], from_table[0]);
  EXPECT_LT(from_integrals[1], 0.6 * from_integrals[0]);
  EXPECT_LT(from_integrals[3], 0.5 * from_integrals[1]);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_LT(from_integrals[i], 0.2 * from_table[i]) << "rate " << (1 << (i + 1));
}

// A 1D TF's integrals are one row: the same frames as its table's, to the method's error.
TEST_F(RenderPreintIntegrals, OneDimensionalTfFromOneRowMatchesItsTable) {
  const BlobScene b;
  FrameSettings s = oblique(RenderMode::Preint, false);
  const RgbaImage reference = render_reference(b.scene_1d(nullptr), s);
  const auto integrals = PreintegrationTexture::from_integrals(build_preintegration_integrals(b.tf, false));
  EXPECT_EQ(integrals.gradient_bins, 1u);
  for (const int samples : {1, 4}) {
    s.samples_per_slab = samples;
    const double spacing = sample_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
    const auto table = PreintegrationTexture::from_table(build_preintegration_table(b.tf, spacing));
    const double from_table = rmse(context(), b.scene_1d(&table), s, reference);
    const double from_integrals = rmse(context(), b.scene_1d(&integrals), s, reference);
    std::printf("  1D preint, %d per slab: table RMSE %.3g, integrals %.3g\n", samples, from_table, from_integrals);
    EXPECT_LT(from_integrals, 1.1 * from_table + 2e-6);
  }
}

// Lit: the light pass and the eye's light both take their slabs from the integrals too.
TEST_F(RenderPreintIntegrals, ShadowsAndTranslucencyFromIntegralsMatchTheTables) {
  const BlobScene b;
  for (const LightingModel model : {LightingModel::Shadows, LightingModel::Translucent}) {
    FrameSettings s = oblique(RenderMode::Preint, true);
    s.slices_per_voxel = 2.0;
    s.local_shading.light_in_view = {1.0, 0.0, 0.0};
    s.global_light.model = model;
    s.global_light.blur_angle_deg = 0.0;
    const bool indirect = model == LightingModel::Translucent;
    const double spacing = sample_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
    const auto table =
        PreintegrationTexture::from_table(build_preintegration_table_2d(b.tf_2d, spacing, b.tf_2d.gradient_bins), indirect);
    const auto integrals = PreintegrationTexture::from_integrals(build_preintegration_integrals(b.tf_2d, indirect));
    EXPECT_EQ(integrals.indirect_rgba.empty(), !indirect);
    const RgbaImage reference = render_reference(b.scene_2d(nullptr), s, {.step_voxels = 0.25});
    const double from_table = rmse(context(), b.scene_2d(&table), s, reference);
    const double from_integrals = rmse(context(), b.scene_2d(&integrals), s, reference);
    std::printf("  2D preint %s: table RMSE %.3g, integrals %.3g\n", lighting_model_name(model), from_table, from_integrals);
    EXPECT_LT(from_integrals, 5e-4);  // the tables' bound (test_render_lighting)
    EXPECT_LT(from_integrals, 1.1 * from_table + 2e-6);
  }
}

TEST_F(RenderPreintIntegrals, WhatTheIntegralsCannotServeIsRefused) {
  const BlobScene b;
  FrameSettings s = oblique(RenderMode::Preint, false);
  SliceRenderer renderer(context());
  // One row (a 1D TF's) for a 2D TF, and rows for a 1D TF.
  const auto row = PreintegrationTexture::from_integrals(build_preintegration_integrals(b.tf, false));
  const auto refused = [&](const SceneData& scene, const FrameSettings& settings) {
    EXPECT_THROW(
        {
          load_scene(renderer, scene, settings);
          renderer.draw(settings);
        },
        std::invalid_argument);
  };
  refused(b.scene_2d(&row), s);
  const auto rows = PreintegrationTexture::from_integrals(build_preintegration_integrals(b.tf_2d, false));
  refused(b.scene_1d(&rows), s);
  // Integrals for another l0: the optical depths would be scaled wrongly.
  TfTable2D other_l0 = b.tf_2d;
  other_l0.l0 = 2.0;
  const auto scaled = PreintegrationTexture::from_integrals(build_preintegration_integrals(other_l0, false));
  refused(b.scene_2d(&scaled), s);
  // Translucency without the indirect integrals.
  s.global_light.model = LightingModel::Translucent;
  refused(b.scene_2d(&rows), s);
  // A texture whose sizes disagree.
  PreintegrationTexture broken = rows;
  broken.rgba.pop_back();
  EXPECT_THROW(renderer.set_preintegration(broken), std::invalid_argument);
  // The right ones draw.
  s.global_light.model = LightingModel::None;
  load_scene(renderer, b.scene_2d(&rows), s);
  EXPECT_NO_THROW(renderer.draw(s));
}

}  // namespace
}  // namespace tfwb
