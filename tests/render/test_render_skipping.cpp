// Empty-space skipping: the bricks a TF leaves visible are found conservatively and exactly as
// a brute-force search finds them, the boxes made of them cover exactly those bricks, and a
// frame drawn over the visible boxes equals the frame drawn over whole slices.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "classify/analysis/brick_occupancy.h"
#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_integrals.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/slicer/brick_boxes.h"
#include "render/slicer/preclassification.h"
#include "render/slicer/slice_geometry.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"
#include "support/skipping_difference.h"

namespace tfwb {
namespace {

ScalarField random_field(Dims dims, unsigned seed) {
  ScalarField f;
  f.dims = dims;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  f.s.resize(dims[0] * dims[1] * dims[2]);
  for (float& v : f.s) v = u(rng);
  return f;
}

// Brute force: a brick is visible when some TF node over [floor((n-1) s_lo), ceil((n-1) s_hi)]
// of the brick's grown voxel range has non-zero opacity.
bool brute_force_visible(const ScalarField& f, const BrickRanges& r, std::size_t bx, std::size_t by, std::size_t bz,
                         const TfTable1D& tf) {
  const auto first = r.first_voxel(bx, by, bz), end = r.end_voxel(bx, by, bz);
  float lo = 2.f, hi = -1.f;
  for (std::size_t z = first[2] ? first[2] - 1 : 0; z < std::min(end[2] + 1, f.dims[2]); ++z)
    for (std::size_t y = first[1] ? first[1] - 1 : 0; y < std::min(end[1] + 1, f.dims[1]); ++y)
      for (std::size_t x = first[0] ? first[0] - 1 : 0; x < std::min(end[0] + 1, f.dims[0]); ++x) {
        lo = std::min(lo, f.s[x + f.dims[0] * (y + f.dims[1] * z)]);
        hi = std::max(hi, f.s[x + f.dims[0] * (y + f.dims[1] * z)]);
      }
  const double n1 = static_cast<double>(tf.size() - 1);
  for (std::size_t i = 0; i < tf.size(); ++i)
    if (tf.entries[i].alpha > 0.f && i + 1 > lo * n1 && i < hi * n1 + 1) return true;
  return false;
}

TEST(BrickOccupancy, RangesGrowByOneVoxelAndClampAtTheFaces) {
  ScalarField f = test::homogeneous_field({40, 20, 17}, 0.5);
  f.s[15] = 0.1f;  // voxel (15, 0, 0): in brick 0, and in brick 1's one-voxel apron
  f.s[32] = 0.9f;  // voxel (32, 0, 0): brick 2's first voxel, in brick 1's apron too
  const BrickRanges r = brick_ranges(f.dims, f.s, 16);
  EXPECT_EQ(r.bricks, (Dims{3, 2, 2}));
  EXPECT_FLOAT_EQ(r.s_min[r.brick_index(0, 0, 0)], 0.1f);
  EXPECT_FLOAT_EQ(r.s_max[r.brick_index(0, 0, 0)], 0.5f);
  EXPECT_FLOAT_EQ(r.s_min[r.brick_index(1, 0, 0)], 0.1f);
  EXPECT_FLOAT_EQ(r.s_max[r.brick_index(1, 0, 0)], 0.9f);
  EXPECT_FLOAT_EQ(r.s_min[r.brick_index(2, 0, 0)], 0.5f);
  EXPECT_FLOAT_EQ(r.s_max[r.brick_index(2, 0, 0)], 0.9f);
  EXPECT_FLOAT_EQ(r.s_min[r.brick_index(0, 1, 1)], 0.5f);  // y 16..19, z 16: away from both
  EXPECT_EQ(r.end_voxel(2, 1, 1), (std::array<std::size_t, 3>{40, 20, 17}));
  EXPECT_THROW(brick_ranges(f.dims, std::span<const float>(f.s).first(10), 16), std::invalid_argument);
}

TEST(BrickOccupancy, VisibilityMatchesABruteForceSearch) {
  const ScalarField f = test::blob_field(50);
  const BrickRanges r = brick_ranges(f.dims, f.s, 8);
  for (const auto& tf : {test::peak_tf(0.6, 0.01, 0.5, 256), test::ramp_tf(0.7, 0.9, 0.3, 64), test::peak_tf(0.02, 0.005, 0.5, 101)}) {
    // The peak's tails are non-zero far out in float: cut them to make a sparse table.
    TfTable1D sparse = tf;
    for (auto& e : sparse.entries) e.alpha = e.alpha < 1e-3f ? 0.f : e.alpha;
    const auto visible = visible_bricks(r, sparse);
    std::size_t count = 0;
    for (std::size_t bz = 0; bz < r.bricks[2]; ++bz)
      for (std::size_t by = 0; by < r.bricks[1]; ++by)
        for (std::size_t bx = 0; bx < r.bricks[0]; ++bx) {
          const bool v = visible[r.brick_index(bx, by, bz)];
          EXPECT_EQ(v, brute_force_visible(f, r, bx, by, bz, sparse)) << bx << " " << by << " " << bz;
          count += v;
        }
    EXPECT_GT(count, 0u);
    EXPECT_LT(count, r.brick_count());
  }
}

TEST(BrickOccupancy, AnInvisibleBrickSamplesOnlyZeroOpacity) {
  // Trilinear samples anywhere in an invisible brick's region look up zero opacity.
  const ScalarField f = random_field({37, 30, 23}, 7);
  TfTable1D tf = test::constant_tf(0.f, {1.f, 1.f, 1.f}, 1.0, 200);
  tf.entries[3].alpha = 0.5f;  // opacity only for s below 4/199
  const BrickRanges r = brick_ranges(f.dims, f.s, 4);
  const auto visible = visible_bricks(r, tf);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int invisible = 0;
  for (std::size_t bz = 0; bz < r.bricks[2]; ++bz)
    for (std::size_t by = 0; by < r.bricks[1]; ++by)
      for (std::size_t bx = 0; bx < r.bricks[0]; ++bx) {
        if (visible[r.brick_index(bx, by, bz)]) continue;
        ++invisible;
        const auto first = r.first_voxel(bx, by, bz), end = r.end_voxel(bx, by, bz);
        for (int k = 0; k < 50; ++k) {
          // A point of the region in voxel units, then trilinear between voxel centres (clamped).
          std::array<double, 3> p{};
          for (int a = 0; a < 3; ++a) p[a] = first[a] + u(rng) * double(end[a] - first[a]) - 0.5;
          double s = 0.0;
          std::array<std::size_t, 3> i0{};
          std::array<double, 3> t{};
          for (int a = 0; a < 3; ++a) {
            const double c = std::clamp(p[a], 0.0, double(f.dims[a] - 1));
            i0[a] = std::min(static_cast<std::size_t>(c), f.dims[a] - 2);
            t[a] = c - double(i0[a]);
          }
          for (int corner = 0; corner < 8; ++corner) {
            double w = 1.0;
            std::array<std::size_t, 3> i{};
            for (int a = 0; a < 3; ++a) {
              const bool up = corner >> a & 1;
              i[a] = i0[a] + up;
              w *= up ? t[a] : 1.0 - t[a];
            }
            s += w * f.s[i[0] + f.dims[0] * (i[1] + f.dims[1] * i[2])];
          }
          EXPECT_EQ(tf.lookup(s).alpha, 0.f) << "brick " << bx << " " << by << " " << bz << " s " << s;
        }
      }
  EXPECT_GT(invisible, 10);
}

TEST(BrickOccupancy, TwoDimensionalTfTestsTheGradientRangeToo) {
  const ScalarField f = test::blob_field(48);
  const GradientVolume g = GradientVolume::from_vectors(f.dims, test::blob_gradient(48), 0.1);
  BrickRanges r = brick_ranges(f.dims, f.s, 8);
  TfTable2D tf = test::boundary_tf_2d(64, 32);
  for (auto& e : tf.entries) e.alpha = e.alpha < 0.05f ? 0.f : e.alpha;
  EXPECT_THROW(visible_bricks(r, tf), std::invalid_argument);  // no gradient ranges yet
  add_gradient_ranges(r, g.texels);
  const auto visible = visible_bricks(r, tf);
  for (std::size_t b = 0; b < r.brick_count(); ++b) {
    // Brute force over the brick's (s, g) rectangle of nodes.
    bool any = false;
    for (std::size_t j = 0; j < tf.gradient_bins; ++j)
      for (std::size_t i = 0; i < tf.value_bins; ++i) {
        const double si = double(i) / (tf.value_bins - 1), gj = double(j) / (tf.gradient_bins - 1);
        const double ds = 1.0 / (tf.value_bins - 1), dg = 1.0 / (tf.gradient_bins - 1);
        if (tf.at(i, j).alpha > 0.f && si > r.s_min[b] - ds && si < r.s_max[b] + ds && gj > r.g_min[b] - dg &&
            gj < r.g_max[b] + dg)
          any = true;
      }
    EXPECT_EQ(bool(visible[b]), any) << "brick " << b;
  }
  // Neighbours' g ranges only add bricks.
  const auto wider = visible_bricks(r, tf, {.g_from_neighbours = true});
  for (std::size_t b = 0; b < r.brick_count(); ++b) EXPECT_GE(wider[b], visible[b]);
}

TEST(BrickBoxes, BoxesAreDisjointAndCoverExactlyTheVisibleBricks) {
  const ScalarField f = random_field({45, 33, 20}, 1);
  const BrickRanges r = brick_ranges(f.dims, f.s, 8);
  std::mt19937 rng(5);
  std::vector<std::uint8_t> visible(r.brick_count());
  for (auto& v : visible) v = rng() % 3 != 0;
  const glm::dvec3 spacing{0.5, 1.0, 2.0};
  const auto boxes = visible_boxes(r, visible, spacing);
  EXPECT_LT(boxes.size(), static_cast<std::size_t>(std::count(visible.begin(), visible.end(), 1)));  // some merged
  const glm::dvec3 extent{45 * 0.5, 33 * 1.0, 20 * 2.0};
  for (std::size_t bz = 0; bz < r.bricks[2]; ++bz)
    for (std::size_t by = 0; by < r.bricks[1]; ++by)
      for (std::size_t bx = 0; bx < r.bricks[0]; ++bx) {
        const auto first = r.first_voxel(bx, by, bz), end = r.end_voxel(bx, by, bz);
        const glm::dvec3 centre = 0.5 * glm::dvec3(first[0] + end[0], first[1] + end[1], first[2] + end[2]) * spacing - 0.5 * extent;
        int inside = 0;
        for (const Box& b : boxes) inside += glm::all(glm::greaterThan(centre, b.lo)) && glm::all(glm::lessThan(centre, b.hi));
        EXPECT_EQ(inside, visible[r.brick_index(bx, by, bz)] ? 1 : 0);
      }
}

TEST(BoxSlices, OneBoxOfTheWholeVolumeGivesTheWholeSlices) {
  const glm::dvec3 extent{40.0, 30.0, 20.0};
  for (Projection projection : {Projection::Orthographic, Projection::Perspective}) {
    CameraSpec spec;
    spec.azimuth_deg = 35.0;
    spec.elevation_deg = 25.0;
    spec.projection = projection;
    const CameraFrame frame = make_camera_frame(spec, extent, glm::dvec3(1.0), 64, 48);
    const SliceStack stack = covering_slices(extent, frame, 0.7, 0.2);
    const SliceTriangles whole = slice_triangle_ranges(stack);
    const SliceTriangles boxed = box_slice_triangles(extent, frame, stack, {{-0.5 * extent, 0.5 * extent}}, 0.2);
    ASSERT_EQ(whole.count, boxed.count);
    ASSERT_EQ(whole.xyz.size(), boxed.xyz.size());
    for (std::size_t i = 0; i < whole.xyz.size(); ++i) EXPECT_NEAR(whole.xyz[i], boxed.xyz[i], 1e-4);
  }
}

class SkippingRender : public test::GlContextTest {};

struct ShellScene {
  // A blob of 80^3 with a TF of one narrow shell: most bricks are empty.
  ScalarField field = test::blob_field(80);
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(80), 0.05);
  TfTable1D tf = test::sparse_peak_tf(0.55, 0.04, 0.6f, 256);
  TfTable2D tf_2d = test::boundary_band_tf_2d(128, 32, 0.5f, 0.08);
};

FrameSettings view(RenderMode mode, bool shading, Projection projection, double rate = 1.0) {
  FrameSettings s = test::oblique_view(mode, shading, rate);
  s.camera.projection = projection;
  return s;
}

// Float rounding of the same slabs drawn from other polygons: the image is the same.
constexpr double kSameImage = 2e-5;

TEST_F(SkippingRender, PostAndPreclassImagesEqualWholeSlices) {
  const ShellScene b;
  SceneData scene{.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf};
  for (Projection p : {Projection::Orthographic, Projection::Perspective}) {
    EXPECT_LT(test::skipping_difference(context(), scene, view(RenderMode::Post, false, p)), kSameImage);
    EXPECT_LT(test::skipping_difference(context(), scene, view(RenderMode::Post, true, p, 0.5)), kSameImage);
    EXPECT_LT(test::skipping_difference(context(), scene, view(RenderMode::Preclass, true, p)), kSameImage);
  }
}

TEST_F(SkippingRender, PreintImagesEqualWholeSlicesAtLowAndHighRates) {
  const ShellScene b;
  for (double rate : {0.25, 1.0, 3.0}) {
    FrameSettings s = view(RenderMode::Preint, rate > 1.0, Projection::Orthographic, rate);
    const double spacing = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
    const auto table = PreintegrationTexture::from_table(build_preintegration_table(b.tf, spacing));
    SceneData scene{.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf, .preintegration = &table};
    EXPECT_LT(test::skipping_difference(context(), scene, s), kSameImage) << "rate " << rate;
  }
}

TEST_F(SkippingRender, TwoDimensionalTfPostAndPreintEqualWholeSlices) {
  const ShellScene b;
  SceneData scene{.volume = &b.field, .gradients = &b.gradients, .tf_2d = &b.tf_2d};
  EXPECT_LT(test::skipping_difference(context(), scene, view(RenderMode::Post, true, Projection::Perspective)), kSameImage);
  FrameSettings s = view(RenderMode::Preint, false, Projection::Orthographic, 0.5);
  const double spacing = slice_spacing_mm(s, b.field.extent_mm(), b.field.spacing_mm);
  const auto table = PreintegrationTexture::from_table(build_preintegration_table_2d(b.tf_2d, spacing, 16));
  scene.preintegration = &table;
  // The fragments' positions, interpolated over other triangles, differ in the last float bits;
  // at 0.5 slices per voxel the 2D table is steep in s, which turns that into up to 1.6e-5 here
  // (wider margins than the lookup needs change nothing: no brick is missing).
  EXPECT_LT(test::skipping_difference(context(), scene, s), 2 * kSameImage);
}

// Integrals: the slab's window reaches a node spacing beyond its values (two margins' worth
// in the bricks' test), so no brick with a visible slab is left out.
TEST_F(SkippingRender, PreintFromIntegralsEqualsWholeSlices) {
  const ShellScene b;
  const auto integrals_2d = PreintegrationTexture::from_integrals(build_preintegration_integrals(b.tf_2d, false));
  const auto integrals_1d = PreintegrationTexture::from_integrals(build_preintegration_integrals(b.tf, false));
  for (double rate : {0.5, 2.0}) {
    const FrameSettings s = view(RenderMode::Preint, rate > 1.0, Projection::Orthographic, rate);
    EXPECT_LT(test::skipping_difference(context(), {.volume = &b.field, .gradients = &b.gradients, .tf_2d = &b.tf_2d,
                                              .preintegration = &integrals_2d}, s), 2 * kSameImage) << "rate " << rate;
    EXPECT_LT(test::skipping_difference(context(), {.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf,
                                              .preintegration = &integrals_1d}, s), 2 * kSameImage) << "rate " << rate;
  }
}

TEST_F(SkippingRender, AutoSkipsSparseTfsOnlyAndNeverLitOrFromInside) {
  const ShellScene b;
  SceneData scene{.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf};
  FrameSettings s = view(RenderMode::Post, false, Projection::Orthographic);
  SliceRenderer renderer(context());
  load_scene(renderer, scene, view(RenderMode::Post, true, Projection::Orthographic));  // gradients too
  EXPECT_TRUE(renderer.draw(s).skipped_empty_space);  // Auto on a sparse TF
  // A TF visible everywhere: every brick visible, Auto draws whole slices, except for unshaded
  // post with a 1D TF, whose passes read the corrected TF table (test_render_corrected_tf.cpp).
  renderer.set_transfer_function(test::constant_tf(0.05f, {1.f, 1.f, 1.f}, 1.0, 256));
  FrameInfo dense = renderer.draw(view(RenderMode::Post, true, Projection::Orthographic));
  EXPECT_FALSE(dense.skipped_empty_space);
  EXPECT_DOUBLE_EQ(dense.visible_brick_fraction, 1.0);
  EXPECT_TRUE(renderer.draw(s).skipped_empty_space);
  // An empty TF: nothing to draw, an empty image.
  renderer.set_transfer_function(test::constant_tf(0.f, {1.f, 1.f, 1.f}, 1.0, 256));
  const FrameInfo empty = renderer.draw(s);
  EXPECT_TRUE(empty.skipped_empty_space);
  EXPECT_EQ(empty.visible_brick_fraction, 0.0);
  for (float v : renderer.read().pixels) ASSERT_EQ(v, 0.f);
  renderer.set_transfer_function(b.tf);
  // Lit frames and an eye inside the box draw whole slices.
  FrameSettings lit = s;
  lit.skipping = EmptySpaceSkipping::On;
  lit.global_light.model = LightingModel::Shadows;
  EXPECT_FALSE(renderer.draw(lit).skipped_empty_space);
  FrameSettings inside = s;
  inside.skipping = EmptySpaceSkipping::On;
  inside.camera.projection = Projection::Perspective;
  inside.camera.eye_distance_mm = 5.0;
  EXPECT_FALSE(renderer.draw(inside).skipped_empty_space);
}

// Early ray termination: front to back under the "under" operator, masked every few slices.
struct EarlyScene {
  // A dense blob: rays through the middle saturate.
  ScalarField field = test::blob_field(64);
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(64), 0.05);
  TfTable1D tf = test::ramp_tf(0.3, 0.6, 0.35, 256);
};

