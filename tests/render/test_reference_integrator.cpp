// The CPU reference integrator: analytic slabs, convergence under step halving, MIP and iso.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "classify/io/synthetic_volumes.h"
#include "render/reference/reference_integrator.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

FrameSettings small_settings(int size = 48) {
  FrameSettings s;
  s.width = size;
  s.height = size;
  return s;
}

TEST(ReferenceIntegrator, HomogeneousSlabHasAnalyticOpacity) {
  const ScalarField field = test::homogeneous_field({16, 16, 16}, 0.5, {1.0, 1.0, 2.0});
  const TfTable1D tf = test::constant_tf(0.05f, {1.f, 0.5f, 0.25f});
  FrameSettings s = small_settings(33);
  s.camera = *axis_view("+z");
  s.camera.zoom = 0.5;  // the box's face covers the middle half of the image
  const RgbaImage image = render_reference({.volume = &field, .tf_1d = &tf}, s);
  const double expected = 1.0 - std::pow(0.95, 32.0);  // 16 voxels of 2 mm, alpha per 1 mm
  const Rgbaf c = image.at(16, 16);
  EXPECT_NEAR(c[3], expected, 1e-6);
  EXPECT_NEAR(c[1], 0.5 * expected, 1e-6);
  // Outside the box's footprint nothing is drawn.
  EXPECT_EQ(image.at(0, 0)[3], 0.f);
}

TEST(ReferenceIntegrator, PerspectiveRaysIntegrateTheirTrueLength) {
  const ScalarField field = test::homogeneous_field({20, 20, 20}, 0.5);
  const TfTable1D tf = test::constant_tf(0.04f, {1.f, 1.f, 1.f});
  FrameSettings s = small_settings(40);
  s.camera = *axis_view("+z");  // the eye on the -z side
  s.camera.projection = Projection::Perspective;
  s.camera.fov_deg = 50.0;
  const RgbaImage image = render_reference({.volume = &field, .tf_1d = &tf}, s);
  const CameraFrame frame = make_camera_frame(s.camera, field.extent_mm(), glm::dvec3(1.0), 40, 40);
  const double tau = -std::log(0.96);
  const Ray ray = frame.ray(17.5, 23.5);
  const double t_front = (-10.0 - ray.origin.z) / ray.direction.z, t_back = (10.0 - ray.origin.z) / ray.direction.z;
  EXPECT_NEAR(image.at(17, 23)[3], 1.0 - std::exp(-tau * (t_back - t_front)), 1e-6);
}

TEST(ReferenceIntegrator, HalvingTheStepChangesTheImageByLessThan1e4) {
  const ScalarField field = test::blob_field(32);
  const TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(32), 0.1);
  for (const bool shading : {false, true}) {
    FrameSettings s = small_settings(64);
    s.shading = shading;
    const SceneData scene{.volume = &field, .gradients = &gradients, .tf_1d = &tf};
    const RgbaImage coarse = render_reference(scene, s, {.step_voxels = 1.0 / 16.0});
    const RgbaImage fine = render_reference(scene, s, {.step_voxels = 1.0 / 32.0});
    const ImageError e = compare_images(coarse, fine);
    std::printf("  halving the step (shading %d): RMSE %.3g, max abs %.3g\n", shading, e.rmse, e.max_abs);
    EXPECT_LT(e.rmse, 1e-4) << "shading " << shading;
    // ... while a step of a whole voxel is measurably off: the test can see a bad integrator.
    const RgbaImage rough = render_reference(scene, s, {.step_voxels = 2.0, .tolerance = 0.0});
    EXPECT_GT(compare_images(rough, fine).rmse, 10.0 * e.rmse);
    // The image is not empty.
    EXPECT_GT(fine.at(32, 32)[3], 0.3f);
  }
}

TEST(ReferenceIntegrator, TwoDimensionalTfConverges) {
  const ScalarField field = test::blob_field(32);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(32), 0.08);
  const TfTable2D tf = test::boundary_tf_2d();
  const SceneData scene{.volume = &field, .gradients = &gradients, .tf_2d = &tf};
  FrameSettings s = small_settings(48);
  s.shading = true;
  const RgbaImage coarse = render_reference(scene, s, {.step_voxels = 1.0 / 16.0});
  const RgbaImage fine = render_reference(scene, s, {.step_voxels = 1.0 / 32.0});
  const ImageError e = compare_images(coarse, fine);
  std::printf("  halving the step (2D TF, shaded): RMSE %.3g, max abs %.3g\n", e.rmse, e.max_abs);
  EXPECT_LT(e.rmse, 1e-4);
  EXPECT_GT(fine.at(24, 24)[3], 0.05f);
}

