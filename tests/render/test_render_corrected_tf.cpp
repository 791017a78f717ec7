// Interior post slabs reading their opacity already corrected to the slab length
// (FrameSettings::corrected_tf_table, classify/tf/corrected_tf_table.h): the image stays within
// what the table's tolerance allows of correcting every fragment, and as close to the
// reference; the table follows TF and rate changes; frames and TFs it does not fit correct per
// fragment.
#include <gtest/gtest.h>

#include <string>

#include "classify/preintegration/preintegration_table.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class CorrectedTfRender : public test::GlContextTest {};

// The blob of 64^3 with its gradients.
struct Blob : test::GradientBlob {
  Blob() : GradientBlob(64) {}
};

// A steep opacity ramp (0 -> 0.9 over 10 % of s): correction bends it most.
const TfTable1D kSteep = test::ramp_tf(0.45, 0.55, 0.9f);

FrameSettings view(double rate, bool shading, bool corrected) {
  FrameSettings s = test::oblique_view(RenderMode::Post, shading, rate);
  s.skipping = EmptySpaceSkipping::On;  // the three passes
  s.corrected_tf_table = corrected;
  return s;
}

struct Pair {
  RgbaImage table, per_fragment;
  FrameInfo info;
};
Pair draw_both(SliceRenderer& renderer, double rate, bool shading) {
  Pair p;
  p.info = renderer.draw(view(rate, shading, true));
  p.table = renderer.read();
  EXPECT_EQ(renderer.draw(view(rate, shading, false)).corrected_tf_entries, 0u);
  p.per_fragment = renderer.read();
  return p;
}

// Each sample's opacity is within the table's tolerance of the model's (nearest reads: 1e-3
// at D >= l0, falling as (D / l0)^3 below; interpolated: 1e-5) and, read nearest, its colour
// premultiplied within it too; a pixel changes by at most |c_k - C_behind| <= 1 times the two
// in full per sample, plus float rounding: the worst case. On this scene the images differ by
// 1.1e-3 to 2.1e-3 at most read nearest (the steep ramp's pixels; half a level of 8 bits), by
// 2e-6 to 7e-6 interpolated; a table on the TF's own nodes (correcting the nodes only, R = 1)
// differs by 1.6e-4 to 2.9e-4.
double worst_case(const FrameInfo& info) {
  const double per_sample = info.corrected_tf_nearest ? 2e-3 : 1e-5;
  return 2e-5 + per_sample * info.slice_count * info.samples_per_slab;
}
double observed(const FrameInfo& info) { return info.corrected_tf_nearest ? 3e-3 : 3e-5; }

TEST_F(CorrectedTfRender, StaysWithinTheTablesToleranceOfCorrectingEveryFragment) {
  const Blob b;
  SliceRenderer renderer(context());
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &kSteep}, view(1.0, true, true));
  for (const double rate : {0.6, 1.0, 1.7, 2.0})
    for (const bool shading : {false, true}) {
      const Pair p = draw_both(renderer, rate, shading);
      ASSERT_TRUE(p.info.interior_slab_passes);
      ASSERT_GT(p.info.corrected_tf_entries, 0u) << rate;
      const double r = p.info.slice_spacing_mm / kSteep.l0;  // orthographic, unlit: D = spacing
      // Nearest at 0.6 and 1 slices per voxel; at 1.7 and 2 the nearest read's tolerance, fallen
      // with (D / l0)^3, would need more than 16384 entries on this ramp: interpolated.
      EXPECT_EQ(p.info.corrected_tf_nearest, rate < 1.5) << "rate " << rate;
      EXPECT_GT(p.info.corrected_tf_entries, 2 * kSteep.size()) << "r = " << r;  // at D = l0 for the colours
      const ImageError d = compare_images(p.table, p.per_fragment);
      EXPECT_LT(d.max_abs, worst_case(p.info)) << "rate " << rate << (shading ? " shaded" : "");
      EXPECT_LT(d.max_abs, observed(p.info)) << "rate " << rate << (shading ? " shaded" : "");
      EXPECT_GT(d.max_abs, p.info.corrected_tf_nearest ? 1e-4 : 0.0) << "the table must be what the interior read";
    }
  // Against the reference, the two are equally close.
  for (const double rate : {0.6, 2.0}) {
    const FrameSettings s = view(rate, false, true);
    const RgbaImage reference = render_reference({.volume = &b.field, .tf_1d = &kSteep}, s);
    const Pair p = draw_both(renderer, rate, false);
    const double with = compare_images(p.table, reference).rmse, without = compare_images(p.per_fragment, reference).rmse;
    EXPECT_NEAR(with, without, 1e-5 + 0.01 * without) << "rate " << rate;
  }
}

