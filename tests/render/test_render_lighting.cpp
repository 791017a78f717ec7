// Half-angle lighting in the slice renderer (seed ch. 16.4-16.5): shadows and translucency
// against the analytic shadow of a slab, against the CPU reference, and the invariants of the
// model (no light from nowhere, no NaN, what reduces to what). Bounds are RMSE over
// premultiplied RGBA at 64x64 on llvmpipe; docs/rendering.md "Lighting" lists the measured values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/optical_model.h"
#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/half_angle.h"
#include "render/slicer/slice_geometry.h"
#include "render/slicer/slice_renderer.h"
#include "support/lighting_test_scenes.h"

namespace tfwb {
namespace {

class RenderLighting : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = create_osmesa_context().release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static GlContext* context_;

  static RgbaImage render(const SceneData& scene, const FrameSettings& settings) {
    SliceRenderer renderer(*context_);
    load_scene(renderer, scene, settings);
    return renderer.render(settings);
  }
  static double rmse_vs_reference(const SceneData& scene, const FrameSettings& settings, const char* what) {
    const RgbaImage image = render(scene, settings);
    EXPECT_TRUE(all_finite(image)) << what;
    const ImageError e = compare_images(image, render_reference(scene, settings, kReference));
    std::printf("  %s: RMSE %.3g, max abs %.3g\n", what, e.rmse, e.max_abs);
    return e.rmse;
  }

  // The reference's sub-step here: 1/4 voxel. Halving it changes these images by < 1e-4 RMSE
  // (test_reference_lighting), far below the renderer's errors tested against it.
  static inline const ReferenceOptions kReference{.step_voxels = 0.25};

  static bool all_finite(const RgbaImage& image) {
    return std::all_of(image.pixels.begin(), image.pixels.end(), [](float v) { return std::isfinite(v); });
  }
};
GlContext* RenderLighting::context_ = nullptr;

FrameSettings lit(LightingModel model, glm::dvec3 light_in_view, int size = 64) {
  FrameSettings s;
  s.width = s.height = size;
  s.camera.azimuth_deg = 30.0;
  s.camera.elevation_deg = 20.0;
  s.local_shading.light_in_view = light_in_view;
  s.global_light.model = model;
  return s;
}

// Eye-space light directions: perpendicular to the view (from the right), equal to it (from
// the viewer) and opposite to it (from behind the volume).
const glm::dvec3 kPerpendicular{1, 0, 0}, kFromViewer{0, 0, 1}, kFromBehind{0, 0, -1};

struct BlobScene {
  ScalarField field = test::blob_field(32);
  TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  TfTable2D tf_2d = test::boundary_tf_2d();
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(32), 0.1);
  explicit BlobScene(float alpha_scale = 1.f) {
    // The indirect attenuation is part of the opacity, least in red: a warm transport colour.
    for (TfSample& e : tf.entries) {
      e.alpha *= alpha_scale;
      e.indirect = {0.2f * e.alpha, 0.5f * e.alpha, 0.8f * e.alpha};
    }
    for (TfSample& e : tf_2d.entries) e.indirect = {0.2f * e.alpha, 0.5f * e.alpha, 0.8f * e.alpha};
  }
  SceneData scene_1d() const { return {.volume = &field, .gradients = &gradients, .tf_1d = &tf}; }
  SceneData scene_2d() const { return {.volume = &field, .gradients = &gradients, .tf_2d = &tf_2d}; }
};

double total_rgb(const RgbaImage& image) {
  double sum = 0.0;
  for (std::size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) sum += image.pixels[4 * i + c];
  return sum;
}

// The largest amount by which `image` is brighter than `bound` in a colour channel.
double largest_excess(const RgbaImage& image, const RgbaImage& bound) {
  double excess = -1.0;
  for (std::size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) excess = std::max(excess, double(image.pixels[4 * i + c]) - bound.pixels[4 * i + c]);
  return excess;
}

