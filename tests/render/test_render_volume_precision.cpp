// The scalar texture's precision follows the data: an integer volume through a window of whole
// steps is s = k / levels exactly, stored as k in 16 bits; anything else stays float. Both give
// the same image, so the cheaper texture changes nothing but the cost.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdint>
#include <vector>

#include "classify/preintegration/preintegration_table.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

// A 40 x 30 x 20 volume of type T whose stored values run over [lo, lo + span].
template <class T>
Volume ramp_volume(ScalarType type, double lo, double span) {
  Volume v({40, 30, 20}, type);
  auto voxels = v.mutable_voxels<T>();
  for (std::size_t i = 0; i < voxels.size(); ++i)
    voxels[i] = static_cast<T>(lo + std::fmod(double(i) * 7.0, span + 1.0));
  return v;
}

// Every s is k / levels for a whole k (to float rounding).
void expect_on_levels(const ScalarField& f) {
  ASSERT_GT(f.levels, 0);
  for (float s : f.s) {
    const double k = double(s) * f.levels;
    ASSERT_NEAR(k, std::round(k), 1e-3 * std::max(1.0, k));
  }
}

TEST(VolumePrecision, IntegerVolumesThroughWholeWindowsAreOnLevels) {
  const Volume u8 = ramp_volume<std::uint8_t>(ScalarType::U8, 0, 255);
  const ScalarField full = ScalarField::from_volume(u8, {0.0, 255.0});
  EXPECT_EQ(full.levels, 255);
  expect_on_levels(full);

  // A window narrower than the data clamps: clamped voxels sit on levels 0 and N too.
  const ScalarField narrow = ScalarField::from_volume(u8, {40.0, 200.0});
  EXPECT_EQ(narrow.levels, 160);
  expect_on_levels(narrow);

  // A CT-like i16 volume with a rescale slope of 2 and an offset (data = 2 stored - 1024).
  Volume ct = ramp_volume<std::int16_t>(ScalarType::I16, -500, 3000);
  ct.set_value_mapping(2.0, -1024.0);
  const ScalarField hu = ScalarField::from_volume(ct, {-1024.0 - 1000.0, -1024.0 + 5000.0});  // 3000 steps
  EXPECT_EQ(hu.levels, 3000);
  expect_on_levels(hu);
}

TEST(VolumePrecision, OtherVolumesAndWindowsStayFloat) {
  const Volume u8 = ramp_volume<std::uint8_t>(ScalarType::U8, 0, 255);
  EXPECT_EQ(ScalarField::from_volume(u8, {0.5, 200.0}).levels, 0);   // starts between stored values
  EXPECT_EQ(ScalarField::from_volume(u8, {0.0, 200.5}).levels, 0);   // not a whole number of steps
  Volume halves = ramp_volume<std::uint8_t>(ScalarType::U8, 0, 255);
  halves.set_value_mapping(0.5, 0.0);
  EXPECT_EQ(ScalarField::from_volume(halves, {0.0, 100.0}).levels, 200);  // steps of 0.5
  EXPECT_EQ(ScalarField::from_volume(halves, {0.25, 100.0}).levels, 0);
  const Volume wide = ramp_volume<std::int32_t>(ScalarType::I32, 0, 100000);
  EXPECT_EQ(ScalarField::from_volume(wide, {0.0, 100000.0}).levels, 0);  // more than 16 bits
  Volume f32({8, 8, 8}, ScalarType::F32);
  for (float& v : f32.mutable_voxels<float>()) v = 3.f;
  EXPECT_EQ(ScalarField::from_volume(f32, {0.0, 255.0}).levels, 0);
}

class VolumePrecisionRender : public test::GlContextTest {};

// A blob on 1000 levels, drawn from a 16-bit texture and from a float one; an odd number of
// voxels per row, so that the 16-bit rows are not 4-byte multiples.
TEST_F(VolumePrecisionRender, SixteenBitAndFloatTexturesGiveTheSameImage) {
  const ScalarField blob = test::blob_field(41);
  ScalarField on_levels = blob;
  on_levels.dims = {41, 37, 33};
  on_levels.s.clear();
  for (std::size_t z = 0; z < 33; ++z)
    for (std::size_t y = 0; y < 37; ++y)
      for (std::size_t x = 0; x < 41; ++x)
        on_levels.s.push_back(static_cast<float>(std::round(double(blob.s[x + 41 * (y + 41 * z)]) * 1000.0) / 1000.0));
  on_levels.levels = 1000;
  ScalarField as_float = on_levels;
  as_float.levels = 0;
  std::vector<std::array<float, 3>> vectors(on_levels.s.size(), {0.01f, 0.02f, -0.03f});
  const auto full = test::blob_gradient(41);
  for (std::size_t z = 0, i = 0; z < 33; ++z)
    for (std::size_t y = 0; y < 37; ++y)
      for (std::size_t x = 0; x < 41; ++x, ++i) vectors[i] = full[x + 41 * (y + 41 * z)];
  const GradientVolume gradients = GradientVolume::from_vectors(on_levels.dims, vectors, 0.05);
  const TfTable1D tf = test::peak_tf(0.55, 0.05, 0.5, 256);
  for (RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Mip}) {
    FrameSettings s;
    s.mode = mode;
    s.shading = mode != RenderMode::Mip;
    s.width = 96;
    s.height = 80;
    s.camera.azimuth_deg = 31.0;
    s.camera.elevation_deg = 17.0;
    const double spacing = slice_spacing_mm(s, on_levels.extent_mm(), on_levels.spacing_mm);
    const PreintegrationTexture table = PreintegrationTexture::from_table(build_preintegration_table(tf, spacing));
    RgbaImage images[2];
    for (int i = 0; i < 2; ++i) {
      SliceRenderer renderer(context());
      const SceneData scene{.volume = i == 0 ? &on_levels : &as_float, .gradients = &gradients, .tf_1d = &tf,
                            .preintegration = &table};
      load_scene(renderer, scene, s);
      renderer.draw(s);
      images[i] = renderer.read();
    }
    double peak = 0.0;
    for (float v : images[1].pixels) peak = std::max(peak, double(v));
    EXPECT_GT(peak, 0.05) << mode_name(mode) << ": the scene must show something";
    const ImageError e = compare_images(images[0], images[1]);
    EXPECT_LT(e.max_abs, 2e-5) << mode_name(mode);
  }
}

}  // namespace
}  // namespace tfwb
