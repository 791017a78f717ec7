// The slice renderer against the CPU reference of the same camera, TF and mode: the error is
// below a documented bound and falls as the slice rate rises.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "classify/preintegration_2d.h"
#include "classify/preintegration_table.h"
#include "render/gl_context.h"
#include "render/reference_integrator.h"
#include "render/slice_renderer.h"
#include "gl_test_fixture.h"
#include "render_test_scenes.h"

namespace tfwb {
namespace {

class RenderVsReference : public test::GlContextTest {
 protected:
  static std::vector<double> errors(const SceneData& scene, FrameSettings settings, const std::vector<double>& rates,
                                    const ReferenceOptions& ref_options = {}) {
    const RgbaImage reference = render_reference(scene, settings, ref_options);
    SliceRenderer renderer(context());
    load_scene(renderer, scene, settings);
    std::vector<double> out;
    for (double r : rates) {
      settings.slices_per_voxel = r;
      out.push_back(compare_images(renderer.render(settings), reference).rmse);
      std::printf("  %s shading=%d r=%g: RMSE %.3g\n", mode_name(settings.mode), settings.shading, r, out.back());
    }
    return out;
  }
};

FrameSettings oblique(int size = 64) {
  FrameSettings s;
  s.width = s.height = size;
  s.camera.azimuth_deg = 30.0;
  s.camera.elevation_deg = 20.0;
  return s;
}

struct BlobScene {
  ScalarField field = test::blob_field(32);
  TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  TfTable2D tf_2d = test::boundary_tf_2d();
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(32), 0.1);
  SceneData scene_1d() const { return {.volume = &field, .gradients = &gradients, .tf_1d = &tf}; }
  SceneData scene_2d() const { return {.volume = &field, .gradients = &gradients, .tf_2d = &tf_2d}; }
};

// Every doubling of the slice rate at least halves the error (it falls about 4x: the slices are
// a midpoint rule), and each error stays under its bound.
void expect_converging(const std::vector<double>& rmse, const std::vector<double>& bounds) {
  for (std::size_t i = 0; i < rmse.size(); ++i) EXPECT_LT(rmse[i], bounds[i]) << "rate index " << i;
  for (std::size_t i = 1; i < rmse.size(); ++i) EXPECT_LT(rmse[i], 0.5 * rmse[i - 1]) << "rate index " << i;
}

// Bounds (RMSE over premultiplied RGBA, 64x64, 32^3 blob, oblique view) for 1, 2 and 4 slices
// per voxel; docs/rendering.md lists them. Measured on llvmpipe: about 1.4e-4, 4e-5, 1e-5.
const std::vector<double> kPostBounds{4e-4, 1.2e-4, 3e-5};

TEST_F(RenderVsReference, PostClassified1DConvergesToTheReference) {
  const BlobScene b;
  expect_converging(errors(b.scene_1d(), oblique(), {1, 2, 4}), kPostBounds);
}

TEST_F(RenderVsReference, ShadedPostClassifiedConverges) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.shading = true;
  expect_converging(errors(b.scene_1d(), s, {1, 2, 4}), kPostBounds);
}

TEST_F(RenderVsReference, TwoDimensionalTfConverges) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.shading = true;
  expect_converging(errors(b.scene_2d(), s, {1, 2, 4}), kPostBounds);
}

TEST_F(RenderVsReference, PerspectiveConverges) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.camera.projection = Projection::Perspective;
  s.camera.fov_deg = 40.0;
  s.camera.zoom = 1.3;
  expect_converging(errors(b.scene_1d(), s, {1, 2, 4}), kPostBounds);
}

TEST_F(RenderVsReference, IsoSurfaceConverges) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = FrameMode::Iso;
  s.iso_value = 0.5;
  // Hits between slices are found by linear interpolation in the slab: O(spacing^2).
  expect_converging(errors(b.scene_1d(), s, {1, 2, 4}), {1e-3, 2.5e-4, 8e-5});
}

TEST_F(RenderVsReference, MipConverges) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = FrameMode::Mip;
  const auto e = errors(b.scene_1d(), s, {1, 2, 4});
  for (double v : e) EXPECT_LT(v, 2e-3);
  EXPECT_LT(e[2], e[0]);
}

TEST_F(RenderVsReference, PreclassConvergesToItsOwnLimitNotToTheTrueImage) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = FrameMode::Preclass;
  expect_converging(errors(b.scene_1d(), s, {1, 2, 4}, {.integrate_preclassified = true}), kPostBounds);
  // Interpolating classified voxels is a different image: its error against the true integral
  // stays at a floor that more slices do not remove.
  const auto floor = errors(b.scene_1d(), s, {2, 8});
  EXPECT_GT(floor[1], 1e-3);
  EXPECT_GT(floor[1], 0.8 * floor[0]);
}

