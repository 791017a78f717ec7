// Empty-space skipping with the cubic filters (classify/analysis/cubic_brick_ranges.h): a frame
// drawn over the visible bricks equals the frame over whole slices, to float rounding, for the
// B-spline and Catmull-Rom, post and preint, 1D and 2D TFs, shaded and unshaded, on a volume
// whose TF leaves most bricks empty; a TF that only the filters' overshoot past the voxels'
// values reaches is drawn the same way too; the frames skip (fewer bricks than the whole); and
// the renderer's cache has a cubic's bricks only where it has that filter's taps' ranges.
#include <gtest/gtest.h>

#include <cstdio>
#include <optional>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/skipping_cache.h"
#include "render/slicer/slice_renderer.h"
#include "support/blurred_sphere.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"
#include "support/skipping_difference.h"

namespace tfwb {
namespace {

class CubicSkipping : public test::GlContextTest {};

// The cache finds a cubic's bricks only from its taps' ranges: Catmull-Rom's gathered with the
// volume (a halo of 2), the B-spline's from its coefficients, kept while the dims stay.
TEST(CubicSkippingCache, ACubicsBricksNeedItsTapsRanges) {
  const ScalarField field = test::blob_field(40);
  const ScalarField coefficients = field.bspline_coefficients();
  const auto slab_ranges = [](const ScalarField& f, std::size_t halo) {
    SlabRanges r(f.dims, 16, halo);
    r.add(0, f.dims[2], f.s);
    return r;
  };
  SkippingCache cache;
  cache.set_tf_opacity(opacity_mask(test::sparse_peak_tf(0.55, 0.04, 0.6f, 256)));
  cache.set_volume(field.spacing_mm, slab_ranges(field, 1));
  EXPECT_NE(cache.occupancy_for(RenderMode::Post, {}), nullptr);
  EXPECT_EQ(cache.occupancy_for(RenderMode::Post, {}, ReconstructionFilter::CatmullRom), nullptr);
  EXPECT_EQ(cache.occupancy_for(RenderMode::Post, {}, ReconstructionFilter::BSpline), nullptr);
  cache.set_volume(field.spacing_mm, slab_ranges(field, 2));
  EXPECT_NE(cache.occupancy_for(RenderMode::Post, {}, ReconstructionFilter::CatmullRom), nullptr);
  cache.set_bspline_coefficients(coefficients.dims, coefficients.s);
  const SkippingCache::Occupancy* o = cache.occupancy_for(RenderMode::Post, {}, ReconstructionFilter::BSpline);
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->filter, ReconstructionFilter::BSpline);
  EXPECT_GT(o->visible_fraction, 0.0);
  EXPECT_LT(o->visible_fraction, 1.0);
  cache.set_volume(field.spacing_mm, slab_ranges(field, 2));  // the same dims: the coefficients stay
  EXPECT_NE(cache.occupancy_for(RenderMode::Post, {}, ReconstructionFilter::BSpline), nullptr);
  const ScalarField other = test::blob_field(24);
  cache.set_volume(other.spacing_mm, slab_ranges(other, 2));  // another grid: they are gone
  EXPECT_EQ(cache.occupancy_for(RenderMode::Post, {}, ReconstructionFilter::BSpline), nullptr);
  EXPECT_NE(cache.occupancy_for(RenderMode::Post, {}, ReconstructionFilter::CatmullRom), nullptr);
}

// A blob of 64^3 seen through TFs of one narrow shell of its values: the blob's core and the
// space around it are empty. Its gradients are the shader's (the cubics' derivative).
struct ShellScene {
  ScalarField field = test::blob_field(64);
  ScalarField coefficients = field.bspline_coefficients();
  ShaderGradients shader{.g_max = 0.05, .data_per_s = 1.0};
  TfTable1D tf = test::sparse_peak_tf(0.55, 0.04, 0.6f, 256);
  TfTable2D tf_2d = test::boundary_band_tf_2d(128, 32, 0.5f, 0.08);
  SceneData with(bool two_d) const {
    return {.volume = &field, .shader_gradients = &shader, .tf_1d = two_d ? nullptr : &tf,
            .tf_2d = two_d ? &tf_2d : nullptr, .bspline_coefficients = &coefficients};
  }
};

FrameSettings view(ReconstructionFilter filter, RenderMode mode, bool shading) {
  FrameSettings s = test::oblique_view(mode, shading);
  s.width = 64;
  s.height = 56;
  s.filter = filter;
  return s;
}

// Float rounding of the same slabs drawn from other polygons (test_render_skipping.cpp).
constexpr double kSameImage = 2e-5;

TEST_F(CubicSkipping, ImagesEqualWholeSlicesInPostAndPreintWith1DAnd2DTfs) {
  const ShellScene sc;
  for (ReconstructionFilter filter : {ReconstructionFilter::BSpline, ReconstructionFilter::CatmullRom})
    for (RenderMode mode : {RenderMode::Post, RenderMode::Preint})
      for (bool two_d : {false, true})
        for (bool shading : {false, true}) {
          const FrameSettings s = view(filter, mode, shading);
          SceneData scene = sc.with(two_d);
          std::optional<PreintegrationTexture> table;
          if (mode == RenderMode::Preint) {
            const double length = slice_spacing_mm(s, sc.field.extent_mm(), sc.field.spacing_mm);
            table = two_d ? PreintegrationTexture::from_table(build_preintegration_table_2d(sc.tf_2d, length, 16))
                          : PreintegrationTexture::from_table(build_preintegration_table(sc.tf, length));
            scene.preintegration = &*table;
          }
          // A 2D table is steep in s: the fragments' last float bits count double there
          // (test_render_skipping.cpp).
          const double limit = two_d && mode == RenderMode::Preint ? 2 * kSameImage : kSameImage;
          EXPECT_LT(test::skipping_difference(context(), scene, s), limit)
              << filter_name(filter) << " " << mode_name(mode) << (two_d ? " 2D" : " 1D") << (shading ? " shaded" : "");
        }
}

// A sharp sphere of s = 0.6 in s = 0.2 and a TF opaque only above every voxel's value: only the
// cubics' ringing past their taps (Catmull-Rom's overshoot of the voxels, the B-spline's of
// the voxels through its coefficients) shows, so bricks with the voxels' ranges would draw
// nothing; the filters' own draw the same image as whole slices.
TEST_F(CubicSkipping, WhatOnlyTheFiltersOvershootReachesIsDrawn) {
  // Bricks of 16 voxels and their halo of 2 wholly inside (the middle one) or outside (the corners).
  test::BlurredSphere sphere{.dims = {80, 80, 80}, .radius_mm = 22.0, .sigma_mm = 0.3, .inside = 0.6, .outside = 0.2};
  const Volume volume = sphere.make();
  const ScalarField field = ScalarField::from_volume(volume, ValueWindow{0.0, 1.0});
  const ScalarField coefficients = field.bspline_coefficients();
  float highest = 0.f;
  for (float s : field.s) highest = std::max(highest, s);
  // Rising from 0 just above them (a step would turn the fragments' float rounding on the
  // sharp edge into visible differences).
  const TfTable1D tf = test::ramp_tf(highest + 0.004, highest + 0.04, 0.9f);
  const SceneData scene{.volume = &field, .tf_1d = &tf, .bspline_coefficients = &coefficients};
  for (ReconstructionFilter filter : {ReconstructionFilter::BSpline, ReconstructionFilter::CatmullRom}) {
    const FrameSettings s = view(filter, RenderMode::Post, false);
    // The edge is a fifth of a voxel wide: the fragments' float rounding of positions, over other
    // polygons, changes s there by up to 5e-5 of the image (a missing brick: 0.77, Catmull-Rom
    // with the voxels' range).
    EXPECT_LT(test::skipping_difference(context(), scene, s), 5 * kSameImage) << filter_name(filter);
  }
}

TEST_F(CubicSkipping, AutoSkipsSparseTfsWithEitherCubic) {
  const ShellScene sc;
  for (ReconstructionFilter filter : {ReconstructionFilter::BSpline, ReconstructionFilter::CatmullRom}) {
    const FrameSettings s = view(filter, RenderMode::Post, true);
    SliceRenderer renderer(context());
    load_scene(renderer, sc.with(false), s);
    const FrameInfo info = renderer.draw(s);  // skipping Auto
    std::printf("  %s: visible bricks %.2f\n", filter_name(filter), info.visible_brick_fraction);
    EXPECT_TRUE(info.skipped_empty_space) << filter_name(filter);
    EXPECT_LT(info.visible_brick_fraction, 0.9);
    // A TF visible everywhere leaves every brick visible: whole slices.
    renderer.set_transfer_function(test::constant_tf(0.05f, {1.f, 1.f, 1.f}, 1.0, 256));
    const FrameInfo dense = renderer.draw(s);
    EXPECT_FALSE(dense.skipped_empty_space);
    EXPECT_DOUBLE_EQ(dense.visible_brick_fraction, 1.0);
  }
}

}  // namespace
}  // namespace tfwb
