// Clipping (FrameSettings::clip: a crop box and a plane): the slicer against the reference on
// clipped scenes in every mode and with shadows, the reference's invariants (a crop of the whole
// box changes nothing; an empty region draws nothing; the two halves of a plane composite into
// the whole image), and the interval both cut their rays with (render/clip.h).
#include <gtest/gtest.h>

#include <cstdio>

#include "classify/preintegration/preintegration_table.h"
#include "render/clip.h"
#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/render_scene_image.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class RenderClip : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = create_osmesa_context().release(); }
  static void TearDownTestSuite() {
    delete context_;
    context_ = nullptr;
  }
  static GlContext* context_;
};
GlContext* RenderClip::context_ = nullptr;

// A 32^3 blob (a Gaussian, densest at the centre), a ramp TF; the box is 32 mm wide.
struct Scene {
  test::GradientBlob blob{32};
  TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  SceneData data() const {
    SceneData s;
    s.volume = &blob.field;
    s.gradients = &blob.gradients;
    s.tf_1d = &tf;
    return s;
  }
};

FrameSettings view(RenderMode mode, int size = 64) {
  FrameSettings s;
  s.mode = mode;
  s.width = s.height = size;
  s.camera.azimuth_deg = 30.0;
  s.camera.elevation_deg = 20.0;
  s.slices_per_voxel = 2.0;
  return s;
}

ClipSettings crop(glm::dvec3 lo, glm::dvec3 hi) {
  ClipSettings c;
  c.crop = true;
  c.crop_lo = lo;
  c.crop_hi = hi;
  return c;
}

ClipSettings plane(glm::dvec3 n, double d) {
  ClipSettings c;
  c.plane = true;
  c.plane_normal = n;
  c.plane_offset = d;
  return c;
}

double total_alpha(const RgbaImage& image) {
  double sum = 0.0;
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) sum += image.pixels[i];
  return sum;
}

TEST(ClipInterval, CropBoxAndPlaneCutTheRay) {
  const ClipSettings box = crop({-1, -1, -1}, {1, 2, 3});
  glm::dvec2 t = clip_interval(box, {0, 0, -10}, {0, 0, 1});
  EXPECT_DOUBLE_EQ(t.x, 9.0);
  EXPECT_DOUBLE_EQ(t.y, 13.0);
  t = clip_interval(box, {5, 0, 0}, {0, 0, 1});  // parallel to the box's x faces, outside
  EXPECT_GE(t.x, t.y);
  ClipSettings both = box;
  both.plane = true;
  both.plane_normal = {0, 0, 1};
  both.plane_offset = 2.0;  // keeps z <= 2
  t = clip_interval(both, {0, 0, -10}, {0, 0, 1});
  EXPECT_DOUBLE_EQ(t.y, 12.0);
  t = clip_interval(both, {0, 0, 10}, {0, 0, -1});  // from the other side: enters at z = 2
  EXPECT_DOUBLE_EQ(t.x, 8.0);
  EXPECT_DOUBLE_EQ(t.y, 11.0);
  t = clip_interval(plane({0, 0, 1}, -1.0), {0, 0, 0}, {1, 0, 0});  // along the plane, beyond it
  EXPECT_GE(t.x, t.y);
}

TEST_F(RenderClip, SlicerAgreesWithTheReferenceOnClippedScenes) {
  const Scene scene;
  const SceneData data = scene.data();
  struct Case {
    const char* what;
    RenderMode mode;
    ClipSettings clip;
    bool shade = false;
    LightingModel light = LightingModel::None;
    double bound = 2e-3;
  };
  const ClipSettings corner = crop({-10, -16, -6}, {16, 7, 16});
  ClipSettings tilted = plane(glm::normalize(glm::dvec3(1, 1, 0.5)), 2.0);
  ClipSettings both = corner;
  both.plane = true;
  both.plane_normal = tilted.plane_normal;
  both.plane_offset = tilted.plane_offset;
  const Case cases[] = {
      {"post, crop", RenderMode::Post, corner},
      {"post, plane", RenderMode::Post, tilted},
      {"post shaded, crop and plane", RenderMode::Post, both, true},
      {"preint, crop and plane", RenderMode::Preint, both},
      {"mip, plane through the centre", RenderMode::Mip, plane(tilted.plane_normal, -4.0), false, LightingModel::None, 4e-3},
      {"iso, crop through the centre", RenderMode::Iso, crop({-16, -16, 2}, {16, 16, 16})},
      {"post, shadows, plane", RenderMode::Post, tilted, false, LightingModel::Shadows},
  };
  for (const Case& c : cases) {
    FrameSettings s = view(c.mode);
    s.clip = c.clip;
    s.shading = c.shade;
    s.global_light.model = c.light;
    s.iso_value = 0.5;
    const RgbaImage gpu = test::render_scene_image(*context_, data, s);
    const RgbaImage ref = render_reference(data, s, {.step_voxels = 0.25});
    FrameSettings whole = s;
    whole.clip = {};
    const RgbaImage unclipped = render_reference(data, whole, {.step_voxels = 0.25});
    const ImageError e = compare_images(gpu, ref);
    std::printf("  %s: RMSE %.3g, max abs %.3g; clipped against unclipped reference %.3g\n", c.what, e.rmse, e.max_abs,
                compare_images(ref, unclipped).rmse);
    // Measured: 3.0e-5 .. 7.4e-4, MIP 2.6e-3 (its maxima between samples: 7e-3 on Marschner-Lobb
    // unclipped); the clip changes the image by far more.
    EXPECT_LT(e.rmse, c.bound) << c.what;
    EXPECT_GT(compare_images(ref, unclipped).rmse, 5.0 * e.rmse) << c.what << ": the clip changed too little to test";
  }
}

