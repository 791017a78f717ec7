// Slabs taken in several samples (FrameSettings::samples_per_slab): a frame of r samples per
// voxel drawn m to a slab from r / m slices per voxel samples the rays where r slices would, so
// its image is theirs (to float rounding where the two stacks' extreme cells differ) and as close
// to the reference, in every classifying mode, with skipping's passes, whole slices, front to back
// and under perspective; the automatic count keeps 16 slices; lit, MIP and iso frames take one
// sample per slab; bad counts and a pre-integration table of the wrong length are refused.
#include <gtest/gtest.h>

#include <string>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class SlabSamplesRender : public test::GlContextTest {};

// The blob of 48^3 with its gradients.
struct Blob : test::GradientBlob {
  Blob() : GradientBlob(48) {}
};

// Narrow opacity peaks: what a coarse slice rate misses, so that more samples show.
const TfTable1D kPeaks = [] {
  TfTable1D tf = test::peak_tf(0.35, 0.03, 0.6f);
  const TfTable1D second = test::peak_tf(0.75, 0.03, 0.9f);
  for (std::size_t i = 0; i < tf.size(); ++i) tf.entries[i].alpha = std::max(tf.entries[i].alpha, second.entries[i].alpha);
  return tf;
}();

FrameSettings view(RenderMode mode, bool shading, double rate, int samples) {
  FrameSettings s = test::oblique_view(mode, shading, rate);
  s.samples_per_slab = samples;
  return s;
}

// Uploads what `s` needs, with a pre-integration table for its sample spacing.
void load(SliceRenderer& renderer, const Blob& b, const TfTable1D* tf_1d, const TfTable2D* tf_2d, const FrameSettings& s) {
  std::optional<PreintegrationTexture> table;
  if (s.mode == RenderMode::Preint) {
    const double length = sample_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
    table = tf_2d ? PreintegrationTexture::from_table(build_preintegration_table_2d(*tf_2d, length, tf_2d->gradient_bins))
                  : PreintegrationTexture::from_table(build_preintegration_table(*tf_1d, length));
  }
  load_scene(renderer,
             {.volume = &b.field, .gradients = &b.gradients, .tf_1d = tf_1d, .tf_2d = tf_2d,
              .preintegration = table ? &*table : nullptr},
             s);
}

RgbaImage draw(SliceRenderer& renderer, const Blob& b, const TfTable1D* tf_1d, const TfTable2D* tf_2d,
               const FrameSettings& s, FrameInfo* info = nullptr) {
  load(renderer, b, tf_1d, tf_2d, s);
  const FrameInfo i = renderer.draw(s);
  if (info) *info = i;
  return renderer.read();
}

struct Case {
  const char* name;
  RenderMode mode;
  bool shading;
  bool two_d;
};

TEST_F(SlabSamplesRender, SamplesAsThatManyTimesTheSlicesWould) {
  const Blob b;
  const TfTable2D tf_2d = test::boundary_tf_2d(128, 32, 0.6f);
  SliceRenderer renderer(context());
  for (const Case c : {Case{"post", RenderMode::Post, false, false}, Case{"post shaded", RenderMode::Post, true, false},
                       Case{"post 2D", RenderMode::Post, false, true}, Case{"preint", RenderMode::Preint, false, false},
                       Case{"preint shaded", RenderMode::Preint, true, false}, Case{"preint 2D", RenderMode::Preint, false, true},
                       Case{"preclass", RenderMode::Preclass, false, false}}) {
    const TfTable1D* tf_1d = c.two_d ? nullptr : &kPeaks;
    const TfTable2D* two_d = c.two_d ? &tf_2d : nullptr;
    const RgbaImage reference = render_reference({.volume = &b.field, .gradients = &b.gradients, .tf_1d = tf_1d, .tf_2d = two_d},
                                                 view(c.mode, c.shading, 1.0, 1));
    // Every sample corrected per fragment: the corrected TF table errs by its own tolerance
    // (test_render_corrected_tf.cpp), and the two stacks' extreme cells take it differently.
    const auto at = [&](double rate, int samples) {
      FrameSettings s = view(c.mode, c.shading, rate, samples);
      s.corrected_tf_table = false;
      return s;
    };
    const RgbaImage coarse = draw(renderer, b, tf_1d, two_d, at(0.25, 1));
    for (const int m : {2, 4, 8}) {
      FrameInfo info;
      const RgbaImage sampled = draw(renderer, b, tf_1d, two_d, at(0.25 * m, 1));
      const RgbaImage grouped = draw(renderer, b, tf_1d, two_d, at(0.25 * m, m), &info);
      EXPECT_EQ(info.samples_per_slab, m) << c.name;
      const double fine_error = compare_images(sampled, reference).rmse;
      const double grouped_error = compare_images(grouped, reference).rmse;
      const double coarse_error = compare_images(coarse, reference).rmse;
      // The samples are the finer slices' (the stacks differ only in their extreme cells): the
      // images differ by 2e-6 to 3e-5 (float rounding) where the errors are 1e-5 to 3e-2.
      EXPECT_LT(compare_images(grouped, sampled).max_abs, 5e-5) << c.name << ", " << m << " samples";
      EXPECT_NEAR(grouped_error, fine_error, 0.05 * fine_error) << c.name << ", " << m << " samples";
      // ... and far better than the slices of one sample each.
      EXPECT_LT(grouped_error, 0.7 * coarse_error) << c.name << ", " << m << " samples";
    }
  }
}

