// The slice renderer against the CPU reference of the same camera, TF and mode: the error is
// below a documented bound and falls as the slice rate rises.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/camera.h"
#include "render/gl/gl_context.h"
#include "render/optics.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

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

FrameSettings oblique(int size = 64) { return test::oblique_square(size); }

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

// How much switching the surface scalar off changes the reference image (RMSE): above a test's
// bounds, a renderer that ignored the switch would fail them.
double switch_change(const SceneData& scene, const FrameSettings& settings, const ReferenceOptions& options = {}) {
  FrameSettings on = settings, off = settings;
  on.surface_scalar = true;
  off.surface_scalar = false;
  const double change = compare_images(render_reference(scene, on, options), render_reference(scene, off, options)).rmse;
  std::printf("  switching the surface scalar off changes the reference by RMSE %.3g\n", change);
  return change;
}

// Preint with the blob's 1D TF at 1, 2 and 4 slices per voxel, each rate with the table for its
// slab length, against one reference.
std::vector<double> preint_1d_errors(GlContext& context, const BlobScene& b, FrameSettings s) {
  s.mode = RenderMode::Preint;
  std::vector<double> rmse;
  const RgbaImage reference = render_reference(b.scene_1d(), s);
  SliceRenderer renderer(context);
  for (double r : {1.0, 2.0, 4.0}) {
    s.slices_per_voxel = r;
    const auto table = PreintegrationTexture::from_table(
        build_preintegration_table(b.tf, slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm)));
    SceneData scene = b.scene_1d();
    scene.preintegration = &table;
    load_scene(renderer, scene, s);
    rmse.push_back(compare_images(renderer.render(s), reference).rmse);
    std::printf("  preint shading=%d surface_scalar=%d r=%g: RMSE %.3g\n", s.shading, s.surface_scalar, r, rmse.back());
  }
  return rmse;
}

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

// The TF's shading weight, varying along s or the same everywhere (then the shader reads it from
// a uniform instead of the table): shaded post and preint converge under the same bounds.
TEST_F(RenderVsReference, VaryingAndUniformShadingWeightsConverge) {
  for (bool varying : {true, false}) {
    BlobScene b;
    for (std::size_t i = 0; i < b.tf.entries.size(); ++i)
      b.tf.entries[i].shading = varying ? static_cast<float>(i) / static_cast<float>(b.tf.entries.size() - 1) : 0.4f;
    FrameSettings s = oblique();
    s.shading = true;
    std::printf(" shading weight %s\n", varying ? "along s" : "0.4 everywhere");
    expect_converging(errors(b.scene_1d(), s, {1, 2, 4}), kPostBounds);
    expect_converging(preint_1d_errors(context(), b, s), {5e-4, 1.2e-4, 3e-5});
    // The weight matters: these images differ from fully weighted shading by more than the bounds.
    BlobScene full;
    const double apart = compare_images(render_reference(b.scene_1d(), s), render_reference(full.scene_1d(), s)).rmse;
    EXPECT_GT(apart, 5e-4);
  }
}

// The surface scalar switched off: the shading weight alone blends in Blinn-Phong, in the
// renderer and the reference alike, so the shaded bounds hold unchanged.
TEST_F(RenderVsReference, ShadedPostWithoutTheSurfaceScalarConverges) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.shading = true;
  s.surface_scalar = false;
  expect_converging(errors(b.scene_1d(), s, {1, 2, 4}), kPostBounds);
  EXPECT_GT(switch_change(b.scene_1d(), s), kPostBounds[0]);
}

TEST_F(RenderVsReference, ShadedPreintWithoutTheSurfaceScalarConverges) {
  FrameSettings s = oblique();
  s.shading = true;
  s.surface_scalar = false;
  expect_converging(preint_1d_errors(context(), BlobScene{}, s), {5e-4, 1.2e-4, 3e-5});
  EXPECT_GT(switch_change(BlobScene{}.scene_1d(), s), 5e-4);
}