TEST_F(RenderClip, ACropOfTheWholeBoxChangesNothingAndAnEmptyRegionDrawsNothing) {
  const Scene scene;
  const SceneData data = scene.data();
  for (RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Mip}) {
    FrameSettings s = view(mode);
    const RgbaImage whole = render_reference(data, s, {.step_voxels = 0.25});
    s.clip = crop({-16, -16, -16}, {16, 16, 16});
    const RgbaImage cropped = render_reference(data, s, {.step_voxels = 0.25});
    EXPECT_EQ(compare_images(cropped, whole).max_abs, 0.0) << mode_name(mode);
    FrameSettings unclipped_gpu = view(mode);
    unclipped_gpu.interior_slabs = false;  // clipped frames draw every slab with the clipping shader
    EXPECT_LT(compare_images(test::render_scene_image(*context_, data, s),
                             test::render_scene_image(*context_, data, unclipped_gpu)).max_abs, 1e-5) << mode_name(mode);
    // A corner far from the blob's mass, then a plane that keeps nothing of the box.
    s.clip = crop({12, 12, 12}, {16, 16, 16});
    EXPECT_LT(total_alpha(render_reference(data, s, {.step_voxels = 0.25})), 1e-3 * total_alpha(whole)) << mode_name(mode);
    s.clip = plane({0, 0, 1}, -20.0);
    EXPECT_EQ(total_alpha(render_reference(data, s, {.step_voxels = 0.25})), 0.0) << mode_name(mode);
    EXPECT_EQ(total_alpha(test::render_scene_image(*context_, data, s)), 0.0) << mode_name(mode);
  }
}

TEST_F(RenderClip, TheTwoHalvesOfAPlaneCompositeIntoTheWholeImage) {
  // Looking down -z (the view from +z): the half z >= 0 is in front of the half z <= 0, and the
  // whole image is front over back (premultiplied), up to the midpoint steps falling elsewhere.
  const Scene scene;
  const SceneData data = scene.data();
  FrameSettings s = view(RenderMode::Post);
  s.camera.azimuth_deg = 0.0;
  s.camera.elevation_deg = 90.0;
  const RgbaImage whole = render_reference(data, s, {.step_voxels = 0.125});
  s.clip = plane({0, 0, -1}, 0.0);  // keeps z >= 0
  const RgbaImage front = render_reference(data, s, {.step_voxels = 0.125});
  s.clip = plane({0, 0, 1}, 0.0);  // keeps z <= 0
  const RgbaImage back = render_reference(data, s, {.step_voxels = 0.125});
  RgbaImage over = whole;
  for (std::size_t i = 0; i < over.pixels.size(); i += 4) {
    const float a = front.pixels[i + 3];
    for (int c = 0; c < 4; ++c) over.pixels[i + c] = front.pixels[i + c] + (1.f - a) * back.pixels[i + c];
  }
  const ImageError e = compare_images(over, whole);
  std::printf("  front over back against the whole: RMSE %.3g, max abs %.3g\n", e.rmse, e.max_abs);
  EXPECT_LT(e.max_abs, 2e-3);
  EXPECT_GT(total_alpha(front), 0.2 * total_alpha(whole));
  EXPECT_GT(total_alpha(back), 0.2 * total_alpha(whole));
}

TEST_F(RenderClip, ACropLeavesTheBricksOutsideItOutOfTheSlicesWithTheSameImage) {
  const Scene scene;
  const SceneData data = scene.data();
  SliceRenderer renderer(*context_);
  FrameSettings s = view(RenderMode::Post);
  s.shading = true;  // (unshaded post skips even with every brick visible: docs/speed.md)
  load_scene(renderer, data, s);
  const FrameInfo whole = renderer.draw(s);
  s.clip = crop({-16, -16, -16}, {0, 4, 16});  // about a third of the box
  const FrameInfo cropped = renderer.draw(s);
  const RgbaImage skipped = renderer.read();
  s.skipping = EmptySpaceSkipping::Off;
  const FrameInfo every_slice = renderer.draw(s);
  std::printf("  visible bricks %.2f: skipped uncropped %d, cropped %d\n", whole.visible_brick_fraction,
              int(whole.skipped_empty_space), int(cropped.skipped_empty_space));
  EXPECT_FALSE(whole.skipped_empty_space) << "the blob's bricks are all visible: the test needs the crop to decide";
  EXPECT_TRUE(cropped.skipped_empty_space);
  EXPECT_FALSE(every_slice.skipped_empty_space);
  EXPECT_LT(compare_images(skipped, renderer.read()).max_abs, 1e-5);
}

}  // namespace
}  // namespace tfwb