// The renderer's ways of drawing a slab agree with m samples as they do with one.
TEST_F(SlabSamplesRender, PassesWholeSlicesFrontToBackAndPerspectiveAgree) {
  const Blob b;
  const TfTable1D sparse = test::sparse_peak_tf(0.75, 0.05, 0.9f, 256);
  SliceRenderer renderer(context());
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint}) {
    FrameSettings s = view(mode, false, 2.0, 4);
    s.skipping = EmptySpaceSkipping::On;
    FrameInfo info;
    const RgbaImage passes = draw(renderer, b, &sparse, nullptr, s, &info);
    ASSERT_TRUE(info.interior_slab_passes) << mode_name(mode);
    if (mode == RenderMode::Post) {
      EXPECT_GT(info.corrected_tf_entries, 0u);
    }
    s.skipping = EmptySpaceSkipping::Off;
    const RgbaImage whole = draw(renderer, b, &sparse, nullptr, s, &info);
    EXPECT_FALSE(info.skipped_empty_space);
    EXPECT_LT(compare_images(passes, whole).max_abs, 1e-4) << mode_name(mode);
    s.early_termination.enabled = true;
    const RgbaImage front_to_back = draw(renderer, b, &sparse, nullptr, s, &info);
    EXPECT_GT(info.termination_checks, 0);
    EXPECT_LE(compare_images(front_to_back, whole).max_abs, 0.01 + 1e-4) << mode_name(mode);

    FrameSettings p = view(mode, false, 2.0, 4);
    p.camera.projection = Projection::Perspective;
    const RgbaImage reference = render_reference({.volume = &b.field, .tf_1d = &sparse}, p);
    const RgbaImage grouped = draw(renderer, b, &sparse, nullptr, p, &info);
    EXPECT_EQ(info.samples_per_slab, 4);
    p.samples_per_slab = 1;
    const RgbaImage sampled = draw(renderer, b, &sparse, nullptr, p);
    EXPECT_NEAR(compare_images(grouped, reference).rmse, compare_images(sampled, reference).rmse,
                0.05 * compare_images(sampled, reference).rmse)
        << mode_name(mode) << " perspective";

    // The eye inside the box: each ray's first slab starts at the eye.
    p.camera.fov_deg = 70.0;
    p.camera.eye_distance_mm = 12.0;
    p.samples_per_slab = 4;
    const RgbaImage inside_reference = render_reference({.volume = &b.field, .tf_1d = &sparse}, p);
    ASSERT_GT(inside_reference.at(48, 40)[3], 0.01f) << "the view from inside must show something";
    const RgbaImage inside_grouped = draw(renderer, b, &sparse, nullptr, p, &info);
    EXPECT_EQ(info.samples_per_slab, 4);
    p.samples_per_slab = 1;
    const RgbaImage inside_sampled = draw(renderer, b, &sparse, nullptr, p);
    EXPECT_LT(compare_images(inside_grouped, inside_sampled).max_abs, 5e-5) << mode_name(mode) << " from inside";
    EXPECT_NEAR(compare_images(inside_grouped, inside_reference).rmse, compare_images(inside_sampled, inside_reference).rmse,
                0.05 * compare_images(inside_sampled, inside_reference).rmse + 1e-5)
        << mode_name(mode) << " from inside";
  }
}