TEST_F(SkippingRender, FrontToBackWithoutSaturationEqualsBackToFront) {
  // Opacity 1 is never reached by these slabs: nothing is masked, so only the order changes.
  const EarlyScene b;
  SceneData scene{.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf};
  for (bool skipping : {false, true}) {
    FrameSettings s = view(RenderMode::Post, true, Projection::Perspective);
    s.skipping = skipping ? EmptySpaceSkipping::On : EmptySpaceSkipping::Off;
    SliceRenderer renderer(context());
    load_scene(renderer, scene, s);
    const RgbaImage back_to_front = renderer.render(s);
    s.early_termination = {.enabled = true, .opacity = 1.0, .check_every_samples = 4};
    const FrameInfo info = renderer.draw(s);
    EXPECT_GT(info.termination_checks, 5);
    const ImageError e = compare_images(renderer.read(), back_to_front);
    EXPECT_LT(e.max_abs, 2e-5) << "skipping " << skipping;
  }
}

TEST_F(SkippingRender, SaturatedPixelsStopAndTheErrorStaysWithinTheThreshold) {
  const EarlyScene b;
  SceneData scene{.volume = &b.field, .gradients = &b.gradients, .tf_1d = &b.tf};
  FrameSettings s = view(RenderMode::Post, false, Projection::Orthographic, 2.0);
  SliceRenderer renderer(context());
  load_scene(renderer, scene, s);
  const RgbaImage full = renderer.render(s);
  float full_alpha = 0.f;
  for (std::size_t i = 3; i < full.pixels.size(); i += 4) full_alpha = std::max(full_alpha, full.pixels[i]);
  ASSERT_GT(full_alpha, 0.999f);  // the middle saturates
  // Checked after every slice at opacity 0.5: a masked pixel takes no more slabs, so its
  // opacity ends below 0.5 plus one slab's (a slab of half a voxel has opacity <= 0.2 here).
  s.early_termination = {.enabled = true, .opacity = 0.5, .check_every_samples = 1};
  const RgbaImage stopped = renderer.render(s);
  float stopped_alpha = 0.f;
  for (std::size_t i = 3; i < stopped.pixels.size(); i += 4) stopped_alpha = std::max(stopped_alpha, stopped.pixels[i]);
  EXPECT_GT(stopped_alpha, 0.5f);
  EXPECT_LT(stopped_alpha, 0.5f + 0.2f);
  // The default: at opacity 0.99 every channel is within 0.01 of the full image.
  for (bool skipping : {false, true}) {
    s.skipping = skipping ? EmptySpaceSkipping::On : EmptySpaceSkipping::Off;
    s.early_termination = {.enabled = true};
    const ImageError e = compare_images(renderer.render(s), full);
    std::printf("  early termination at 0.99 (skipping %d): RMSE %.2g, max abs %.2g\n", skipping, e.rmse, e.max_abs);
    EXPECT_LE(e.max_abs, 0.01 + 1e-5);
    EXPECT_GT(e.max_abs, 0.0);  // something was left out
  }
  // Invalid settings are refused.
  s.early_termination = {.enabled = true, .opacity = 0.0};
  EXPECT_THROW(renderer.draw(s), std::invalid_argument);
}

TEST(EmptySpaceSkipping, NamesRoundTrip) {
  for (EmptySpaceSkipping k : {EmptySpaceSkipping::Auto, EmptySpaceSkipping::On, EmptySpaceSkipping::Off})
    EXPECT_EQ(parse_skipping(skipping_name(k)), k);
  EXPECT_FALSE(parse_skipping("sometimes"));
}

}  // namespace
}  // namespace tfwb
