// The CPU reference's adaptive quadrature: within its tolerance on a one-node opacity spike (closed
// form), far closer than the fixed rule on narrow smooth peaks (against an extrapolated fine
// fixed-step integration), its error estimate bounding the actual error in both, and smooth TFs
// and MIP/iso images as before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "classify/io/synthetic_volumes.h"
#include "render/reference/reference_integrator.h"
#include "scene/bench_scenes.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

constexpr std::size_t kN = 16;

// s = 0.5 + a_j (i - 7.5) over voxel (i, j, k), a_j = (8 + 4 j) / 1024 per voxel: exact in float,
// so the trilinear field is exactly linear along x with the slope a(y) blended between the rows.
double row_slope(std::size_t j) { return (8.0 + 4.0 * static_cast<double>(j)) / 1024.0; }

ScalarField sloped_ramp() {
  ScalarField f = test::homogeneous_field({kN, kN, kN}, 0.0);
  for (std::size_t k = 0; k < kN; ++k)
    for (std::size_t j = 0; j < kN; ++j)
      for (std::size_t i = 0; i < kN; ++i)
        f.s[i + kN * (j + kN * k)] = static_cast<float>(0.5 + row_slope(j) * (static_cast<double>(i) - 7.5));
  return f;
}

// One node (512 of 1024) of opacity p, the rest 0: a hat of half-width 1/1023 in s, colour c.
TfTable1D spike_tf(float p) {
  TfTable1D tf = test::constant_tf(0.f, {0.9f, 0.6f, 0.3f}, 1.0, 1024);
  tf.entries[512].alpha = p;
  return tf;
}

// The spike's optical depth per unit s crossed: 2 int_0^d -ln(1 - p x / d) dx over its two flanks.
double spike_depth_per_s(double p) {
  const double d = 1.0 / 1023.0;
  return 2.0 * (d / p) * ((1.0 - p) * std::log1p(-p) + p);
}

FrameSettings view_along_x(int size = 32) {
  FrameSettings s;
  s.width = s.height = size;
  s.camera = *axis_view("+x");
  return s;
}

// The exact image of sloped_ramp through spike_tf(p) viewed along x: every ray crosses the spike
// once (near the box's middle) where ds/dt = a(y), so alpha = 1 - exp(-depth_per_s / a(y)).
RgbaImage spike_truth(const FrameSettings& s, const ScalarField& field, const TfTable1D& tf) {
  RgbaImage truth(s.width, s.height);
  const CameraFrame frame = make_camera_frame(s.camera, field.extent_mm(), field.spacing_mm, s.width, s.height);
  const double half = 0.5 * static_cast<double>(kN);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const Ray ray = frame.ray(x + 0.5, y + 0.5);
      if (std::abs(ray.origin.y) >= half || std::abs(ray.origin.z) >= half) continue;  // misses the box
      const double u = std::clamp(ray.origin.y + half - 0.5, 0.0, kN - 1.0);
      const auto j = std::min(static_cast<std::size_t>(u), kN - 2);
      const double f = u - static_cast<double>(j), a = (1.0 - f) * row_slope(j) + f * row_slope(j + 1);
      const double alpha = -std::expm1(-spike_depth_per_s(tf.entries[512].alpha) / a);
      float* p = truth.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(tf.entries[0].color[c] * alpha);
      p[3] = static_cast<float>(alpha);
    }
  return truth;
}

// The largest amount by which |a - b| exceeds a pixel's estimate (plus float rounding).
double excess_over_estimate(const ReferenceResult& r, const RgbaImage& truth) {
  double worst = -1.0;
  for (int y = 0; y < truth.height; ++y)
    for (int x = 0; x < truth.width; ++x)
      for (int c = 0; c < 4; ++c) {
        const double e = std::abs(double(r.image.pixel(x, y)[c]) - truth.pixel(x, y)[c]);
        worst = std::max(worst, e - r.pixel_error[static_cast<std::size_t>(y * truth.width + x)] - 2e-7);
      }
  return worst;
}

TEST(ReferenceConvergence, OneNodeSpikeMatchesItsClosedForm) {
  const ScalarField field = sloped_ramp();
  const TfTable1D tf = spike_tf(0.9f);
  const FrameSettings s = view_along_x();
  const SceneData scene{.volume = &field, .tf_1d = &tf};
  const RgbaImage truth = spike_truth(s, field, tf);
  // The fixed midpoint rule at 1/16 voxel straddles the spike: far off.
  const ImageError fixed = compare_images(render_reference(scene, s, {.tolerance = 0.0}), truth);
  const ReferenceResult adaptive = render_reference_estimated(scene, s);
  const ImageError e = compare_images(adaptive.image, truth);
  std::printf("  spike: fixed 1/16 RMSE %.3g max %.3g; adaptive RMSE %.3g max %.3g, estimate max %.3g, %.0f steps/ray\n",
              fixed.rmse, fixed.max_abs, e.rmse, e.max_abs, adaptive.max_error, adaptive.mean_segments);
  EXPECT_GT(fixed.max_abs, 1e-2);
  EXPECT_LT(e.max_abs, 1e-6 + 2e-7);
  EXPECT_LE(adaptive.max_error, 1e-6);
  EXPECT_LE(excess_over_estimate(adaptive, truth), 0.0);
  EXPECT_GT(*std::max_element(truth.pixels.begin(), truth.pixels.end()), 0.1f);  // the spike is seen
}