TEST_F(RenderLighting, OnlyWhatTheFrameNeedsNoLightBufferUnlitOneForShadowsTwoForTranslucency) {
  const BlobScene b;
  SliceRenderer renderer(*context_);
  FrameSettings s = lit(LightingModel::None, kPerpendicular);
  load_scene(renderer, b.scene_1d(), s);
  renderer.draw(s);
  EXPECT_EQ(renderer.light_buffer_count(), 0);
  EXPECT_THROW(renderer.read_light_buffer(), std::logic_error);
  s.global_light.model = LightingModel::Shadows;
  renderer.draw(s);
  EXPECT_EQ(renderer.light_buffer_count(), 1);
  s.global_light.model = LightingModel::Translucent;
  renderer.draw(s);
  EXPECT_EQ(renderer.light_buffer_count(), 2);
  s.global_light.model = LightingModel::None;
  renderer.draw(s);
  EXPECT_EQ(renderer.light_buffer_count(), 0);
  // The unlit frame is the view-aligned one of before: its error against the reference is
  // test_render_vs_reference's (1.4e-4 at one slice per voxel).
  EXPECT_LT(compare_images(renderer.read(), render_reference(b.scene_1d(), s)).rmse, 4e-4);
}

TEST_F(RenderLighting, TheLightBufferHoldsTheOpticalDepthTowardTheLight) {
  // After the frame the buffer holds, per light ray, the optical depth of all but the slice
  // farthest from the light: from the box to that slice's cell, integrated here.
  const BlobScene b;
  for (double rate : {1.0, 4.0}) {
    FrameSettings s = lit(LightingModel::Shadows, kPerpendicular);
    s.slices_per_voxel = rate;
    s.global_light.color = {0.5, 1.0, 1.0};
    SliceRenderer renderer(*context_);
    load_scene(renderer, b.scene_1d(), s);
    renderer.draw(s);
    const RgbaImage buffer = renderer.read_light_buffer();
    const glm::dvec3 extent = b.field.extent_mm();
    const CameraFrame eye = make_camera_frame(s.camera, extent, b.field.spacing_mm, s.width, s.height);
    const HalfAngleSlicing h = half_angle_slicing(s, eye, extent, slice_spacing_mm(s, extent, b.field.spacing_mm));
    ASSERT_EQ(buffer.width, 64);
    const SliceStack stack = view_aligned_slices(extent, h.axis, h.slice_spacing_mm);
    const double last_face = stack.depths.front() + 0.5 * h.slice_spacing_mm;
    double err2 = 0.0;
    for (int j = 0; j < buffer.height; ++j)
      for (int i = 0; i < buffer.width; ++i) {
        const Ray ray = h.light_frame.ray(i + 0.5, j + 0.5);
        double t0 = -1e30, t1 = 1e30;
        for (int a = 0; a < 3; ++a) {
          double lo = (-0.5 * extent[a] - ray.origin[a]) / ray.direction[a], hi = (0.5 * extent[a] - ray.origin[a]) / ray.direction[a];
          if (lo > hi) std::swap(lo, hi);
          t0 = std::max(t0, lo), t1 = std::min(t1, hi);
        }
        t1 = std::min(t1, (last_face - glm::dot(ray.origin, h.axis)) / glm::dot(ray.direction, h.axis));
        double depth = 0.0;
        for (int q = 0; q < 1000 && t1 > t0; ++q) {
          const glm::dvec3 p = ray.origin + (t0 + (q + 0.5) * (t1 - t0) / 1000) * ray.direction;
          depth += extinction_from_alpha(b.tf.lookup(test::sample(b.field, p)).alpha, 1.0) * (t1 - t0) / 1000;
        }
        const double e = std::exp(-buffer.at(i, j)[3]) - std::exp(-depth);
        err2 += e * e;
        EXPECT_EQ(buffer.at(i, j)[0], 0.5f);  // the light's colour
      }
    const double rmse = std::sqrt(err2 / (64.0 * 64.0));
    std::printf("  light buffer at %g slices per voxel: RMSE %.3g\n", rate, rmse);
    EXPECT_LT(rmse, rate == 1.0 ? 3e-4 : 2e-5);  // measured 1.3e-4, 9.5e-6: the midpoint rule
  }
}

