// Preint with opaque TFs at rates below 1: the pixels at a silhouette sit on slabs clipped
// shorter than the slice spacing, whose table entry (for the spacing) is rescaled to the slab's
// length. The entry's optical depth must survive the rescaling even where its opacity rounds
// to 1, so preint's worst pixel stays within twice post's against the CPU reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "classify/io/volume_io.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/preint_textures.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_scene_image.h"
#include "support/render_test_scenes.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

class PreintSilhouettes : public test::GlContextTest {
 protected:
  static RgbaImage render(SceneData scene, const FrameSettings& settings) {
    return test::render_scene_image(context(), scene, settings);
  }

  // Max abs error of preint and of post against the reference, for `scene` seen with `camera`.
  static void expect_preint_as_close_as_post(const SceneData& scene, const CameraSpec& camera, const std::string& name) {
    for (const double rate : {0.5, 0.25}) {
      FrameSettings s;
      s.camera = camera;
      s.width = s.height = 64;
      s.slices_per_voxel = rate;
      const RgbaImage reference = render_reference(scene, s);
      s.mode = RenderMode::Post;
      const double post = compare_images(render(scene, s), reference).max_abs;
      s.mode = RenderMode::Preint;
      const double preint = compare_images(render(scene, s), reference).max_abs;
      std::printf("  %s at rate %.2f: max abs error post %.3g, preint %.3g\n", name.c_str(), rate, post, preint);
      EXPECT_LT(preint, std::max(2.0 * post, 1e-4)) << name << " at rate " << rate;
    }
  }
};

// preint_texel_a: the opacity itself up to depth 9, then the depth, which the shaders'
// preint_entry_depth (its float inversion, written out here) gets back to 2e-3.
TEST(PreintTexels, OpacityUpToTheKneeThenTheDepth) {
  for (const double depth : {0.0, 1e-4, 0.5, 4.0, 8.999}) {
    const auto alpha = static_cast<float>(-std::expm1(-depth));
    EXPECT_EQ(preint_texel_a(alpha, depth), alpha) << depth;
  }
  const auto knee = static_cast<float>(-std::expm1(-kPreintKneeDepth));
  float previous = preint_texel_a(knee, kPreintKneeDepth);
  EXPECT_EQ(previous, knee);
  for (double depth = 9.01; depth < 2000.0; depth *= 1.1) {
    const float a = preint_texel_a(1.f, depth);
    EXPECT_GT(a, previous) << depth;
    previous = a;
    const double back = kPreintKneeDepth + double(a - knee) * std::exp(kPreintKneeDepth);
    EXPECT_NEAR(back, depth, 2e-3 * std::max(1.0, depth / 1000.0)) << depth;
  }
}

CameraSpec orbit(double azimuth_deg, double elevation_deg) {
  CameraSpec c;
  c.azimuth_deg = azimuth_deg;
  c.elevation_deg = elevation_deg;
  return c;
}

// alpha 1 for l0 everywhere (extinction capped at -ln(1e-6) / l0): a slab of the spacing has
// optical depth 27.6 (rate 0.5) or 55 (0.25), its opacity 1 in float.
TEST_F(PreintSilhouettes, ConstantVolumeWithAnOpaqueTf) {
  const ScalarField field = test::homogeneous_field({24, 24, 24}, 0.5);
  const TfTable1D tf = test::constant_tf(1.f, {0.8f, 0.6f, 0.4f}, 1.0, 16);
  expect_preint_as_close_as_post({.volume = &field, .tf_1d = &tf}, orbit(45.0, 35.26), "constant, diagonal");
  expect_preint_as_close_as_post({.volume = &field, .tf_1d = &tf}, orbit(30.0, 20.0), "constant, oblique");
}

// The blob through a ramp TF that turns opaque: silhouettes of the opaque core too.
TEST_F(PreintSilhouettes, BlobWithARampToOpaque) {
  const ScalarField field = test::blob_field(32);
  const TfTable1D tf = test::ramp_tf(0.2, 0.5, 1.f);
  expect_preint_as_close_as_post({.volume = &field, .tf_1d = &tf}, orbit(45.0, 35.26), "blob, diagonal");
}

// The nucleon (41^3, real data) through a TF opaque everywhere, seen along its diagonal.
TEST_F(PreintSilhouettes, NucleonWithAnOpaqueTf) {
  TFWB_REQUIRE_SHARED_DATA();
  const Volume volume = load_volume((test::shared_data_dir() / "nucleon" / "nucleon.nrrd").string());
  const ScalarField field = ScalarField::from_volume(volume, volume.default_window());
  const TfTable1D tf = test::constant_tf(1.f, {0.8f, 0.6f, 0.4f}, 1.0, 256);
  expect_preint_as_close_as_post({.volume = &field, .tf_1d = &tf}, orbit(45.0, 35.26), "nucleon, diagonal");
}

// A thin volume (32 x 32 x 2) rotated against the view: nearly every ray is a silhouette's.
TEST_F(PreintSilhouettes, ThinRotatedVolume) {
  const ScalarField field = test::homogeneous_field({32, 32, 2}, 0.5);
  const TfTable1D tf = test::constant_tf(1.f, {0.3f, 0.6f, 0.9f}, 1.0, 16);
  expect_preint_as_close_as_post({.volume = &field, .tf_1d = &tf}, orbit(30.0, 50.0), "thin, rotated");
}

// A texture without depths (built by hand, alpha only) takes them from alpha, clamped as the
// TF's opacities are: for a translucent TF the same image as with the table's own depths.
// Depths of the wrong count are refused.
TEST_F(PreintSilhouettes, DepthsMissingOrOfTheWrongCount) {
  const ScalarField field = test::blob_field(24);
  const TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  FrameSettings s;
  s.mode = RenderMode::Preint;
  s.width = s.height = 48;
  s.slices_per_voxel = 0.5;
  const double length = slice_spacing_mm(s, field.extent_mm(), field.spacing_mm);
  const PreintegrationTexture table = PreintegrationTexture::from_table(build_preintegration_table(tf, length));
  ASSERT_EQ(table.depth.size(), table.rgba.size() / 4);
  PreintegrationTexture alpha_only = table;
  alpha_only.depth.clear();
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &field, .tf_1d = &tf, .preintegration = &table}, s);
  const RgbaImage with_depths = renderer.render(s);
  renderer.set_preintegration(alpha_only);
  EXPECT_LT(compare_images(renderer.render(s), with_depths).max_abs, 1e-5);
  PreintegrationTexture broken = table;
  broken.depth.pop_back();
  try {
    renderer.set_preintegration(broken);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("optical depths"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tfwb