TEST(ReferenceIntegrator, MipFindsTheBlobsPeak) {
  const ScalarField field = test::blob_field(32);
  FrameSettings s = small_settings(33);  // odd: pixel 16's ray passes through the centre
  s.mode = RenderMode::Mip;
  s.camera = *axis_view("+y");
  const RgbaImage image = render_reference({.volume = &field}, s);
  // The ray through the centre passes the 8 central voxels' shared corner: the trilinear maximum
  // there is the value of those voxels (at p = +-1/32 on each axis).
  const double centre = std::exp(-3.0 * (1.0 / 32.0) * (1.0 / 32.0) / (2.0 * 0.35 * 0.35));
  EXPECT_NEAR(image.at(16, 16)[0], centre, 1e-5);
  EXPECT_EQ(image.at(16, 16)[3], image.at(16, 16)[0]);
}

TEST(ReferenceIntegrator, IsoSurfaceOfTheBlobIsASphereOfTheRightRadius) {
  const ScalarField field = test::blob_field(48);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(48), 0.1);
  FrameSettings s = small_settings(64);
  s.mode = RenderMode::Iso;
  s.iso_value = 0.5;  // exp(-r^2 / (2 sigma^2)) = 1/2 at r = sigma sqrt(2 ln 2) in p units
  s.camera = *axis_view("+x");
  const RgbaImage image = render_reference({.volume = &field, .gradients = &gradients}, s);
  const CameraFrame frame = make_camera_frame(s.camera, field.extent_mm(), glm::dvec3(1.0), 64, 64);
  const double radius_mm = 0.35 * std::sqrt(2.0 * std::log(2.0)) * 24.0;  // p = 1 is 24 mm
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const Ray r = frame.ray(x + 0.5, y + 0.5);
      const double off_axis = std::hypot(r.origin.y, r.origin.z);
      if (std::abs(off_axis - radius_mm) < 0.6) continue;  // trilinear surface is not exactly round
      EXPECT_EQ(image.at(x, y)[3], off_axis < radius_mm ? 1.f : 0.f) << x << "," << y;
    }
  // Facing the viewer and the head light, the centre is lit brighter than the silhouette.
  EXPECT_GT(image.at(32, 32)[0], 0.6f);
}

TEST(ReferenceIntegrator, IsoSurfaceOfADetailedFieldDoesNotDependOnTheStep) {
  // Marschner-Lobb has thin features: a fixed-step search would miss crossing pairs between
  // samples; the slope-bounded search does not, so halving the step changes nothing.
  const Volume volume = make_synthetic("synthetic:marschner-lobb:24");
  const ScalarField field = ScalarField::from_volume(volume, volume.default_window());
  const GradientField g = GradientField::compute(volume);
  const GradientVolume gradients = GradientVolume::from_field(g, g.percentile(kDefaultGradientPercentile));
  FrameSettings s = small_settings(64);
  s.mode = RenderMode::Iso;
  s.iso_value = 0.5;
  const SceneData scene{.volume = &field, .gradients = &gradients};
  const RgbaImage coarse = render_reference(scene, s, {.step_voxels = 1.0 / 4.0});
  const RgbaImage fine = render_reference(scene, s, {.step_voxels = 1.0 / 16.0});
  EXPECT_LT(compare_images(coarse, fine).max_abs, 1e-5);
}

TEST(ReferenceIntegrator, RejectsScenesWithoutWhatTheModeNeeds) {
  const ScalarField field = test::blob_field(8);
  const TfTable1D tf = test::constant_tf(0.1f, {1, 1, 1});
  FrameSettings s = small_settings(8);
  EXPECT_THROW(render_reference({.volume = &field}, s), std::invalid_argument);
  s.shading = true;
  EXPECT_THROW(render_reference({.volume = &field, .tf_1d = &tf}, s), std::invalid_argument);
  s.mode = RenderMode::Iso;
  EXPECT_THROW(render_reference({.volume = &field}, s), std::invalid_argument);
}

}  // namespace
}  // namespace tfwb