TEST_F(RenderVsReference, ShadedPreclassWithoutTheSurfaceScalarConvergesToItsOwnLimit) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = RenderMode::Preclass;
  s.shading = true;
  s.surface_scalar = false;
  expect_converging(errors(b.scene_1d(), s, {1, 2, 4}, {.integrate_preclassified = true}), kPostBounds);
  EXPECT_GT(switch_change(b.scene_1d(), s, {.integrate_preclassified = true}), kPostBounds[0]);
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
  s.mode = RenderMode::Iso;
  s.iso_value = 0.5;
  // Hits between slices are found by linear interpolation in the slab: O(spacing^2).
  expect_converging(errors(b.scene_1d(), s, {1, 2, 4}), {1e-3, 2.5e-4, 8e-5});
}

TEST_F(RenderVsReference, MipConverges) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = RenderMode::Mip;
  const auto e = errors(b.scene_1d(), s, {1, 2, 4});
  for (double v : e) EXPECT_LT(v, 2e-3);
  EXPECT_LT(e[2], e[0]);
}

TEST_F(RenderVsReference, PreclassConvergesToItsOwnLimitNotToTheTrueImage) {
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = RenderMode::Preclass;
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
  s.mode = RenderMode::Preint;
  const double preint = errors(scene, s, {1})[0];
  EXPECT_LT(preint, 0.25 * post);
  EXPECT_LT(preint, 5e-3);
}

TEST_F(RenderVsReference, PreIntegrationConvergesWithTheSlabLength) {
  // Measured 3.4e-4, 8.0e-5, 1.9e-5.
  expect_converging(preint_1d_errors(context(), BlobScene{}, oblique()), {5e-4, 1.2e-4, 3e-5});
}

TEST_F(RenderVsReference, PreIntegrationUnderPerspectiveScalesEachSlab) {
  // Perspective rays see slabs longer than the table's; their optical depth is rescaled.
  const BlobScene b;
  FrameSettings s = oblique();
  s.mode = RenderMode::Preint;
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
  s.mode = RenderMode::Preint;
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
  s.mode = RenderMode::Preint;
  const auto table = PreintegrationTexture::from_table(build_preintegration_table(b.tf, 0.5));
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &b.field, .tf_1d = &b.tf, .preintegration = &table}, s);
  EXPECT_THROW(renderer.draw(s), std::invalid_argument);  // 1 slice per voxel is 1 mm
}

// Half the box homogeneous (s = 0.5, no gradient: g = 0), half a ramp along x steeper than g_max
// (g = 1); a constant TF with shading weight w. The surface scalar 1 - (1 - g)^2 is 0 in the
// first half and 1 in the second.
struct HalfFlatScene {
  static constexpr std::size_t n = 24;
  static constexpr float w = 0.5f;
  ScalarField field;
  GradientVolume gradients;
  TfTable1D tf = test::constant_tf(0.15f, {0.8f, 0.6f, 0.4f});
  HalfFlatScene() {
    field.dims = {n, n, n};
    field.s.resize(n * n * n);
    std::vector<std::array<float, 3>> grad(n * n * n, {0.f, 0.f, 0.f});
    const float slope_per_mm = 0.02f;
    for (std::size_t z = 0; z < n; ++z)
      for (std::size_t y = 0; y < n; ++y)
        for (std::size_t x = 0; x < n; ++x) {
          const std::size_t i = x + n * (y + n * z);
          const bool ramp = x >= n / 2;
          field.s[i] = ramp ? 0.5f + slope_per_mm * static_cast<float>(x + 1 - n / 2) : 0.5f;
          if (ramp) grad[i] = {slope_per_mm, 0.f, 0.f};
        }
    gradients = GradientVolume::from_vectors(field.dims, grad, 0.5 * slope_per_mm);
    for (TfSample& e : tf.entries) e.shading = w;
  }
  SceneData scene() const { return {.volume = &field, .gradients = &gradients, .tf_1d = &tf}; }
};

