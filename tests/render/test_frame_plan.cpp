// The frame plan without GL: which compositor, skipping, slab passes, corrected-table read,
// samples per slab and shader switches a frame gets, and what it refuses, as SliceRenderer::draw
// chose them inline before.
#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "render/slicer/frame_plan.h"

namespace tfwb {
namespace {

// A 32^3 volume of 1 mm voxels with a 1D TF, gradients and pre-classified voxels loaded.
LoadedScene loaded_1d() {
  LoadedScene l;
  l.volume = true;
  l.dims = {32, 32, 32};
  l.tf = true;
  l.gradients = true;
  return l;
}

// Lookups that answer `fraction` of the bricks visible and a corrected table of `entries`,
// counting how often each is asked (and the filter the bricks were last asked for).
struct Lookups {
  std::optional<double> fraction = 1.0;
  CorrectedTfTableChoice table{.entries = 4096, .nearest = true};
  int fraction_calls = 0, table_calls = 0;
  std::optional<ReconstructionFilter> asked_filter;
  PlanLookups get() {
    return {.visible_brick_fraction =
                [this](RenderMode, ReconstructionFilter filter) {
                  ++fraction_calls;
                  asked_filter = filter;
                  return fraction;
                },
            .corrected_tf_table = [this](double) { ++table_calls; return table; }};
  }
};

FramePlan plan(const FrameSettings& s, const LoadedScene& l, Lookups& lookups) { return plan_frame(s, l, lookups.get()); }

bool has(const std::vector<std::string>& defines, const std::string& d) {
  return std::find(defines.begin(), defines.end(), d) != defines.end();
}

TEST(FramePlan, UnlitFramesCompositeBackToFrontAndEarlyTerminationFrontToBack) {
  Lookups lookups;
  FrameSettings s;
  EXPECT_EQ(plan(s, loaded_1d(), lookups).compositor, Compositor::BackToFront);
  s.early_termination.enabled = true;
  const FramePlan p = plan(s, loaded_1d(), lookups);
  EXPECT_EQ(p.compositor, Compositor::FrontToBack);
  EXPECT_TRUE(p.variant.slice_depth_order);  // each slice at its own depth
  // MIP and iso do not classify: early termination leaves them back to front.
  s.mode = RenderMode::Mip;
  EXPECT_EQ(plan(s, loaded_1d(), lookups).compositor, Compositor::BackToFront);
  s.mode = RenderMode::Iso;
  EXPECT_EQ(plan(s, loaded_1d(), lookups).compositor, Compositor::BackToFront);
}

TEST(FramePlan, ShadowsAndTranslucencyTakeTheHalfAngleCompositor) {
  Lookups lookups;
  FrameSettings s;
  s.global_light.model = LightingModel::Shadows;
  s.early_termination.enabled = true;  // ignored when lit
  FramePlan p = plan(s, loaded_1d(), lookups);
  EXPECT_EQ(p.compositor, Compositor::HalfAngle);
  EXPECT_TRUE(p.lit);
  ASSERT_TRUE(p.half_angle.has_value());
  EXPECT_EQ(p.light_buffer_count, 1u);
  EXPECT_GT(p.light_buffer_size, 0);
  EXPECT_FALSE(p.skip_empty_space);
  EXPECT_FALSE(p.slab_passes);
  EXPECT_EQ(p.samples_per_slab, 1);  // lit frames take one sample per slab
  EXPECT_TRUE(p.variant.eye_lit);
  EXPECT_TRUE(has(shader_defines(p.variant, ShaderPass::Eye), "EYE_LIT"));
  EXPECT_STREQ(fragment_shader(ShaderPass::Light), "slice_light.frag");
  EXPECT_STREQ(fragment_shader(ShaderPass::LightInit), "slice_light_init.frag");
  EXPECT_STREQ(fragment_shader(ShaderPass::SlabInterior), "slice_eye.frag");
  EXPECT_FALSE(has(shader_defines(p.variant, ShaderPass::Light), "EYE_LIT"));
  EXPECT_EQ(lookups.fraction_calls, 0);  // no skipping asked for
  s.global_light.model = LightingModel::Translucent;
  p = plan(s, loaded_1d(), lookups);
  EXPECT_EQ(p.light_buffer_count, 2u);
  EXPECT_TRUE(has(shader_defines(p.variant, ShaderPass::LightInit), "TRANSLUCENT"));
  // The axis lies between the light and the view: the slice spacing shrinks by cos(theta / 2).
  EXPECT_LE(p.slice_spacing_mm, p.view_spacing_mm);
}

TEST(FramePlan, MipAndIsoAreNeverLitAndNeedTheirData) {
  Lookups lookups;
  FrameSettings s;
  s.mode = RenderMode::Mip;
  s.global_light.model = LightingModel::Shadows;
  EXPECT_THROW(plan(s, loaded_1d(), lookups), std::invalid_argument);
  s.global_light.model = LightingModel::None;
  const FramePlan mip = plan(s, loaded_1d(), lookups);
  EXPECT_FALSE(mip.lit);
  EXPECT_FALSE(mip.variant.eye_lit);
  EXPECT_FALSE(mip.variant.shading);
  EXPECT_EQ(mip.samples_per_slab, 1);
  EXPECT_FALSE(mip.skip_empty_space);  // only classifying modes skip
  s.mode = RenderMode::Iso;
  LoadedScene no_gradients = loaded_1d();
  no_gradients.gradients = false;
  EXPECT_THROW(plan(s, no_gradients, lookups), std::invalid_argument);
  EXPECT_TRUE(plan(s, loaded_1d(), lookups).variant.needs_gradient);
}

TEST(FramePlan, RefusesWhatTheLoadedSceneCannotServe) {
  Lookups lookups;
  FrameSettings s;
  EXPECT_THROW(plan(s, LoadedScene{}, lookups), std::invalid_argument);  // no volume
  LoadedScene l = loaded_1d();
  l.tf = false;
  EXPECT_THROW(plan(s, l, lookups), std::invalid_argument);
  s.mode = RenderMode::Preclass;
  EXPECT_NO_THROW(plan(s, loaded_1d(), lookups)) << "preclass classifies the voxels in the shader: nothing more to load";
  s.mode = RenderMode::Preint;
  EXPECT_THROW(plan(s, loaded_1d(), lookups), std::invalid_argument);  // no table
  l = loaded_1d();
  l.preint = true;
  l.preint_size = 64;
  l.preint_gradient_bins = 1;
  l.preint_length_mm = 0.5;  // the samples are 1 mm apart
  s.samples_per_slab = 1;
  EXPECT_THROW(plan(s, l, lookups), std::invalid_argument);
  l.preint_length_mm = 1.0;
  EXPECT_NO_THROW(plan(s, l, lookups));
  l.preint_gradient_bins = 4;  // a table for a 2D TF
  EXPECT_THROW(plan(s, l, lookups), std::invalid_argument);
  s.mode = RenderMode::Post;
  s.early_termination = {.enabled = true, .opacity = 1.5, .check_every_samples = 16};
  EXPECT_THROW(plan(s, loaded_1d(), lookups), std::invalid_argument);
}

TEST(FramePlan, SkippingAutoRule) {
  FrameSettings s;
  s.shading = true;  // shaded: no corrected-table exception
  Lookups lookups;
  lookups.fraction = 0.95;
  EXPECT_FALSE(plan(s, loaded_1d(), lookups).skip_empty_space);  // above 90 % visible
  lookups.fraction = 0.9;
  FramePlan p = plan(s, loaded_1d(), lookups);
  EXPECT_TRUE(p.skip_empty_space);
  EXPECT_DOUBLE_EQ(p.visible_brick_fraction, 0.9);
  EXPECT_TRUE(p.variant.slice_depth_order);
  s.skipping = EmptySpaceSkipping::On;
  lookups.fraction = 1.0;
  EXPECT_TRUE(plan(s, loaded_1d(), lookups).skip_empty_space);
  s.skipping = EmptySpaceSkipping::Off;
  lookups.fraction_calls = 0;
  EXPECT_FALSE(plan(s, loaded_1d(), lookups).skip_empty_space);
  EXPECT_EQ(lookups.fraction_calls, 0);
  // Unshaded post with a 1D TF whose corrected table fits: skipping even with every brick visible.
  s.skipping = EmptySpaceSkipping::Auto;
  s.shading = false;
  p = plan(s, loaded_1d(), lookups);
  EXPECT_TRUE(p.skip_empty_space);
  EXPECT_TRUE(p.slab_passes);
  EXPECT_TRUE(p.ring_faces);  // every brick visible: rings from the box's faces
  lookups.table.entries = 0;  // no table within its limits
  EXPECT_FALSE(plan(s, loaded_1d(), lookups).skip_empty_space);
  // No occupancy (a 2D TF without the bricks' gradient ranges): no skipping.
  lookups.fraction = std::nullopt;
  s.skipping = EmptySpaceSkipping::On;
  EXPECT_FALSE(plan(s, loaded_1d(), lookups).skip_empty_space);
}

// Cubic frames skip as trilinear ones do, over the bricks of their own filter (whose ranges
// bound what it returns); preclass interpolates the classified voxels, whatever the filter.
TEST(FramePlan, CubicFramesSkipOverTheirFiltersBricks) {
  LoadedScene l = loaded_1d();
  l.gradients = false;
  l.shader_gradients = true;  // the cubics' gradients are their derivative
  l.bspline_coefficients = true;
  Lookups lookups;
  lookups.fraction = 0.4;
  for (ReconstructionFilter filter : {ReconstructionFilter::BSpline, ReconstructionFilter::CatmullRom})
    for (bool shading : {false, true}) {
      FrameSettings s;
      s.filter = filter;
      s.shading = shading;
      const FramePlan p = plan(s, l, lookups);
      EXPECT_TRUE(p.skip_empty_space) << filter_name(filter);
      EXPECT_DOUBLE_EQ(p.visible_brick_fraction, 0.4);
      EXPECT_EQ(lookups.asked_filter, filter);
      EXPECT_EQ(p.variant.filter, filter);
      EXPECT_TRUE(p.variant.slice_depth_order);
    }
  FrameSettings preclass;
  preclass.mode = RenderMode::Preclass;
  preclass.filter = ReconstructionFilter::CatmullRom;
  EXPECT_TRUE(plan(preclass, l, lookups).skip_empty_space);
  EXPECT_EQ(lookups.asked_filter, ReconstructionFilter::Trilinear);
  // No bricks for the filter (none found): whole slices.
  lookups.fraction = std::nullopt;
  FrameSettings cubic;
  cubic.filter = ReconstructionFilter::BSpline;
  cubic.skipping = EmptySpaceSkipping::On;
  EXPECT_FALSE(plan(cubic, l, lookups).skip_empty_space);
}

TEST(FramePlan, SkippingNeedsTheEyeOutsideTheBox) {
  Lookups lookups;
  lookups.fraction = 0.5;
  FrameSettings s;
  s.camera.projection = Projection::Perspective;
  s.camera.eye_distance_mm = 2.0;  // inside the 32 mm box
  const FramePlan p = plan(s, loaded_1d(), lookups);
  EXPECT_TRUE(p.stack.last_is_frustum_section);
  EXPECT_FALSE(p.skip_empty_space);
  EXPECT_TRUE(p.variant.eye_perspective);
}

TEST(FramePlan, SlabPassesAndTheCorrectedTableRead) {
  Lookups lookups;
  lookups.fraction = 0.5;
  FrameSettings s;
  FramePlan p = plan(s, loaded_1d(), lookups);
  EXPECT_TRUE(p.slab_passes);
  EXPECT_FALSE(p.ring_faces);
  EXPECT_EQ(p.corrected_tf_entries, 4096u);
  EXPECT_EQ(p.interior_read, CorrectedTfRead::Nearest);
  const auto interior = shader_defines(p.variant, ShaderPass::SlabInterior);
  EXPECT_TRUE(has(interior, "SLAB_PASS SLAB_INTERIOR"));
  EXPECT_TRUE(has(interior, "CORRECTED_TF_READ CORRECTED_TF_NEAREST"));
  EXPECT_TRUE(has(shader_defines(p.variant, ShaderPass::SlabEntry), "CORRECTED_TF_READ CORRECTED_TF_NONE"));
  lookups.table.nearest = false;
  EXPECT_EQ(plan(s, loaded_1d(), lookups).interior_read, CorrectedTfRead::Interpolated);
  s.corrected_tf_table = false;
  p = plan(s, loaded_1d(), lookups);
  EXPECT_EQ(p.interior_read, CorrectedTfRead::PerFragment);
  EXPECT_EQ(p.corrected_tf_entries, 0u);
  EXPECT_TRUE(p.slab_passes);
  // A 2D TF: passes without the table.
  LoadedScene two_d = loaded_1d();
  two_d.tf_2d = true;
  s.corrected_tf_table = true;
  lookups.table_calls = 0;
  EXPECT_EQ(plan(s, two_d, lookups).interior_read, CorrectedTfRead::PerFragment);
  EXPECT_EQ(lookups.table_calls, 0);
  // No passes under perspective or with interior_slabs off.
  s.interior_slabs = false;
  EXPECT_FALSE(plan(s, loaded_1d(), lookups).slab_passes);
  s.interior_slabs = true;
  s.camera.projection = Projection::Perspective;
  p = plan(s, loaded_1d(), lookups);
  EXPECT_TRUE(p.skip_empty_space);
  EXPECT_FALSE(p.slab_passes);
}

TEST(FramePlan, SamplesPerSlab) {
  Lookups lookups;
  FrameSettings s;
  s.samples_per_slab = kAutomaticSamplesPerSlab;  // 32 samples over a depth of at least 32 mm: 2
  FramePlan p = plan(s, loaded_1d(), lookups);
  EXPECT_GE(p.samples_per_slab, 2);
  EXPECT_DOUBLE_EQ(p.view_spacing_mm, p.sample_spacing_mm * p.samples_per_slab);
  EXPECT_TRUE(has(shader_defines(p.variant, ShaderPass::Eye), "SLAB_SAMPLES " + std::to_string(p.samples_per_slab)));
  s.samples_per_slab = 3;
  p = plan(s, loaded_1d(), lookups);
  EXPECT_EQ(p.samples_per_slab, 3);
  EXPECT_DOUBLE_EQ(p.slice_spacing_mm, 3.0);
  s.mode = RenderMode::Iso;
  EXPECT_EQ(plan(s, loaded_1d(), lookups).samples_per_slab, 1);
  s.mode = RenderMode::Post;
  s.samples_per_slab = 9;
  EXPECT_THROW(plan(s, loaded_1d(), lookups), std::invalid_argument);
}

TEST(FramePlan, ShaderSwitches) {
  Lookups lookups;
  FrameSettings s;
  s.shading = true;
  LoadedScene l = loaded_1d();
  l.uniform_shading_weight = true;
  ShaderVariant v = plan(s, l, lookups).variant;
  EXPECT_TRUE(v.shading);
  EXPECT_TRUE(v.surface_scalar);
  EXPECT_TRUE(v.needs_gradient);
  EXPECT_TRUE(v.uniform_shading_weight);
  EXPECT_FALSE(v.tf_2d);
  s.surface_scalar = false;
  EXPECT_FALSE(plan(s, l, lookups).variant.surface_scalar);
  // MIP ignores shading.
  s.mode = RenderMode::Mip;
  v = plan(s, l, lookups).variant;
  EXPECT_FALSE(v.shading);
  EXPECT_FALSE(v.uniform_shading_weight);
  // A 2D TF reads gradients whatever the shading.
  s.mode = RenderMode::Post;
  s.shading = false;
  l.tf_2d = true;
  v = plan(s, l, lookups).variant;
  EXPECT_TRUE(v.tf_2d);
  EXPECT_TRUE(v.needs_gradient);
  const auto defines = shader_defines(v, ShaderPass::Eye);
  EXPECT_TRUE(has(defines, "MODE MODE_POST"));
  EXPECT_TRUE(has(defines, "TF_2D"));
  EXPECT_FALSE(has(defines, "SHADING"));
  // Preint integrals only in preint.
  l.preint_integrals = true;
  EXPECT_FALSE(plan(s, l, lookups).variant.preint_integrals);
}

}  // namespace
}  // namespace tfwb