TEST_F(RenderVsReference, PreIntegrationBeatsPostClassificationOnASharpTf) {
  // A narrow opacity peak: one slice per voxel misses it between samples; slabs do not.
  const ScalarField field = test::blob_field(32);
  const TfTable1D tf = test::peak_tf(0.6, 0.015, 0.8);
  FrameSettings s = oblique();
  const double spacing = slice_spacing_mm(s, field.extent_mm(), field.spacing_mm);
  const auto table = PreintegrationTexture::from_table(build_preintegration_table(tf, spacing));
  const SceneData scene{.volume = &field, .tf_1d = &tf, .preintegration = &table};
  const double post = errors(scene, s, {1})[0];
  s.mode = FrameMode::Preint;
  const double preint = errors(scene, s, {1})[0];
  EXPECT_LT(preint, 0.25 * post);
  EXPECT_LT(preint, 5e-3);
}

TEST_F(RenderVsReference, PreIntegrationConvergesWithTheSlabLength) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = FrameMode::Preint;
  std::vector<double> rmse;
  const RgbaImage reference = render_reference(b.scene_1d(), s);
  SliceRenderer renderer(context());
  for (double r : {1.0, 2.0, 4.0}) {
    s.slices_per_voxel = r;
    const auto table = PreintegrationTexture::from_table(
        build_preintegration_table(b.tf, slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm)));
    load_scene(renderer, {.volume = &b.field, .tf_1d = &b.tf, .preintegration = &table}, s);
    rmse.push_back(compare_images(renderer.render(s), reference).rmse);
    std::printf("  preint r=%g: RMSE %.3g\n", r, rmse.back());
  }
  // Measured 3.4e-4, 8.0e-5, 1.9e-5.
  expect_converging(rmse, {5e-4, 1.2e-4, 3e-5});
}

TEST_F(RenderVsReference, PreIntegrationUnderPerspectiveScalesEachSlab) {
  // Perspective rays see slabs longer than the table's; their optical depth is rescaled.
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = FrameMode::Preint;
  s.camera.projection = Projection::Perspective;
  s.camera.fov_deg = 50.0;
  s.camera.zoom = 1.4;
  s.slices_per_voxel = 2.0;
  const auto table = PreintegrationTexture::from_table(
      build_preintegration_table(b.tf, slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm)));
  const SceneData scene{.volume = &b.field, .tf_1d = &b.tf, .preintegration = &table};
  EXPECT_LT(errors(scene, s, {2.0})[0], 1.5e-4);
}

TEST_F(RenderVsReference, PreIntegrated2DTfConverges) {
  // One table per gradient node; g is the mean of the slab's ends.
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = FrameMode::Preint;
  s.shading = true;
  std::vector<double> rmse;
  const RgbaImage reference = render_reference(b.scene_2d(), s);
  SliceRenderer renderer(context());
  for (double r : {1.0, 2.0, 4.0}) {
    s.slices_per_voxel = r;
    const double spacing = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
    const auto table = PreintegrationTexture::from_table(build_preintegration_table_2d(b.tf_2d, spacing, b.tf_2d.gradient_bins));
    SceneData scene = b.scene_2d();
    scene.preintegration = &table;
    load_scene(renderer, scene, s);
    rmse.push_back(compare_images(renderer.render(s), reference).rmse);
    std::printf("  preint 2D shaded r=%g: RMSE %.3g\n", r, rmse.back());
  }
  // The slab's g is the mean of its ends and the tables are linear between gradient nodes:
  // a larger constant than post's, the same order (measured 5.3e-4, 1.2e-4, 2.3e-5).
  expect_converging(rmse, {8e-4, 2e-4, 5e-5});
  // A 1D table does not serve a 2D TF.
  const auto flat = PreintegrationTexture::from_table(build_preintegration_table(b.tf, 0.25));
  renderer.set_preintegration(flat);
  EXPECT_THROW(renderer.draw(s), std::invalid_argument);
}

TEST_F(RenderVsReference, PreintRefusesATableForAnotherSlabLength) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = FrameMode::Preint;
  const auto table = PreintegrationTexture::from_table(build_preintegration_table(b.tf, 0.5));
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &b.field, .tf_1d = &b.tf, .preintegration = &table}, s);
  EXPECT_THROW(renderer.draw(s), std::invalid_argument);  // 1 slice per voxel is 1 mm
}

}  // namespace
}  // namespace tfwb