// The table is kept by what it depends on: the TF and the slab length.
TEST_F(CorrectedTfRender, FollowsTfAndRateChanges) {
  const Blob b;
  const TfTable1D other = test::ramp_tf(0.2, 0.35, 0.7f);
  SliceRenderer kept(context());
  load_scene(kept, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &kSteep}, view(0.6, false, true));
  kept.draw(view(0.6, false, true));  // builds kSteep's table for rate 0.6
  const auto fresh = [&](const TfTable1D& tf, double rate) {
    SliceRenderer renderer(context());
    load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &tf}, view(rate, false, true));
    renderer.draw(view(rate, false, true));
    return renderer.read();
  };
  kept.set_transfer_function(other);
  EXPECT_GT(kept.draw(view(0.6, false, true)).corrected_tf_entries, 0u);
  EXPECT_EQ(compare_images(kept.read(), fresh(other, 0.6)).max_abs, 0.0) << "after a TF change";
  EXPECT_GT(kept.draw(view(1.7, false, true)).corrected_tf_entries, 0u);
  EXPECT_EQ(compare_images(kept.read(), fresh(other, 1.7)).max_abs, 0.0) << "after a rate change";
  kept.set_transfer_function(kSteep);
  kept.draw(view(1.7, false, true));
  EXPECT_EQ(compare_images(kept.read(), fresh(kSteep, 1.7)).max_abs, 0.0) << "back to the first TF";
}

TEST_F(CorrectedTfRender, FramesAndTfsItDoesNotFitCorrectEveryFragment) {
  const Blob b;
  SliceRenderer renderer(context());
  // An opacity ramp into 1 at thin slabs would need a grid far finer than the renderer takes.
  const TfTable1D opaque = test::ramp_tf(0.3, 0.6, 1.0f);
  load_scene(renderer, {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &opaque}, view(2.0, false, true));
  FrameInfo info = renderer.draw(view(2.0, false, true));
  EXPECT_TRUE(info.interior_slab_passes);
  EXPECT_EQ(info.corrected_tf_entries, 0u);
  const RgbaImage refused = renderer.read();
  renderer.draw(view(2.0, false, false));
  EXPECT_EQ(compare_images(refused, renderer.read()).max_abs, 0.0);
  // At D = 3 l0 the same ramp is flat enough near 1.
  EXPECT_GT(renderer.draw(view(1.0 / 3.0, false, true)).corrected_tf_entries, 0u);

  renderer.set_transfer_function(kSteep);
  FrameSettings perspective = view(0.6, false, true);
  perspective.camera.projection = Projection::Perspective;
  EXPECT_EQ(renderer.draw(perspective).corrected_tf_entries, 0u);  // no interior slabs
  FrameSettings preint = view(0.6, false, true);
  preint.mode = RenderMode::Preint;
  renderer.set_preintegration(PreintegrationTexture::from_table(
      build_preintegration_table(kSteep, slice_spacing_mm(preint, b.field.extent_mm(), b.field.spacing_mm))));
  EXPECT_EQ(renderer.draw(preint).corrected_tf_entries, 0u);  // its table is corrected already
  const TfTable2D two_d = test::boundary_tf_2d(128, 32, 0.5f);
  renderer.set_gradients(b.gradients);
  renderer.set_transfer_function(two_d);
  info = renderer.draw(view(0.6, false, true));
  EXPECT_TRUE(info.interior_slab_passes);
  EXPECT_EQ(info.corrected_tf_entries, 0u);  // 1D TFs only
}

// With every brick visible, `auto` still draws the visible box in the three passes for
// unshaded post with a 1D TF (the corrected table makes them pay), not without the table or for
// shaded post; the image is that of whole slices.
TEST_F(CorrectedTfRender, AutoSkippingTakesThePassesForUnshadedPostWithEveryBrickVisible) {
  const ScalarField field = test::homogeneous_field({24, 20, 28}, 0.5);
  const TfTable1D tf = test::ramp_tf(0.3, 0.7, 0.4f, 64);
  SliceRenderer renderer(context());
  FrameSettings s = test::oblique_view(RenderMode::Post, false, 0.8);
  load_scene(renderer, {.volume = &field, .tf_1d = &tf}, s);
  const FrameInfo automatic = renderer.draw(s);
  EXPECT_EQ(automatic.visible_brick_fraction, 1.0);
  EXPECT_TRUE(automatic.skipped_empty_space);
  EXPECT_TRUE(automatic.interior_slab_passes);
  EXPECT_GT(automatic.corrected_tf_entries, 0u);
  const RgbaImage passes = renderer.read();
  s.skipping = EmptySpaceSkipping::Off;
  EXPECT_FALSE(renderer.draw(s).skipped_empty_space);
  EXPECT_LT(compare_images(passes, renderer.read()).max_abs, 3e-5);

  FrameSettings other = test::oblique_view(RenderMode::Post, false, 0.8);
  other.corrected_tf_table = false;
  EXPECT_FALSE(renderer.draw(other).skipped_empty_space);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, std::vector<std::array<float, 3>>(field.s.size()), 0.05);
  renderer.set_gradients(gradients);
  EXPECT_FALSE(renderer.draw(test::oblique_view(RenderMode::Post, true, 0.8)).skipped_empty_space);
}

}  // namespace
}  // namespace tfwb