TEST(ReferenceConvergence, TighterToleranceTightensTheSpike) {
  const ScalarField field = sloped_ramp();
  const TfTable1D tf = spike_tf(0.99f);
  const FrameSettings s = view_along_x();
  const SceneData scene{.volume = &field, .tf_1d = &tf};
  const RgbaImage truth = spike_truth(s, field, tf);
  const ReferenceResult loose = render_reference_estimated(scene, s, {.tolerance = 1e-4});
  const ReferenceResult tight = render_reference_estimated(scene, s, {.tolerance = 1e-7});
  const double e_loose = compare_images(loose.image, truth).max_abs, e_tight = compare_images(tight.image, truth).max_abs;
  std::printf("  spike at tolerance 1e-4: max %.3g (estimate %.3g); 1e-7: max %.3g (estimate %.3g)\n", e_loose,
              loose.max_error, e_tight, tight.max_error);
  EXPECT_LE(excess_over_estimate(loose, truth), 0.0);
  EXPECT_LE(excess_over_estimate(tight, truth), 0.0);
  EXPECT_LT(e_tight, 3e-7);
  EXPECT_LT(tight.mean_segments, 50.0 * loose.mean_segments);  // refined where the spike is, not everywhere
}

TEST(ReferenceConvergence, NarrowPeaksOnMarschnerLobbWithinTheTolerance) {
  const Volume volume = make_synthetic("synthetic:marschner-lobb:24");
  const ScalarField field = ScalarField::from_volume(volume, volume.default_window());
  const TfTable1D tf = narrow_peaks_tf(field.min_spacing_mm());
  const FrameSettings s = test::oblique_square(32);
  const SceneData scene{.volume = &field, .tf_1d = &tf};
  // An independent truth: the fixed rule at 1/128 and 1/256 voxel, Richardson-extrapolated (its
  // error falls as h^2 on these smooth peaks).
  const RgbaImage f128 = render_reference(scene, s, {.step_voxels = 1.0 / 128, .tolerance = 0.0});
  const RgbaImage f256 = render_reference(scene, s, {.step_voxels = 1.0 / 256, .tolerance = 0.0});
  RgbaImage truth = f256;
  for (std::size_t i = 0; i < truth.pixels.size(); ++i)
    truth.pixels[i] = static_cast<float>((4.0 * f256.pixels[i] - f128.pixels[i]) / 3.0);
  const ImageError fixed = compare_images(render_reference(scene, s, {.tolerance = 0.0}), truth);
  const ReferenceResult adaptive = render_reference_estimated(scene, s);
  const ImageError e = compare_images(adaptive.image, truth);
  std::printf("  ML peaks: fixed 1/16 RMSE %.3g max %.3g; adaptive RMSE %.3g max %.3g, estimate max %.3g, %.0f steps/ray\n",
              fixed.rmse, fixed.max_abs, e.rmse, e.max_abs, adaptive.max_error, adaptive.mean_segments);
  EXPECT_GT(fixed.max_abs, 1e-4);
  // Refined to the tolerance except for the TF's curvature between its 1024 nodes, which the
  // estimate bounds (adaptive_ray.h): well under the fixed rule's error, and within the estimate.
  EXPECT_LT(e.rmse, fixed.rmse / 20.0);
  EXPECT_LT(e.max_abs, fixed.max_abs / 20.0);
  EXPECT_LE(excess_over_estimate(adaptive, truth), 0.0);
}

TEST(ReferenceConvergence, SmoothTfsGiveTheFixedStepImage) {
  const ScalarField field = test::blob_field(24);
  const TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(24), 0.1);
  for (const bool shading : {false, true}) {
    FrameSettings s = test::oblique_square(32);
    s.shading = shading;
    const SceneData scene{.volume = &field, .gradients = &gradients, .tf_1d = &tf};
    const ImageError e = compare_images(render_reference(scene, s), render_reference(scene, s, {.tolerance = 0.0}));
    EXPECT_LT(e.max_abs, 1e-5) << "shading " << shading;
  }
}

TEST(ReferenceConvergence, MipAndIsoDoNotRefine) {
  const ScalarField field = test::blob_field(16);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(16), 0.1);
  for (const RenderMode mode : {RenderMode::Mip, RenderMode::Iso}) {
    FrameSettings s = test::oblique_square(24);
    s.mode = mode;
    s.iso_value = 0.5;
    const SceneData scene{.volume = &field, .gradients = &gradients};
    const ReferenceResult r = render_reference_estimated(scene, s);
    EXPECT_EQ(compare_images(r.image, render_reference(scene, s, {.tolerance = 0.0})).max_abs, 0.0);
    EXPECT_EQ(r.max_error, 0.0);
  }
}

TEST(ReferenceConvergence, RejectsANegativeTolerance) {
  const ScalarField field = test::blob_field(8);
  const TfTable1D tf = test::constant_tf(0.1f, {1, 1, 1});
  EXPECT_THROW(render_reference({.volume = &field, .tf_1d = &tf}, test::oblique_square(8), {.tolerance = -1.0}),
               std::invalid_argument);
}

}  // namespace
}  // namespace tfwb