TEST_F(RenderLighting, WithNoAbsorberBetweenLightAndObjectTheShadowedImageIsTheShadedOne) {
  // A faint blob: the most light it takes from itself on any ray toward the light is its
  // optical depth through the centre, delta. No other absorber lies in the light's way, so each
  // pixel's shadowed colour lies within a factor exp(-delta) of the unshadowed shaded colour.
  const BlobScene b(0.005f);
  double delta = 0.0;
  for (int q = 0; q < 4000; ++q) {
    const glm::dvec3 p(-16.0 + (q + 0.5) * 32.0 / 4000, 0.0, 0.0);
    delta += extinction_from_alpha(b.tf.lookup(test::sample(b.field, p)).alpha, 1.0) * 32.0 / 4000;
  }
  ASSERT_GT(delta, 1e-3);
  ASSERT_LT(delta, 0.05);
  for (const glm::dvec3 l : {kPerpendicular, kFromViewer, glm::dvec3(-0.35, 0.45, 1.0)}) {
    FrameSettings s = lit(LightingModel::Shadows, l);
    s.shading = true;
    s.slices_per_voxel = 2.0;
    FrameSettings unlit = s;
    unlit.global_light.model = LightingModel::None;
    const RgbaImage shadowed = render(b.scene_1d(), s), shaded = render(b.scene_1d(), unlit);
    const double rmse = compare_images(shadowed, shaded).rmse;
    std::printf("  l = (%g, %g, %g): RMSE %.3g against the shaded image, delta %.3g\n", l.x, l.y, l.z, rmse, delta);
    double worst_low = 0.0;
    for (std::size_t i = 0; i < shadowed.pixel_count(); ++i)
      for (int c = 0; c < 3; ++c) {
        const double lo = std::exp(-delta) * shaded.pixels[4 * i + c];
        worst_low = std::max(worst_low, lo - shadowed.pixels[4 * i + c]);
      }
    EXPECT_LT(largest_excess(shadowed, shaded), 2e-5);  // the slicings differ: float-level
    EXPECT_LT(worst_low, 2e-5);
    EXPECT_LT(rmse, 1e-4);
  }
}

TEST_F(RenderLighting, AnAbsorbingSlabDarkensTheBallBehindItByTheSlabsTransmittance) {
  // A ball at x < 3 mm, a plate at x in [10, 14] mm through the whole box, light from +x,
  // eye from +z: every light ray to the ball crosses the plate, whose optical depth is
  // k * 0.5 * 4 for the TF with extinction k s. Without the plate the ball is lit unshadowed by
  // it; with it, every ball pixel is darker by exactly T = exp(-2 k).
  const test::SlabAndBall geometry;
  const double k = std::log(4.0) / 2.0;  // T = 1/4
  const double T = geometry.slab_transmittance(k);
  ASSERT_NEAR(T, 0.25, 1e-12);
  const TfTable1D tf = test::linear_extinction_tf(k);
  const ScalarField with_slab = geometry.field(true), without = geometry.field(false);
  FrameSettings s = lit(LightingModel::Shadows, {1, 0, 0});
  s.camera = *axis_view("+z");
  s.slices_per_voxel = 2.0;
  for (int pass = 0; pass < 2; ++pass) {
    const bool reference = pass == 1;
    auto image = [&](const ScalarField& f) {
      const SceneData scene{.volume = &f, .tf_1d = &tf};
      return reference ? render_reference(scene, s, kReference) : render(scene, s);
    };
    const RgbaImage a = image(with_slab), b = image(without);
    const CameraFrame frame = make_camera_frame(s.camera, with_slab.extent_mm(), with_slab.spacing_mm, s.width, s.height);
    double sum_a = 0.0, sum_b = 0.0, worst = 0.0;
    int pixels = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        if (frame.ray(x + 0.5, y + 0.5).origin.x > 3.0 || b.at(x, y)[0] < 0.02f) continue;  // the ball only
        sum_a += a.at(x, y)[0], sum_b += b.at(x, y)[0];
        worst = std::max(worst, std::abs(a.at(x, y)[0] / b.at(x, y)[0] - T));
        ++pixels;
      }
    std::printf("  %s: %d ball pixels, ratio %.6f (T = %.6f), worst pixel off by %.3g\n", reference ? "reference" : "renderer",
                pixels, sum_a / sum_b, T, worst);
    ASSERT_GT(pixels, 80);
    EXPECT_NEAR(sum_a / sum_b, T, reference ? 1e-4 : 1e-3);
    EXPECT_LT(worst, reference ? 2e-4 : 3e-3);
  }
}