// Switching the surface scalar off changes exactly the low-gradient half, by the factor the model
// gives there: S goes from 0 to w, so c' = c ((1 - w) + w f_s), with f_s of a zero gradient (it
// faces the viewer); where g = 1 both give S = w and the images are identical; unshaded, the
// switch changes nothing.
TEST_F(RenderVsReference, SurfaceScalarSwitchChangesLowGradientRegionsByTheModelsFactor) {
  const HalfFlatScene h;
  const SceneData scene = h.scene();
  FrameSettings on;
  on.width = on.height = static_cast<int>(HalfFlatScene::n);
  on.camera = *axis_view("+z");  // one ray per voxel column
  on.shading = true;
  on.slices_per_voxel = 2.0;
  FrameSettings off = on;
  off.surface_scalar = false;
  SliceRenderer renderer(context());
  load_scene(renderer, scene, on);
  const RgbaImage image_on = renderer.render(on), image_off = renderer.render(off);
  const RgbaImage ref_on = render_reference(scene, on), ref_off = render_reference(scene, off);

  const CameraFrame frame = make_camera_frame(on.camera, h.field.extent_mm(), h.field.spacing_mm, on.width, on.height);
  const double f_s = blinn_phong(glm::dvec3(0.0), frame.forward, light_direction(frame, on.local_shading), on.local_shading);
  const double factor = (1.0 - HalfFlatScene::w) + HalfFlatScene::w * f_s;
  std::printf("  f_s %.4f, colour factor %.4f\n", f_s, factor);
  ASSERT_LT(factor, 0.95);  // a visible change
  int flat = 0, steep = 0;
  double worst_flat = 0.0, worst_steep = 0.0;
  for (int y = 0; y < on.height; ++y)
    for (int x = 0; x < on.width; ++x) {
      // World x of the pixel's ray: < 0 in the homogeneous half; a voxel and a half away from the
      // middle no trilinear sample mixes the halves.
      const double wx = frame.ray(x + 0.5, y + 0.5).origin.x;
      if (std::abs(wx) < 1.5) continue;
      const float *a = image_on.pixel(x, y), *b = image_off.pixel(x, y), *r = ref_on.pixel(x, y), *q = ref_off.pixel(x, y);
      EXPECT_EQ(a[3], b[3]) << "shading never changes opacity";
      if (wx < 0.0) {
        ++flat;
        ASSERT_GT(r[0], 0.1f);
        for (int c = 0; c < 3; ++c) {
          const double predicted_change = (factor - 1.0) * r[c];  // from the reference's image with the switch on
          EXPECT_NEAR(q[c] - r[c], predicted_change, 1e-6) << "the reference follows the model";
          worst_flat = std::max(worst_flat, std::abs((b[c] - a[c]) - predicted_change));
        }
      } else {
        ++steep;
        for (int c = 0; c < 3; ++c)
          worst_steep = std::max({worst_steep, double(std::abs(b[c] - a[c])), double(std::abs(q[c] - r[c]))});
      }
    }
  std::printf("  %d flat pixels: change off - on within %.3g of the model; %d steep: largest change %.3g\n", flat,
              worst_flat, steep, worst_steep);
  EXPECT_GT(flat, 150);
  EXPECT_GT(steep, 150);
  EXPECT_LT(worst_flat, 1e-6);
  EXPECT_EQ(worst_steep, 0.0);

  FrameSettings unshaded_on = on;
  unshaded_on.shading = false;
  FrameSettings unshaded_off = unshaded_on;
  unshaded_off.surface_scalar = false;
  EXPECT_EQ(compare_images(renderer.render(unshaded_off), renderer.render(unshaded_on)).max_abs, 0.0);
  EXPECT_EQ(compare_images(render_reference(scene, unshaded_off), render_reference(scene, unshaded_on)).max_abs, 0.0);
}

}  // namespace
}  // namespace tfwb
