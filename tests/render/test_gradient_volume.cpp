// GradientVolume: the texels straight from the volume (from_volume) are those of the full field
// (from_field) texel for texel; a g_max that is not positive and finite is refused; the 16-bit
// snorm mapping (direction kept, g clamped) and the brick ranges read from it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "classify/analysis/brick_occupancy.h"
#include "render/slicer/scene_data.h"

namespace tfwb {
namespace {

Volume wavy_volume() {
  Volume v({33, 21, 17}, ScalarType::I16, {0.8, 1.0, 1.6});
  auto voxels = v.mutable_voxels<std::int16_t>();
  for (std::size_t z = 0; z < 17; ++z)
    for (std::size_t y = 0; y < 21; ++y)
      for (std::size_t x = 0; x < 33; ++x)
        voxels[v.index(x, y, z)] = static_cast<std::int16_t>(900.0 * std::sin(0.4 * x) * std::cos(0.3 * y) + 40.0 * z);
  return v;
}

TEST(GradientVolume, FromVolumeEqualsFromFieldTexelForTexel) {
  const Volume v = wavy_volume();
  const GradientField field = GradientField::compute(v);
  const double g_max = field.percentile(kDefaultGradientPercentile);
  const GradientVolume expected = GradientVolume::from_field(field, g_max);
  const GradientVolume got = GradientVolume::from_volume(v, g_max);
  EXPECT_EQ(got.dims, v.dims());
  EXPECT_EQ(got.g_max, g_max);
  ASSERT_EQ(got.texels.size(), expected.texels.size());
  for (std::size_t i = 0; i < got.texels.size(); ++i)
    for (int c = 0; c < 4; ++c) ASSERT_EQ(got.texels[i][c], expected.texels[i][c]) << "texel " << i << " channel " << c;
}

TEST(GradientVolume, FromVolumeRefusesAGMaxThatIsNotPositiveAndFinite) {
  const Volume v = wavy_volume();
  for (double g_max : {0.0, -1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    EXPECT_THROW(GradientVolume::from_volume(v, g_max), std::invalid_argument) << g_max;
}

}  // namespace
}  // namespace tfwb

namespace tfwb {
namespace {

// The 16-bit snorm texels: g = min(|v|, 1) and the direction of v = grad f / g_max, with v
// shortened to length 1 where longer, each to the nearest step of 1 / 32767; non-finite as 0.
TEST(GradientVolume, TexelsAreSnormWithTheDirectionKeptAndGClamped) {
  const std::vector<std::array<float, 3>> vectors{
      {0.f, 0.f, 0.f},     {0.3f, -0.4f, 0.f},  {3.f, 4.f, 0.f},     {-20.f, 1.f, 2.f},
      {1e-6f, 0.f, 0.f},   {std::numeric_limits<float>::quiet_NaN(), 0.5f, 0.f},
      {std::numeric_limits<float>::infinity(), 0.f, -0.2f}, {0.99f, 0.f, 0.f}};
  const double g_max = 2.0;
  const GradientVolume gv = GradientVolume::from_vectors({vectors.size(), 1, 1}, vectors, g_max);
  constexpr double step = 1.0 / 32767.0;
  for (std::size_t i = 0; i < vectors.size(); ++i) {
    std::array<double, 3> v{};
    for (int c = 0; c < 3; ++c) v[c] = std::isfinite(vectors[i][c]) ? vectors[i][c] / g_max : 0.0;
    const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double shorten = length > 1.0 ? 1.0 / length : 1.0;
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(gv.texels[i][c] * step, v[c] * shorten, 0.5 * step + 1e-7) << "texel " << i << " component " << c;
    EXPECT_NEAR(gv.texels[i][3] * step, std::min(length, 1.0), 0.5 * step + 1e-7) << "texel " << i;
    EXPECT_FLOAT_EQ(gv.g(i), static_cast<float>(gv.texels[i][3] * step));
  }
  EXPECT_EQ(gv.texels[2][3], 32767);             // |v| = 2.5: g = 1
  EXPECT_EQ(gv.texels[2][0], 19660);             // (0.6, 0.8) of length 1
  EXPECT_EQ(gv.texels[2][1], 26214);
  EXPECT_EQ(gv.texels[0], (std::array<std::int16_t, 4>{0, 0, 0, 0}));
}

}  // namespace
}  // namespace tfwb

namespace tfwb {
namespace {

// The brick ranges of g from the 16-bit texels are those of the decoded g, and a texel count
// that is not the volume's is refused.
TEST(GradientVolume, BrickRangesOfSnormTexelsAreThoseOfTheDecodedG) {
  const Volume v = wavy_volume();
  const GradientField field = GradientField::compute(v);
  const GradientVolume gv = GradientVolume::from_field(field, field.percentile(kDefaultGradientPercentile));
  std::vector<float> s(v.voxel_count(), 0.5f);
  std::vector<std::array<float, 4>> decoded(v.voxel_count());
  for (std::size_t i = 0; i < decoded.size(); ++i) decoded[i] = {0.f, 0.f, 0.f, gv.g(i)};
  BrickRanges from_snorm = brick_ranges(v.dims(), s, 8), from_float = brick_ranges(v.dims(), s, 8);
  add_gradient_ranges(from_snorm, gv.texels);
  add_gradient_ranges(from_float, decoded);
  EXPECT_EQ(from_snorm.g_min, from_float.g_min);
  EXPECT_EQ(from_snorm.g_max, from_float.g_max);
  EXPECT_GT(*std::max_element(from_snorm.g_max.begin(), from_snorm.g_max.end()), 0.9f);

  const std::vector<std::array<std::int16_t, 4>> too_few(v.voxel_count() - 1);
  EXPECT_THROW(add_gradient_ranges(from_snorm, too_few), std::invalid_argument);
}

}  // namespace
// The stored step rounds halves away from zero, exactly as std::lround: every float in [-1, 1]
// whose product with 32767 is a half or next to one, and a sweep of the range.
TEST(GradientVolume, Snorm16RoundsAsLround) {
  const auto expect_lround = [](float v) {
    ASSERT_EQ(GradientVolume::snorm16(v), static_cast<std::int16_t>(std::lround(v * 32767.f))) << v;
  };
  for (int k = -32767; k < 32767; ++k) {
    const float tie = (static_cast<float>(k) + 0.5f) / 32767.f;
    for (float v : {tie, std::nextafter(tie, -2.f), std::nextafter(tie, 2.f), static_cast<float>(k) / 32767.f}) expect_lround(v);
  }
  for (int i = -100000; i <= 100000; ++i) expect_lround(static_cast<float>(i) / 100000.f);
  expect_lround(0.49999997f / 32767.f);
  expect_lround(-0.f);
}

}  // namespace tfwb