// Against the reference, for the light perpendicular to the view, from the viewer (the eye
// slices front to back) and from behind (back to front): bounds at 2 slices per voxel.
TEST_F(RenderLighting, LightPerpendicularEqualAndOppositeToTheViewMatchTheReference) {
  const BlobScene b;
  for (const LightingModel model : {LightingModel::Shadows, LightingModel::Translucent})
    for (const glm::dvec3 l : {kPerpendicular, kFromViewer, kFromBehind}) {
      FrameSettings s = lit(model, l);
      s.shading = true;
      s.slices_per_voxel = 2.0;
      s.global_light.blur_angle_deg = 0.0;  // the reference does not blur
      const RgbaImage image = render(b.scene_1d(), s);
      EXPECT_TRUE(all_finite(image));
      EXPECT_GT(total_rgb(image), 30.0);  // not black: 53 for light from behind, up to 174
      const std::string what = std::string(lighting_model_name(model)) + " l=(" + std::to_string(int(l.x)) + "," +
                               std::to_string(int(l.y)) + "," + std::to_string(int(l.z)) + ")";
      EXPECT_LT(rmse_vs_reference(b.scene_1d(), s, what.c_str()), 3e-4);  // measured 3.0e-5 to 8.7e-5
    }
}

// The surface scalar switched off reaches the lit eye pass: shading by the weight alone, as in
// the reference, within the bound of the shaded lit images above.
TEST_F(RenderLighting, LitWithoutTheSurfaceScalarMatchesTheReference) {
  const BlobScene b;
  for (const LightingModel model : {LightingModel::Shadows, LightingModel::Translucent}) {
    FrameSettings s = lit(model, kPerpendicular);
    s.shading = true;
    s.surface_scalar = false;
    s.slices_per_voxel = 2.0;
    s.global_light.blur_angle_deg = 0.0;  // the reference does not blur
    FrameSettings with_surface_scalar = s;
    with_surface_scalar.surface_scalar = true;
    const std::string what = std::string(lighting_model_name(model)) + " without the surface scalar";
    EXPECT_LT(rmse_vs_reference(b.scene_1d(), s, what.c_str()), 3e-4);
    // The switch changes the image by more than that bound: ignoring it would fail.
    const double change = compare_images(render(b.scene_1d(), s), render(b.scene_1d(), with_surface_scalar)).rmse;
    std::printf("  the switch changes the lit image by RMSE %.3g\n", change);
    EXPECT_GT(change, 3e-4);
  }
}

TEST_F(RenderLighting, ShadowsConvergeWithTheSliceRateAndTheLightBuffer) {
  // Slabs are a midpoint rule along both rays: about 4x per doubling of the slice rate until the
  // light buffer's resolution (bilinear between its texels) sets the floor.
  const BlobScene b;
  FrameSettings s = lit(LightingModel::Shadows, kFromViewer);
  s.shading = true;
  std::vector<double> e;
  for (double rate : {1.0, 2.0, 4.0}) {
    s.slices_per_voxel = rate;
    e.push_back(rmse_vs_reference(b.scene_1d(), s, ("light from the viewer, " + std::to_string(rate) + " slices per voxel").c_str()));
  }
  EXPECT_LT(e[0], 4e-4);
  EXPECT_LT(e[1], 0.5 * e[0]);
  EXPECT_LT(e[2], 0.5 * e[1]);
  s.local_shading.light_in_view = kPerpendicular;
  s.slices_per_voxel = 4.0;
  const double coarse = rmse_vs_reference(b.scene_1d(), s, "perpendicular, light buffer scale 1");
  s.global_light.light_buffer_scale = 4.0;
  const double fine = rmse_vs_reference(b.scene_1d(), s, "perpendicular, light buffer scale 4");
  EXPECT_LT(fine, 0.3 * coarse);  // measured 8.8e-5 -> 1.2e-5
}

TEST_F(RenderLighting, TranslucencyWithoutBlurAndIndirectAttenuationEqualToTheDirectIsShadows) {
  // theta = 0 and alpha_i = alpha: the indirect light is the direct light, nothing scatters
  // out of the beam without being absorbed, and P = 1 for g = 0: the shadows image exactly.
  BlobScene b;
  for (TfSample& e : b.tf.entries) e.indirect = {e.alpha, e.alpha, e.alpha};
  for (const glm::dvec3 l : {kPerpendicular, kFromBehind}) {
    FrameSettings s = lit(LightingModel::Translucent, l);
    s.shading = true;
    s.global_light.blur_angle_deg = 0.0;
    FrameSettings shadows = s;
    shadows.global_light.model = LightingModel::Shadows;
    EXPECT_LT(compare_images(render(b.scene_1d(), s), render(b.scene_1d(), shadows)).max_abs, 1e-6);
  }
}

