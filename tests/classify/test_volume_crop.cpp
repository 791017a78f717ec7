// Cropping and block-averaging volumes, checked by hand on small volumes: the kept voxels, the
// means and their rounding, the moved origin along oriented axes, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "classify/io/volume_crop.h"
#include "support/expect_error.h"
#include "support/orientation_support.h"
#include "support/test_nrrd_support.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

// value = x + 10 y + 100 z on a 4 x 3 x 2 grid, spacing 2, 3, 4, origin (10, 20, 30), axes
// turned a quarter about z (x runs along y, y along -x) in RAS, mapped by 0.5 and -3.
Volume ramp() {
  std::vector<std::int16_t> values;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) values.push_back(static_cast<std::int16_t>(x + 10 * y + 100 * z));
  Volume v = volume_of<std::int16_t>({4, 3, 2}, values, {2, 3, 4}, {10, 20, 30});
  v.set_source("ramp.nii");
  v.set_value_mapping(0.5, -3.0);
  v.mutable_metadata().space = "RAS";
  v.mutable_metadata().axes = {{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}};
  v.mutable_metadata().units = "HU";
  return v;
}

}  // namespace

TEST(VolumeCrop, KeepsTheBoxAndMovesTheOriginAlongTheAxes) {
  const Volume v = ramp();
  const Volume c = crop_volume(v, {{1, 1, 1}, {3, 3, 2}});
  ASSERT_EQ(c.dims(), (Dims{2, 2, 1}));
  const std::vector<std::int16_t> expected{111, 112, 121, 122};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(c.voxels<std::int16_t>()[i], expected[i]) << i;
  // One voxel along each axis: 2 mm along +y, 3 mm along -x, 4 mm along +z.
  EXPECT_EQ(c.origin_mm(), (Vec3d{7, 22, 34}));
  EXPECT_EQ(c.spacing_mm(), v.spacing_mm());
  EXPECT_EQ(c.scale(), 0.5);
  EXPECT_EQ(c.offset(), -3.0);
  EXPECT_EQ(c.metadata().space, "RAS");
  EXPECT_EQ(c.metadata().axes, v.metadata().axes);
  EXPECT_EQ(c.metadata().units, "HU");
  EXPECT_EQ(c.source(), "ramp.nii");
  // The whole box is the volume itself.
  EXPECT_TRUE(same_bytes(crop_volume(v, {{0, 0, 0}, {4, 3, 2}}), v));
}

TEST(VolumeCrop, RefusesEmptyBoxesAndBoxesPastTheVolume) {
  const Volume v = ramp();
  expect_error([&] { crop_volume(v, {{2, 0, 0}, {2, 3, 2}}); }, "ramp.nii", "the crop box 2:2 along x is empty");
  expect_error([&] { crop_volume(v, {{0, 2, 0}, {4, 1, 2}}); }, "ramp.nii", "the crop box 2:1 along y is empty");
  expect_error([&] { crop_volume(v, {{0, 0, 0}, {4, 3, 3}}); }, "ramp.nii",
               "the crop box 0:3 along z reaches past the volume's 2 voxels (0:2 keeps them all)");
}

TEST(VolumeDownsample, AveragesBlocksAndTheLastPartialOnes) {
  const Volume v = ramp();
  const Volume d = downsample_volume(v, 2);
  ASSERT_EQ(d.dims(), (Dims{2, 2, 1}));
  // Block means by hand: x pairs (0,1) and (2,3); y pairs (0,1) and (2); z pair (0,1).
  // (0+1+10+11+100+101+110+111)/8 = 55.5 -> 56; (2+3+12+13+102+103+112+113)/8 = 57.5 -> 58;
  // (20+21+120+121)/4 = 70.5 -> 71; (22+23+122+123)/4 = 72.5 -> 73 (halves away from zero).
  const std::vector<std::int16_t> expected{56, 58, 71, 73};
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(d.voxels<std::int16_t>()[i], expected[i]) << i;
  EXPECT_EQ(d.spacing_mm(), (Vec3d{4, 6, 8}));
  // The first block's centre: half a voxel along each axis, 1 mm along +y, 1.5 along -x, 2 along +z.
  EXPECT_EQ(d.origin_mm(), (Vec3d{8.5, 21, 32}));
  EXPECT_EQ(d.scale(), 0.5);
  EXPECT_EQ(d.metadata().axes, v.metadata().axes);
  // A factor larger than an axis: one block, centred on what it has.
  const Volume one = downsample_volume(v, 8);
  ASSERT_EQ(one.dims(), (Dims{1, 1, 1}));
  EXPECT_EQ(one.voxels<std::int16_t>()[0], 62);  // the mean of all 24 is 61.5
  // Centred on 4 x 3 x 2: 1.5 voxels (3 mm) along +y, 1 (3 mm) along -x, 0.5 (2 mm) along +z.
  EXPECT_EQ(one.origin_mm(), (Vec3d{7, 23, 32}));
}

TEST(VolumeDownsample, RoundsNegativeHalvesAwayFromZeroAndKeepsFloatsExact) {
  const Volume i = volume_of<std::int8_t>({4, 1, 1}, {-1, -2, -128, -127});
  const Volume di = downsample_volume(i, 2);
  EXPECT_EQ(di.voxels<std::int8_t>()[0], -2);    // -1.5
  EXPECT_EQ(di.voxels<std::int8_t>()[1], -128);  // -127.5
  const Volume u = volume_of<std::uint32_t>({3, 1, 1}, {4294967295u, 4294967294u, 7u});
  const Volume du = downsample_volume(u, 2);
  EXPECT_EQ(du.voxels<std::uint32_t>()[0], 4294967295u);  // 4294967294.5, rounded up, no overflow
  EXPECT_EQ(du.voxels<std::uint32_t>()[1], 7u);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Volume f = volume_of<float>({2, 2, 1}, {0.25f, 0.5f, 1.0f, nan});
  const Volume df = downsample_volume(f, 2);
  EXPECT_TRUE(std::isnan(df.voxels<float>()[0]));  // a NaN in a block makes its mean NaN
  const Volume g = volume_of<double>({3, 1, 1}, {0.1, 0.2, 0.7});
  const Volume dg = downsample_volume(g, 2);
  EXPECT_DOUBLE_EQ(dg.voxels<double>()[0], 0.15000000000000002);
  EXPECT_EQ(dg.voxels<double>()[1], 0.7);
}

TEST(VolumeDownsample, FactorOneIsTheVolumeAndZeroIsRefused) {
  const Volume v = ramp();
  const Volume same = downsample_volume(v, 1);
  EXPECT_TRUE(same_bytes(same, v));
  EXPECT_EQ(same.origin_mm(), v.origin_mm());
  EXPECT_EQ(same.spacing_mm(), v.spacing_mm());
  expect_error([&] { downsample_volume(v, 0); }, "ramp.nii", "at least 1, got 0");
}
