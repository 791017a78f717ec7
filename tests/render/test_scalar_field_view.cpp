// A view of the volume through its window (ScalarField::view_of, what tfwb render and the
// workbench use, no copy of the field) gives exactly the numbers of a field that keeps its
// samples: the same reads, brick ranges, textures, images and reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "classify/analysis/brick_occupancy.h"
#include "classify/io/synthetic_volumes.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/preclassification.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

// An i16 CT-like volume (rescaled: data = 2 stored - 1024) and a float one with a NaN voxel.
Volume ct_volume() {
  Volume v({37, 29, 23}, ScalarType::I16, {0.7, 0.9, 1.3});
  v.set_value_mapping(2.0, -1024.0);
  auto voxels = v.mutable_voxels<std::int16_t>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<std::int16_t>(std::fmod(double(i) * 37.0, 1500.0));
  return v;
}

Volume float_volume() {
  Volume v({19, 17, 21}, ScalarType::F32);
  auto voxels = v.mutable_voxels<float>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<float>(std::sin(double(i) * 0.37) * 5.0);
  voxels[100] = std::numeric_limits<float>::quiet_NaN();
  return v;
}

void expect_same_field(const Volume& volume, const ValueWindow& window) {
  const ScalarField owned = ScalarField::from_volume(volume, window);
  const ScalarField view = ScalarField::view_of(volume, window);
  EXPECT_TRUE(view.s.empty()) << "a view keeps no samples";
  EXPECT_EQ(view.levels, owned.levels);
  EXPECT_EQ(view.dims, owned.dims);
  EXPECT_EQ(view.spacing_mm, owned.spacing_mm);
  std::vector<float> storage;
  const auto samples = view.samples(storage);
  ASSERT_EQ(samples.size(), owned.s.size());
  for (std::size_t i = 0; i < samples.size(); ++i) ASSERT_EQ(samples[i], owned.s[i]) << i;  // bit for bit
  std::vector<float> part(50);
  view.read(1000, part.size(), part.data());
  for (std::size_t i = 0; i < part.size(); ++i) EXPECT_EQ(part[i], owned.s[1000 + i]);

  // Brick ranges from layers read through the view equal those of the whole array.
  for (std::size_t brick : {4u, 7u, 16u}) {
    const BrickRanges whole = brick_ranges(owned.dims, owned.s, brick);
    const BrickRanges layered =
        brick_ranges(view.dims, [&](std::size_t first, std::size_t count, float* out) { view.read(first, count, out); }, brick);
    EXPECT_EQ(layered.bricks, whole.bricks);
    EXPECT_EQ(layered.s_min, whole.s_min) << brick;
    EXPECT_EQ(layered.s_max, whole.s_max) << brick;
  }
}

TEST(ScalarFieldView, ReadsTheSameNumbersAsAnOwnedField) {
  const Volume ct = ct_volume();
  expect_same_field(ct, ct.default_window());
  expect_same_field(ct, {-1024.0, 1000.0});   // on levels, clamping both ends
  expect_same_field(ct, {-1000.5, 1200.0});   // not on levels: float
  const Volume f = float_volume();
  expect_same_field(f, f.default_window());  // the NaN voxel reads 0 in both
  EXPECT_EQ(ScalarField::view_of(f, f.default_window()).levels, 0);
  EXPECT_GT(ScalarField::view_of(ct, ct.default_window()).levels, 0);
}

TEST(ScalarFieldView, PreclassifiesAsTheOwnedField) {
  const Volume ct = ct_volume();
  const ScalarField owned = ScalarField::from_volume(ct, ct.default_window());
  const ScalarField view = ScalarField::view_of(ct, ct.default_window());
  const TfTable1D tf = test::peak_tf(0.4, 0.1, 0.8, 256);
  EXPECT_EQ(preclassify({.volume = &view, .tf_1d = &tf}), preclassify({.volume = &owned, .tf_1d = &tf}));
}

class ScalarFieldViewRender : public test::GlContextTest {};

// The renderer and the reference draw a view exactly as the owned field: a 16-bit texture (the
// phantom, on levels) and a float one (a window off the levels).
TEST_F(ScalarFieldViewRender, ImagesAndReferenceAreIdentical) {
  const Volume phantom = make_synthetic("synthetic:phantom:40");
  for (const ValueWindow window : {phantom.default_window(), ValueWindow{-600.5, 900.0}}) {
    const ScalarField owned = ScalarField::from_volume(phantom, window);
    const ScalarField view = ScalarField::view_of(phantom, window);
    const TfTable1D tf = test::peak_tf(0.5, 0.15, 0.6, 256);
    for (RenderMode mode : {RenderMode::Post, RenderMode::Mip}) {
      FrameSettings s;
      s.mode = mode;
      s.width = 64;
      s.height = 56;
      s.camera.azimuth_deg = 25.0;
      s.camera.elevation_deg = 15.0;
      RgbaImage images[2];
      for (int i = 0; i < 2; ++i) {
        SliceRenderer renderer(context());
        const SceneData scene{.volume = i == 0 ? &owned : &view, .tf_1d = &tf};
        load_scene(renderer, scene, s);
        renderer.draw(s);
        images[i] = renderer.read();
      }
      double peak = 0.0;
      for (float v : images[0].pixels) peak = std::max(peak, double(v));
      EXPECT_GT(peak, 0.02) << mode_name(mode) << ": the scene must show something";
      EXPECT_EQ(compare_images(images[0], images[1]).max_abs, 0.0) << mode_name(mode) << " window " << window.lo;
    }
    FrameSettings s;
    s.width = s.height = 24;
    const RgbaImage a = render_reference({.volume = &owned, .tf_1d = &tf}, s, {.step_voxels = 0.5});
    const RgbaImage b = render_reference({.volume = &view, .tf_1d = &tf}, s, {.step_voxels = 0.5});
    EXPECT_EQ(compare_images(a, b).max_abs, 0.0);
  }
}

}  // namespace
}  // namespace tfwb