TEST_F(RenderLighting, TranslucencyWithAWhiteTransportColourKeepsAllTheLight) {
  // Transport colour 1 - alpha_i = white: the material absorbs none of the light it scatters,
  // and without blur that light goes on along the beam: every sample gets the full light, the
  // unshadowed image (the other limit of the model; docs/rendering.md).
  BlobScene b;
  for (TfSample& e : b.tf.entries) e.indirect = {0.f, 0.f, 0.f};
  FrameSettings s = lit(LightingModel::Translucent, kPerpendicular);
  s.shading = true;
  s.slices_per_voxel = 2.0;
  s.global_light.blur_angle_deg = 0.0;
  FrameSettings unlit = s;
  unlit.global_light.model = LightingModel::None;
  EXPECT_LT(compare_images(render(b.scene_1d(), s), render_reference(b.scene_1d(), unlit)).rmse, 1.2e-4);
}

TEST_F(RenderLighting, NoNanOrInfAndNeverMoreLightThanTheUnshadowedImage) {
  // The unshadowed image on the same half-angle slices: translucency with a white transport
  // colour and no blur (every sample gets exactly the light's intensity 1).
  const BlobScene b;
  BlobScene white = b;
  for (TfSample& e : white.tf.entries) e.indirect = {0.f, 0.f, 0.f};
  for (const glm::dvec3 l : {kPerpendicular, kFromViewer, kFromBehind, glm::dvec3(0.3, -0.8, 0.2)}) {
    FrameSettings bound_settings = lit(LightingModel::Translucent, l);
    bound_settings.shading = true;
    bound_settings.global_light.blur_angle_deg = 0.0;
    const RgbaImage bound = render(white.scene_1d(), bound_settings);
    for (const LightingModel model : {LightingModel::Shadows, LightingModel::Translucent})
      for (const double g : {0.0, 0.8, -0.8})
        for (const double blur : {0.0, 30.0, 90.0}) {
          FrameSettings s = bound_settings;
          s.global_light.model = model;
          s.global_light.phase_g = g;
          s.global_light.blur_angle_deg = blur;
          const RgbaImage image = render(b.scene_1d(), s);
          ASSERT_TRUE(all_finite(image));
          EXPECT_LT(largest_excess(image, bound), 1e-6) << lighting_model_name(model) << " g " << g << " blur " << blur;
        }
  }
}

TEST_F(RenderLighting, TheBlurSoftensTheIndirectLightAndItsEffectIsMeasured) {
  // The reference has no blur; what the blur changes is measured against the renderer's own
  // theta = 0 image (docs/rendering.md lists it), and it grows with theta.
  const BlobScene b;
  FrameSettings s = lit(LightingModel::Translucent, kPerpendicular);
  s.shading = true;
  s.slices_per_voxel = 2.0;
  s.global_light.blur_angle_deg = 0.0;
  const RgbaImage sharp = render(b.scene_1d(), s);
  double previous = 0.0;
  for (const double theta : {15.0, 30.0, 60.0}) {
    s.global_light.blur_angle_deg = theta;
    const RgbaImage blurred = render(b.scene_1d(), s);
    const double d = compare_images(blurred, sharp).rmse;
    std::printf("  blur %g deg: RMSE %.3g against no blur, %.3g against the reference\n", theta, d,
                compare_images(blurred, render_reference(b.scene_1d(), s, kReference)).rmse);
    EXPECT_GT(d, previous);
    previous = d;
  }
  EXPECT_GT(previous, 5e-4);
}

