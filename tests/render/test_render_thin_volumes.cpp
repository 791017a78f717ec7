// Volumes thinner along the view than the slice spacing (32 x 32 x 1 at 0.5 slices per voxel,
// 32 x 32 x 2 at 0.25): one slab must still cover the box, as long as what each ray crosses,
// so post and preint match the CPU reference seen along z and along a diagonal.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include "classify/preintegration/preintegration_table.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_geometry.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_scene_image.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class ThinVolumeRender : public test::GlContextTest {
 protected:
  // The slice renderer's image, with preint's table built for the frame's slab length.
  static RgbaImage render(SceneData scene, const FrameSettings& settings) {
    return test::render_scene_image(context(), scene, settings);
  }
};

// nx x ny x nz voxels with s rising along x and y (the same on every z layer), 1 mm apart.
ScalarField thin_ramp(std::size_t nz) {
  ScalarField f = test::homogeneous_field({32, 32, nz}, 0.0);
  for (std::size_t z = 0; z < nz; ++z)
    for (std::size_t y = 0; y < 32; ++y)
      for (std::size_t x = 0; x < 32; ++x) f.s[x + 32 * (y + 32 * z)] = static_cast<float>((x + y) / 62.0);
  return f;
}

FrameSettings view(const CameraSpec& camera, RenderMode mode, double rate) {
  FrameSettings s;
  s.camera = camera;
  s.width = s.height = 48;
  s.mode = mode;
  s.slices_per_voxel = rate;
  return s;
}

CameraSpec diagonal() {
  CameraSpec c;
  c.azimuth_deg = 45.0;
  c.elevation_deg = 35.26;
  return c;
}

double max_alpha(const RgbaImage& image) {
  double m = 0.0;
  for (std::size_t i = 3; i < image.pixels.size(); i += 4) m = std::max(m, double(image.pixels[i]));
  return m;
}

TEST(ThinVolumeSlices, ABoxNoDeeperThanHalfASpacingGetsOneSliceAtItsMiddle) {
  for (const double depth : {1.0, 0.5, 1e-3}) {
    const SliceStack stack = view_aligned_slices({32.0, 32.0, depth}, {0.0, 0.0, 1.0}, 2.0);
    ASSERT_EQ(stack.depths.size(), 1u) << depth;
    EXPECT_EQ(stack.depths[0], 0.0);
    EXPECT_EQ(stack.polygons[0].size(), 4u);
  }
  // Just deeper than half a spacing: the regular slice at d_min + spacing / 2.
  const SliceStack regular = view_aligned_slices({32.0, 32.0, 1.5}, {0.0, 0.0, 1.0}, 2.0);
  ASSERT_EQ(regular.depths.size(), 1u);
  EXPECT_DOUBLE_EQ(regular.depths[0], 0.25);
}

// Seen along z each ray crosses the whole thickness: the opacity of nz mm; along a diagonal the
// image matches the reference as closely as VolumeOneVoxelThick's (test_render_degenerate.cpp).
TEST_F(ThinVolumeRender, ThinnerThanTheSpacingMatchesTheReference) {
  const TfTable1D tf = test::ramp_tf(0.1, 0.9, 0.6);
  for (const auto& [nz, rate] : {std::pair<std::size_t, double>{1, 0.5}, {2, 0.25}, {1, 0.25}}) {
    const ScalarField field = thin_ramp(nz);
    const SceneData scene{.volume = &field, .tf_1d = &tf};
    for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint})
      for (const auto& [name, camera] : {std::pair<const char*, CameraSpec>{"-z", *axis_view("-z")}, {"diagonal", diagonal()}}) {
        SCOPED_TRACE(std::to_string(nz) + " voxels thick at rate " + std::to_string(rate) + ", " + mode_name(mode) +
                     ", view " + name);
        const FrameSettings s = view(camera, mode, rate);
        const RgbaImage image = render(scene, s);
        const RgbaImage reference = render_reference(scene, s);
        EXPECT_GT(max_alpha(reference), 0.2);
        EXPECT_GT(max_alpha(image), 0.5 * max_alpha(reference)) << "drawn empty";
        const ImageError e = compare_images(image, reference);
        // Along z the field is constant along each ray: exact but for float rounding. The
        // diagonal view is sampled at the rate's spacing (the midpoint rule's error).
        EXPECT_LT(e.rmse, std::string(name) == "-z" ? 1e-5 : rate < 0.5 ? 2e-3 : 1e-3);
        std::printf("  %zu voxels, rate %.2f, %s, %s: RMSE %.3g, max abs %.3g\n", nz, rate, mode_name(mode), name, e.rmse,
                    e.max_abs);
      }
  }
}

// A homogeneous 32 x 32 x 1 slab seen along z at rates below 1: the opacity of 1 mm exactly.
TEST_F(ThinVolumeRender, HomogeneousSlabKeepsItsOpacityAtLowRates) {
  const ScalarField slab = test::homogeneous_field({32, 32, 1}, 0.5);
  const TfTable1D tf = test::constant_tf(0.2f, {0.3f, 0.6f, 0.9f});
  for (const double rate : {0.5, 0.25})
    for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint}) {
      const RgbaImage image = render({.volume = &slab, .tf_1d = &tf}, view(*axis_view("-z"), mode, rate));
      EXPECT_NEAR(image.at(20, 24)[3], 0.2f, 1e-5f) << mode_name(mode) << " at rate " << rate;
      EXPECT_NEAR(image.at(20, 24)[2], 0.9f * 0.2f, 1e-5f) << mode_name(mode) << " at rate " << rate;
    }
}

// The one slice also under empty-space skipping (its passes and box polygons) and perspective
// (rays crossing the slab obliquely), 32 x 32 x 1 at 0.5 slices per voxel seen along z.
TEST_F(ThinVolumeRender, OneSliceWithSkippingAndPerspective) {
  const TfTable1D tf = test::ramp_tf(0.1, 0.9, 0.6);
  const ScalarField field = thin_ramp(1);
  const SceneData scene{.volume = &field, .tf_1d = &tf};
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint}) {
    FrameSettings skipping = view(*axis_view("-z"), mode, 0.5);
    skipping.skipping = EmptySpaceSkipping::On;
    FrameSettings perspective = view(*axis_view("-z"), mode, 0.5);
    perspective.camera.projection = Projection::Perspective;
    for (const auto& [name, s] : {std::pair<const char*, FrameSettings>{"skipping", skipping}, {"perspective", perspective}}) {
      const RgbaImage reference = render_reference(scene, s);
      const RgbaImage image = render(scene, s);
      EXPECT_GT(max_alpha(image), 0.5 * max_alpha(reference)) << name << ", " << mode_name(mode) << ": drawn empty";
      EXPECT_LT(compare_images(image, reference).rmse, 1e-4) << name << ", " << mode_name(mode);
    }
  }
}

}  // namespace
}  // namespace tfwb
