// Raw reader: the user's dims, type, spacing, byte order and header size, and a file size
// that must match them exactly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/volume_io.h"
#include "support/byte_order.h"
#include "support/expect_error.h"
#include "support/temp_folder_test.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

using test::bytes_in_order;
using test::expect_error;

class RawTest : public test::TempFolderTest {
 protected:
  template <class T>
  void check_type(ScalarType type) {
    std::vector<T> values = {T(0), T(1), std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest(),
                             T(5), T(6), T(7), T(8), T(9), T(10), T(11), T(12)};
    if constexpr (std::is_floating_point_v<T>) values[4] = T(-0.125);
    for (Endian order : {Endian::Little, Endian::Big}) {
      for (std::size_t header : {std::size_t{0}, std::size_t{13}}) {
        auto bytes = bytes_in_order(values, order);
        bytes.insert(bytes.begin(), header, std::byte{0x5a});
        const std::string path = write("v.raw", bytes);
        RawOptions o;
        o.dims = {3, 2, 2};
        o.type = type;
        o.spacing_mm = {0.5, 1.0, 2.5};
        o.endian = order;
        o.header_bytes = header;
        const Volume v = read_raw(path, o);
        ASSERT_EQ(v.type(), type);
        EXPECT_EQ(v.dims(), (Dims{3, 2, 2}));
        EXPECT_EQ(v.spacing_mm(), (Vec3d{0.5, 1.0, 2.5}));
        const auto got = v.voxels<T>();
        for (std::size_t i = 0; i < values.size(); ++i)
          EXPECT_EQ(got[i], values[i]) << scalar_name(type) << (order == Endian::Big ? " big" : " little")
                                       << " header " << header << " voxel " << i;
      }
    }
  }
};

}  // namespace

TEST_F(RawTest, AllTypesBothByteOrdersWithAndWithoutHeader) {
  check_type<std::uint8_t>(ScalarType::U8);
  check_type<std::int8_t>(ScalarType::I8);
  check_type<std::uint16_t>(ScalarType::U16);
  check_type<std::int16_t>(ScalarType::I16);
  check_type<std::uint32_t>(ScalarType::U32);
  check_type<std::int32_t>(ScalarType::I32);
  check_type<float>(ScalarType::F32);
  check_type<double>(ScalarType::F64);
}

TEST_F(RawTest, LoadVolumeReadsAnyExtensionAsRawWhenGivenOptions) {
  const std::string path =
      write("scan.dat", bytes_in_order(std::vector<std::uint16_t>{1, 2, 3, 4, 5, 6, 7, 300}, Endian::Big));
  LoadOptions options;
  options.raw = RawOptions{{2, 2, 2}, ScalarType::U16, {1, 1, 1}, Endian::Big, 0};
  EXPECT_EQ(load_volume(path, options).voxels<std::uint16_t>()[7], 300);
  // Without options a .raw file is refused with a hint.
  expect_error([&] { load_volume((dir / "x.raw").string()); }, (dir / "x.raw").string(), "--dims and --type");
}

TEST_F(RawTest, ShortAndLongFilesAreRefusedWithBothSizes) {
  RawOptions o;
  o.dims = {4, 4, 4};
  o.type = ScalarType::I16;  // 128 bytes
  o.header_bytes = 10;
  const std::string short_file = write("short.raw", std::vector<std::byte>(137));
  expect_error([&] { read_raw(short_file, o); }, short_file, "file is 137 bytes but 10 header bytes + 4 x 4 x 4 i16 (128 bytes) need exactly 138; the file is too short");
  const std::string long_file = write("long.raw", std::vector<std::byte>(139));
  expect_error([&] { read_raw(long_file, o); }, long_file, "file is 139 bytes");
  expect_error([&] { read_raw(long_file, o); }, long_file, "too long: check --dims, --type and --header-bytes");
  const std::string exact = write("exact.raw", std::vector<std::byte>(138));
  EXPECT_NO_THROW(read_raw(exact, o));
}

TEST_F(RawTest, MissingFileAndFolder) {
  RawOptions o;
  o.dims = {1, 1, 1};
  const std::string missing = (dir / "missing.raw").string();
  expect_error([&] { read_raw(missing, o); }, missing, "does not exist");
  expect_error([&] { read_raw(dir.path().string(), o); }, dir.path().string(), "folder");
}

TEST_F(RawTest, ZeroOverflowingDimsAndBadSpacingAreRefused) {
  const std::string path = write("one.raw", std::vector<std::byte>(8));
  RawOptions o;
  o.dims = {2, 0, 4};
  expect_error([&] { read_raw(path, o); }, path, "axis 1 is zero");
  const std::size_t big = std::size_t{1} << 32;
  o.dims = {big, big, big};
  expect_error([&] { read_raw(path, o); }, path, "overflows");
  o.dims = {2, 2, 2};
  o.header_bytes = std::numeric_limits<std::size_t>::max() - 3;
  expect_error([&] { read_raw(path, o); }, path, "--header-bytes");
  o.header_bytes = 0;
  o.spacing_mm = {1.0, -1.0, 1.0};
  expect_error([&] { read_raw(path, o); }, path, "--spacing");
  o.spacing_mm = {1.0, 1.0, std::numeric_limits<double>::quiet_NaN()};
  expect_error([&] { read_raw(path, o); }, path, "--spacing");
}