TEST_F(RenderLighting, TwoDimensionalTfsArePostAndPreintegratedLit) {
  const BlobScene b;
  for (const LightingModel model : {LightingModel::Shadows, LightingModel::Translucent}) {
    FrameSettings s = lit(model, kPerpendicular);
    s.shading = true;
    s.slices_per_voxel = 2.0;
    s.global_light.blur_angle_deg = 0.0;
    EXPECT_LT(rmse_vs_reference(b.scene_2d(), s, (std::string("2D TF post ") + lighting_model_name(model)).c_str()), 3e-4);
    s.mode = RenderMode::Preint;
    const double dv = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
    const bool indirect = model == LightingModel::Translucent;
    const auto table_2d = PreintegrationTexture::from_table(build_preintegration_table_2d(b.tf_2d, dv, b.tf_2d.gradient_bins), indirect);
    SceneData scene = b.scene_2d();
    scene.preintegration = &table_2d;
    EXPECT_LT(rmse_vs_reference(scene, s, (std::string("2D TF preint ") + lighting_model_name(model)).c_str()), 5e-4);
    const auto table_1d = PreintegrationTexture::from_table(build_preintegration_table(b.tf, dv), indirect);
    SceneData scene_1d = b.scene_1d();
    scene_1d.preintegration = &table_1d;
    EXPECT_LT(rmse_vs_reference(scene_1d, s, (std::string("1D TF preint ") + lighting_model_name(model)).c_str()), 3e-4);
  }
}

TEST_F(RenderLighting, PreintegratedShadowsBeatPostOnASharpTf) {
  // A narrow opacity peak casts its shadow through the light pass too: post misses it between
  // samples along both rays, the pre-integrated slabs do not. What remains for preint is the
  // light taken constant over each eye slab, where a thin opaque shell shadows itself, and the
  // shell's sharp shadow edge between light buffer texels (hence 4x the buffer here).
  const ScalarField field = test::blob_field(32);
  TfTable1D tf = test::peak_tf(0.6, 0.015, 0.8);
  // Measured (post, preint): 1 slice per voxel 2.4e-2, 1.2e-2; 2: 8.2e-3, 4.4e-3; at 4 both
  // about 2e-3, where the slab's constant light dominates.
  for (const double rate : {1.0, 2.0}) {
    FrameSettings s = lit(LightingModel::Shadows, kPerpendicular);
    s.slices_per_voxel = rate;
    s.global_light.light_buffer_scale = 4.0;
    const double dv = slice_spacing_mm(s, field.extent_mm(), field.spacing_mm);
    const auto table = PreintegrationTexture::from_table(build_preintegration_table(tf, dv));
    const SceneData scene{.volume = &field, .tf_1d = &tf, .preintegration = &table};
    const double post = rmse_vs_reference(scene, s, ("sharp TF, post, " + std::to_string(rate) + " slices per voxel").c_str());
    s.mode = RenderMode::Preint;
    const double preint = rmse_vs_reference(scene, s, ("sharp TF, preint, " + std::to_string(rate) + " slices per voxel").c_str());
    EXPECT_LT(preint, 0.6 * post);
  }
}

TEST_F(RenderLighting, ALightMapScalesAndShapesTheLight) {
  const BlobScene b;
  FrameSettings s = lit(LightingModel::Shadows, kPerpendicular);
  s.shading = true;
  s.slices_per_voxel = 2.0;
  const RgbaImage uniform = render(b.scene_1d(), s);
  // A constant map of 0.5 halves the light, exactly.
  auto half = std::make_shared<RgbaImage>(8, 8);
  std::fill(half->pixels.begin(), half->pixels.end(), 0.5f);
  s.global_light.light_map = half;
  const RgbaImage halved = render(b.scene_1d(), s);
  for (std::size_t i = 0; i < halved.pixel_count(); ++i) {
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(halved.pixels[4 * i + c], 0.5f * uniform.pixels[4 * i + c], 1e-6);
    ASSERT_NEAR(halved.pixels[4 * i + 3], uniform.pixels[4 * i + 3], 1e-7);  // light does not change opacity
  }
  // A smooth spot, brighter toward the light view's top right, against the reference (which
  // samples the map bilinearly where each sample projects); translucency reads it too.
  auto spot = std::make_shared<RgbaImage>(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      const double dx = (x + 0.5) / 32 - 0.6, dy = (y + 0.5) / 32 - 0.4;
      const float v = static_cast<float>(std::exp(-(dx * dx + dy * dy) / (2 * 0.2 * 0.2)));
      float* p = spot->pixel(x, y);
      p[0] = v, p[1] = 0.8f * v, p[2] = 0.6f * v, p[3] = 1.f;
    }
  s.global_light.light_map = spot;
  EXPECT_LT(rmse_vs_reference(b.scene_1d(), s, "spot light map, shadows"), 3e-4);
  s.global_light.model = LightingModel::Translucent;
  s.global_light.blur_angle_deg = 0.0;
  EXPECT_LT(rmse_vs_reference(b.scene_1d(), s, "spot light map, translucent"), 3e-4);
  const RgbaImage spotted = render(b.scene_1d(), s);
  EXPECT_LT(total_rgb(spotted), 0.9 * total_rgb(render(b.scene_1d(), [&] {
              FrameSettings t = s;
              t.global_light.light_map = nullptr;
              return t;
            }())));
}

