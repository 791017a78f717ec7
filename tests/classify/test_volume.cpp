// Volume: size checks, typed access, value mapping, value range and window.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "classify/error.h"
#include "classify/volume.h"

using namespace tfwb;

TEST(Volume, AllocatesNativeTypeAndReportsSizes) {
  Volume v({4, 3, 2}, ScalarType::I16, {0.5, 1.0, 2.0});
  EXPECT_EQ(v.voxel_count(), 24u);
  EXPECT_EQ(v.byte_size(), 48u);
  EXPECT_EQ(v.index(1, 2, 1), 1u + 4u * (2u + 3u * 1u));
  EXPECT_DOUBLE_EQ(v.spacing_mm()[2], 2.0);
  EXPECT_THROW(v.voxels<std::uint8_t>(), std::logic_error);
}

TEST(Volume, RejectsZeroOverflowingAndHugeDims) {
  EXPECT_THROW(Volume({0, 3, 2}, ScalarType::U8), Error);
  const std::size_t big = std::size_t{1} << 31;
  EXPECT_THROW(Volume({big, big, big}, ScalarType::F64), Error);  // overflows size_t
  try {
    check_volume_size({1u << 20, 1u << 20, 1u << 10}, ScalarType::U8, "huge.nrrd");  // 1 PiB
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "huge.nrrd");
    EXPECT_NE(std::string(e.what()).find("memory"), std::string::npos) << e.what();
  }
}

TEST(Volume, RejectsBadSpacing) {
  EXPECT_THROW(Volume({2, 2, 2}, ScalarType::U8, {1.0, 0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(Volume({2, 2, 2}, ScalarType::U8, {1.0, NAN, 1.0}), std::invalid_argument);
}

TEST(Volume, RangeAppliesScaleAndOffsetAndSkipsNonFinite) {
  Volume v({2, 2, 1}, ScalarType::F32);
  auto f = v.mutable_voxels<float>();
  f[0] = 1.0f;
  f[1] = std::numeric_limits<float>::quiet_NaN();
  f[2] = -3.0f;
  f[3] = std::numeric_limits<float>::infinity();
  EXPECT_DOUBLE_EQ(v.range().min, -3.0);
  EXPECT_DOUBLE_EQ(v.range().max, 1.0);
  EXPECT_EQ(v.range().nonfinite_count, 2u);
  v.set_value_mapping(-2.0, 10.0);  // data = stored * -2 + 10
  EXPECT_DOUBLE_EQ(v.range().min, 8.0);
  EXPECT_DOUBLE_EQ(v.range().max, 16.0);
  EXPECT_DOUBLE_EQ(v.value(2), 16.0);
}

TEST(Volume, AllNaNVolumeHasEmptyRange) {
  Volume v({3, 1, 1}, ScalarType::F64);
  for (double& x : v.mutable_voxels<double>()) x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(v.range().min, 0.0);
  EXPECT_EQ(v.range().max, 0.0);
  EXPECT_EQ(v.range().nonfinite_count, 3u);
}

TEST(ValueWindow, NormalizesClampsAndHandlesDegenerateWindows) {
  ValueWindow w{10.0, 20.0};
  EXPECT_FLOAT_EQ(w.normalize(15.0), 0.5f);
  EXPECT_FLOAT_EQ(w.normalize(-100.0), 0.0f);
  EXPECT_FLOAT_EQ(w.normalize(100.0), 1.0f);
  EXPECT_TRUE(std::isnan(w.normalize(NAN)));
  EXPECT_FLOAT_EQ((ValueWindow{5.0, 5.0}).normalize(5.0), 0.0f);
}
