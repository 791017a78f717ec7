// GradientVolume::from_volume: the texels straight from the volume are those of the full field
// (from_field) texel for texel, and a g_max that is not positive and finite is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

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