TEST_F(RenderLighting, APointLightSeesTheWholeVolumeInPerspective) {
  const BlobScene b;
  FrameSettings s = lit(LightingModel::Shadows, glm::dvec3(0.6, 0.5, 0.4));
  s.shading = true;
  s.slices_per_voxel = 2.0;
  s.global_light.point_distance_mm = 60.0;  // the bounding sphere's radius is 27.7 mm
  EXPECT_LT(rmse_vs_reference(b.scene_1d(), s, "point light at 60 mm, shadows"), 3e-4);
  s.global_light.model = LightingModel::Translucent;
  s.global_light.blur_angle_deg = 0.0;
  EXPECT_LT(rmse_vs_reference(b.scene_1d(), s, "point light at 60 mm, translucent"), 3e-4);
  // Far away it becomes the directional light of the same direction.
  s.global_light.model = LightingModel::Shadows;
  s.global_light.point_distance_mm = 1e5;
  const RgbaImage far = render(b.scene_1d(), s);
  s.global_light.point_distance_mm = 0.0;
  EXPECT_LT(compare_images(far, render(b.scene_1d(), s)).rmse, 5e-5);
  // Inside the bounding sphere it cannot see the whole volume.
  s.global_light.point_distance_mm = 20.0;
  EXPECT_THROW(render(b.scene_1d(), s), std::invalid_argument);
}

TEST_F(RenderLighting, APerspectiveEyeIsLitToo) {
  const BlobScene b;
  FrameSettings s = lit(LightingModel::Shadows, kPerpendicular);
  s.shading = true;
  s.slices_per_voxel = 2.0;
  s.camera.projection = Projection::Perspective;
  s.camera.fov_deg = 40.0;
  s.camera.zoom = 1.3;
  EXPECT_LT(rmse_vs_reference(b.scene_1d(), s, "perspective eye, shadows"), 3e-4);
  s.local_shading.light_in_view = kFromBehind;
  EXPECT_LT(rmse_vs_reference(b.scene_1d(), s, "perspective eye, light from behind"), 3e-4);
}

TEST_F(RenderLighting, WhatLightingCannotServeIsRefusedWithAReason) {
  const BlobScene b;
  SliceRenderer renderer(*context_);
  FrameSettings s = lit(LightingModel::Shadows, kPerpendicular);
  load_scene(renderer, b.scene_1d(), s);
  for (const RenderMode mode : {RenderMode::Mip, RenderMode::Iso, RenderMode::Preclass}) {
    FrameSettings t = s;
    t.mode = mode;
    EXPECT_THROW(renderer.draw(t), std::invalid_argument) << mode_name(mode);
    EXPECT_THROW(render_reference(b.scene_1d(), t), std::invalid_argument) << mode_name(mode);
  }
  // Translucent preint needs the table's indirect channels.
  FrameSettings t = s;
  t.mode = RenderMode::Preint;
  t.global_light.model = LightingModel::Translucent;
  const auto table = PreintegrationTexture::from_table(
      build_preintegration_table(b.tf, slice_spacing_mm(t, b.field.extent_mm(), b.field.spacing_mm)));
  SceneData scene = b.scene_1d();
  scene.preintegration = &table;
  EXPECT_THROW(load_scene(renderer, scene, t), std::invalid_argument);
  renderer.set_preintegration(table);
  EXPECT_THROW(renderer.draw(t), std::invalid_argument);
  // A light buffer scale out of range, a perspective eye too close for half-angle slicing.
  t = s;
  t.global_light.light_buffer_scale = 0.0;
  EXPECT_THROW(renderer.draw(t), std::invalid_argument);
  t = s;
  t.camera.projection = Projection::Perspective;
  t.camera.fov_deg = 150.0;
  EXPECT_THROW(renderer.draw(t), std::invalid_argument);
}

}  // namespace
}  // namespace tfwb