TEST_F(SlabSamplesRender, LitMipAndIsoFramesTakeOneSamplePerSlab) {
  const Blob b;
  SliceRenderer renderer(context());
  FrameSettings lit = view(RenderMode::Post, false, 0.5, 1);
  lit.global_light.model = LightingModel::Shadows;
  FrameSettings mip = view(RenderMode::Mip, false, 0.5, 1);
  FrameSettings iso = view(RenderMode::Iso, false, 0.5, 1);
  for (FrameSettings s : {lit, mip, iso}) {
    const RgbaImage one = draw(renderer, b, &kPeaks, nullptr, s);
    s.samples_per_slab = 4;
    EXPECT_EQ(effective_samples_per_slab(s, b.field.extent_mm(), b.field.spacing_mm), 1);
    EXPECT_EQ(sample_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm),
              slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm));
    FrameInfo info;
    const RgbaImage four = draw(renderer, b, &kPeaks, nullptr, s, &info);
    EXPECT_EQ(info.samples_per_slab, 1) << mode_name(s.mode);
    EXPECT_EQ(compare_images(one, four).max_abs, 0.0) << mode_name(s.mode);
  }
}

// kAutomaticSamplesPerSlab: the most samples per slab, up to 8, that leave 16 slices.
TEST_F(SlabSamplesRender, TheAutomaticCountKeepsSixteenSlices) {
  const Blob b;
  SliceRenderer renderer(context());
  const glm::dvec3 extent = b.field.extent_mm(), spacing = b.field.spacing_mm;
  for (const double rate : {0.25, 0.5, 1.0, 2.0, 4.0}) {
    FrameSettings s = view(RenderMode::Post, false, rate, kAutomaticSamplesPerSlab);
    FrameSettings one = view(RenderMode::Post, false, rate, 1);
    s.corrected_tf_table = one.corrected_tf_table = false;  // as in SamplesAsThatManyTimesTheSlicesWould
    const RgbaImage single = draw(renderer, b, &kPeaks, nullptr, one);
    const int samples = renderer.draw(one).slice_count;  // one per slice
    FrameInfo info;
    const RgbaImage automatic = draw(renderer, b, &kPeaks, nullptr, s, &info);
    const int m = effective_samples_per_slab(s, extent, spacing);
    EXPECT_EQ(info.samples_per_slab, m) << rate;
    EXPECT_EQ(m, std::clamp(samples / kMinAutomaticSlices, 1, kMaxSamplesPerSlab)) << rate << ": " << samples << " samples";
    EXPECT_GE(info.slice_count, std::min(samples, kMinAutomaticSlices)) << rate;
    EXPECT_LT(compare_images(automatic, single).max_abs, 5e-5) << rate;
    if (rate >= 1.0) {
      EXPECT_GT(m, 1) << rate;
    }
  }
}

TEST_F(SlabSamplesRender, RefusesCountsOutsideOneToEightAndATableForTheSlices) {
  const Blob b;
  SliceRenderer renderer(context());
  FrameSettings s = view(RenderMode::Post, false, 0.5, kMaxSamplesPerSlab + 1);
  EXPECT_THROW(effective_samples_per_slab(s, b.field.extent_mm(), b.field.spacing_mm), std::invalid_argument);
  load_scene(renderer, {.volume = &b.field, .tf_1d = &kPeaks}, view(RenderMode::Post, false, 0.5, 1));
  for (const int m : {-1, kMaxSamplesPerSlab + 1}) {
    s.samples_per_slab = m;
    try {
      renderer.draw(s);
      ADD_FAILURE() << m << " samples per slab drew";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("samples per slab must be 1 to 8"), std::string::npos) << e.what();
    }
  }
  // Pre-integrated sub-slabs need a table for their own length, not the slices'.
  s = view(RenderMode::Preint, false, 2.0, 4);
  const double slices = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
  EXPECT_DOUBLE_EQ(slices, 2.0);  // 4 samples of 0.5 mm
  EXPECT_DOUBLE_EQ(sample_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm), 0.5);
  renderer.set_preintegration(PreintegrationTexture::from_table(build_preintegration_table(kPeaks, slices)));
  try {
    renderer.draw(s);
    ADD_FAILURE() << "a table for the slices' length drew";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4 per slab"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tfwb
