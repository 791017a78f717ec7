// MetaImage reader against MetaIO's rules: LOCAL, detached, LIST and pattern data files,
// zlib compression, byte order, HeaderSize, text data, and a line number for every refusal.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/metaimage_reader.h"
#include "classify/io/volume_io.h"
#include "support/byte_order.h"
#include "support/expect_error.h"
#include "support/temp_folder_test.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

using test::big_endian_if;
using test::bytes_in_order;
using test::expect_error;
using test::position_is;

// What MetaIO writes for CompressedData = True: a zlib (not gzip) stream.
std::vector<std::byte> zlib_compress(const std::vector<std::byte>& data) {
  uLongf size = compressBound(static_cast<uLong>(data.size()));
  std::vector<std::byte> out(size);
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data.data()),
                      static_cast<uLong>(data.size()), 6),
            Z_OK);
  out.resize(size);
  return out;
}

std::vector<std::byte> concat(const std::string& text, const std::vector<std::byte>& data = {}) {
  std::vector<std::byte> out(text.size());
  if (!text.empty()) std::memcpy(out.data(), text.data(), text.size());
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

std::vector<std::uint8_t> ramp(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(3 * i + 1);
  return v;
}

const std::string kHeader3 =  // 4 x 3 x 2 unsigned char
    "ObjectType = Image\nNDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\n";

class MetaImageTest : public test::TempFolderTest {
 protected:
  using TempFolderTest::write;
  std::string write(const std::string& name, const std::string& text) { return write(name, concat(text)); }
  void expect_ramp(const Volume& v, std::size_t n = 24) {
    const auto expected = ramp(n);
    ASSERT_EQ(v.voxel_count(), n);
    for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(v.value(i), expected[i]) << i;
  }
  // A header whose line `line` (1-based) should be named by the error.
  void expect_header_error(const std::string& header, std::size_t line, const std::string& message_part) {
    const std::string path = write("bad.mhd", header);
    write("bad.raw", concat("", std::vector<std::byte>(24)));
    expect_error([&] { read_metaimage(path); }, path, position_is(line ? line_position(line) : std::string()),
                 message_part);
  }
};

template <class T>
void check_local_type(const char* met, ScalarType type,
                      const std::function<std::string(const std::string&, const std::vector<std::byte>&)>& write) {
  std::vector<T> values = {T(0), T(1), std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest(), T(9), T(10)};
  if constexpr (std::is_floating_point_v<T>) values[5] = T(2.5);
  for (bool msb : {false, true}) {
    const std::string header = std::string("NDims = 3\nDimSize = 3 2 1\nElementType = ") + met +
                               "\nElementByteOrderMSB = " + (msb ? "True" : "False") +
                               "\nElementDataFile = LOCAL\n";
    const Volume v =
        read_metaimage(write(std::string(met) + ".mha", concat(header, bytes_in_order(values, big_endian_if(msb)))));
    ASSERT_EQ(v.type(), type) << met;
    for (std::size_t i = 0; i < values.size(); ++i)
      EXPECT_EQ(v.voxels<T>()[i], values[i]) << met << (msb ? " MSB" : " LSB") << " voxel " << i;
  }
}

}  // namespace

TEST_F(MetaImageTest, LocalDataInEveryElementTypeAndByteOrder) {
  auto w = [this](const std::string& n, const std::vector<std::byte>& b) { return write(n, b); };
  check_local_type<std::uint8_t>("MET_UCHAR", ScalarType::U8, w);
  check_local_type<std::int8_t>("MET_CHAR", ScalarType::I8, w);
  check_local_type<std::uint16_t>("MET_USHORT", ScalarType::U16, w);
  check_local_type<std::int16_t>("MET_SHORT", ScalarType::I16, w);
  check_local_type<std::uint32_t>("MET_UINT", ScalarType::U32, w);
  check_local_type<std::int32_t>("MET_INT", ScalarType::I32, w);
  check_local_type<float>("MET_FLOAT", ScalarType::F32, w);
  check_local_type<double>("MET_DOUBLE", ScalarType::F64, w);
  // metaTypes.h: MET_LONG and MET_ULONG are 32-bit.
  check_local_type<std::int32_t>("MET_LONG", ScalarType::I32, w);
  check_local_type<std::uint32_t>("MET_ULONG", ScalarType::U32, w);
}

TEST_F(MetaImageTest, DetachedDataWithSpacingOriginAndUnknownFieldsSkipped) {
  const std::vector<std::int16_t> stored{-5, 0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50,
                                         55, 60, 65, 70, 75, 80, 85, 90, 95, 100, 105, -32768};
  write("vol.raw", concat("", bytes_in_order(stored, Endian::Big)));
  const std::string path = write("vol.mhd",
                                 "ObjectType = Image\r\n"
                                 "NDims = 3\r\n"
                                 "BinaryData = True\r\n"
                                 "BinaryDataByteOrderMSB = True\r\n"
                                 "CompressedData = False\r\n"
                                 "TransformMatrix = 1 0 0 0 1 0 0 0 1\r\n"
                                 "Offset = -12.5 4 1e1\r\n"
                                 "CenterOfRotation = 0 0 0\r\n"
                                 "AnatomicalOrientation = RAI\r\n"
                                 "ElementSpacing = 0.5 0.25 4.000000e+000\r\n"
                                 "MyOwnField : anything at all\r\n"
                                 "DimSize = 4 3 2\r\n"
                                 "ElementType = MET_SHORT\r\n"
                                 "ElementDataFile = vol.raw\r\n");
  const Volume v = load_volume(path);
  EXPECT_EQ(v.dims(), (Dims{4, 3, 2}));
  EXPECT_EQ(v.type(), ScalarType::I16);
  EXPECT_EQ(v.spacing_mm(), (Vec3d{0.5, 0.25, 4.0}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{-12.5, 4.0, 10.0}));
  EXPECT_EQ(v.voxels<std::int16_t>()[0], -5);
  EXPECT_EQ(v.voxels<std::int16_t>()[22], 105);
  EXPECT_EQ(v.voxels<std::int16_t>()[23], -32768);
}

TEST_F(MetaImageTest, ElementSizeStandsInForSpacingAndOriginBeatsOffsetBeatsPosition) {
  write("d.raw", concat("", bytes_in_order(ramp(24), Endian::Little)));
  Volume v = read_metaimage(write("a.mhd", kHeader3 + "ElementSize = 2 3 4\nElementDataFile = d.raw\n"));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{2, 3, 4}));
  v = read_metaimage(write("b.mhd", kHeader3 + "ElementSize = 2 3 4\nElementSpacing = 1 1 0.5\nElementDataFile = d.raw\n"));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{1, 1, 0.5}));
  v = read_metaimage(write("c.mhd", kHeader3 + "Origin = 7 8 9\nPosition = 1 2 3\nOffset = 4 5 6\nElementDataFile = d.raw\n"));
  EXPECT_EQ(v.origin_mm(), (Vec3d{7, 8, 9}));
  v = read_metaimage(write("e.mhd", kHeader3 + "Position = 1 2 3\nOffset = 4 5 6\nElementDataFile = d.raw\n"));
  EXPECT_EQ(v.origin_mm(), (Vec3d{4, 5, 6}));
  v = read_metaimage(write("f.mhd", kHeader3 + "ElementDataFile = d.raw\n"));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{1, 1, 1}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{0, 0, 0}));
  expect_ramp(v);
}

TEST_F(MetaImageTest, TwoDimensionalImageIsOneSlice) {
  const Volume v = read_metaimage(write("s.mha", concat("NDims = 2\nDimSize = 6 4\nElementSpacing = 0.5 0.5\n"
                                                        "Offset = 1 2\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n",
                                                        bytes_in_order(ramp(24), Endian::Little))));
  EXPECT_EQ(v.dims(), (Dims{6, 4, 1}));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{0.5, 0.5, 1.0}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{1, 2, 0}));
  expect_ramp(v);
}

TEST_F(MetaImageTest, CompressedLocalAndDetachedData) {
  const auto z = zlib_compress(bytes_in_order(ramp(24), Endian::Little));
  // With CompressedDataSize, bytes after the stream are not read.
  auto padded = z;
  padded.resize(z.size() + 9, std::byte{0x77});
  expect_ramp(read_metaimage(write("c1.mha", concat(kHeader3 + "CompressedData = True\nCompressedDataSize = " +
                                                        std::to_string(z.size()) + "\nElementDataFile = LOCAL\n",
                                                    padded))));
  // Without it, the stream runs to the end of the file.
  expect_ramp(read_metaimage(write("c2.mha", concat(kHeader3 + "CompressedData = True\nElementDataFile = LOCAL\n", z))));
  write("c3.zraw", z);
  expect_ramp(read_metaimage(write("c3.mhd", kHeader3 + "CompressedData = True\nElementDataFile = c3.zraw\n")));

  // Multi-byte compressed data is swapped after inflating.
  const std::vector<std::uint16_t> wide = {1, 2, 3, 65535, 256, 7};
  const Volume w = read_metaimage(
      write("c4.mha", concat("NDims = 3\nDimSize = 3 2 1\nElementType = MET_USHORT\nElementByteOrderMSB = True\n"
                             "CompressedData = True\nElementDataFile = LOCAL\n",
                             zlib_compress(bytes_in_order(wide, Endian::Big)))));
  for (std::size_t i = 0; i < wide.size(); ++i) EXPECT_EQ(w.voxels<std::uint16_t>()[i], wide[i]);
}

TEST_F(MetaImageTest, CompressedDataErrors) {
  const auto z = zlib_compress(bytes_in_order(ramp(24), Endian::Little));
  const std::string text = kHeader3 + "CompressedData = True\nCompressedDataSize = 100000\nElementDataFile = LOCAL\n";
  const std::string big = write("big.mha", concat(text, z));
  expect_error([&] { read_metaimage(big); }, big, position_is("byte " + std::to_string(text.size())),
               "CompressedDataSize is 100000 but only " + std::to_string(z.size()) + " bytes follow the header");
  auto cut = z;
  cut.resize(z.size() / 2);
  const std::string truncated = write("cut.mha", concat(kHeader3 + "CompressedData = True\nElementDataFile = LOCAL\n", cut));
  expect_error([&] { read_metaimage(truncated); }, truncated, position_is(""), "compressed data");
  const std::string junk = write("junk.mha", concat(kHeader3 + "CompressedData = True\nElementDataFile = LOCAL\n",
                                                    std::vector<std::byte>(40, std::byte{0x42})));
  expect_error([&] { read_metaimage(junk); }, junk, position_is(""), "compressed data is corrupt");
}

TEST_F(MetaImageTest, HeaderSizeSkipsBytesOrTakesTheDataFromTheEnd) {
  auto data = bytes_in_order(ramp(24), Endian::Little);
  auto with_header = data;
  with_header.insert(with_header.begin(), 100, std::byte{0xab});
  write("h.raw", with_header);
  expect_ramp(read_metaimage(write("h1.mhd", kHeader3 + "HeaderSize = 100\nElementDataFile = h.raw\n")));
  expect_ramp(read_metaimage(write("h2.mhd", kHeader3 + "HeaderSize = -1\nElementDataFile = h.raw\n")));
  // Without HeaderSize the longer file is refused, with a hint.
  const std::string h3 = write("h3.mhd", kHeader3 + "ElementDataFile = h.raw\n");
  expect_error([&] { read_metaimage(h3); }, (dir / "h.raw").string(), position_is("byte 0"),
               "data is too long: DimSize and ElementType need 24 bytes, the file holds 124 (HeaderSize = -1");
  // In a LOCAL file HeaderSize counts from the start of the file, as in MetaIO.
  const std::string text = kHeader3 + "HeaderSize = 200\nElementDataFile = LOCAL\n";
  auto local = concat(text);
  local.resize(200, std::byte{' '});
  local.insert(local.end(), data.begin(), data.end());
  expect_ramp(read_metaimage(write("h4.mha", local)));
  const std::string into = write("h5.mha", concat(kHeader3 + "HeaderSize = 10\nElementDataFile = LOCAL\n", data));
  expect_error([&] { read_metaimage(into); }, into, position_is("byte 10"), "points into the header text");
  const std::string past = write("h6.mhd", kHeader3 + "HeaderSize = 5000\nElementDataFile = h.raw\n");
  expect_error([&] { read_metaimage(past); }, (dir / "h.raw").string(), position_is(""),
               "past the end of the file (124 bytes)");
  const std::string both = write("h7.mhd", kHeader3 + "HeaderSize = -1\nCompressedData = True\nElementDataFile = h.raw\n");
  expect_error([&] { read_metaimage(both); }, both, position_is(line_position(5)),
               "cannot be combined with CompressedData");
}

TEST_F(MetaImageTest, ListOfSliceFiles) {
  const auto values = ramp(24);
  for (int z = 0; z < 2; ++z)
    write("slice_" + std::to_string(z) + ".raw",
          concat("", std::vector<std::byte>(reinterpret_cast<const std::byte*>(values.data()) + 12 * z,
                                            reinterpret_cast<const std::byte*>(values.data()) + 12 * (z + 1))));
  expect_ramp(read_metaimage(write("l1.mhd", kHeader3 + "ElementDataFile = LIST\nslice_0.raw\n\n  slice_1.raw  \n")));
  expect_ramp(read_metaimage(write("l2.mhd", kHeader3 + "ElementDataFile = LIST 2D\r\nslice_0.raw\r\nslice_1.raw\r\n")));
  // LIST 1D: one row per file.
  std::string rows;
  for (int r = 0; r < 6; ++r) {
    write("row" + std::to_string(r) + ".raw",
          concat("", std::vector<std::byte>(reinterpret_cast<const std::byte*>(values.data()) + 4 * r,
                                            reinterpret_cast<const std::byte*>(values.data()) + 4 * (r + 1))));
    rows += "row" + std::to_string(r) + ".raw\n";
  }
  expect_ramp(read_metaimage(write("l3.mhd", kHeader3 + "ElementDataFile = LIST 1D\n" + rows)));
  write("all.raw", concat("", bytes_in_order(values, Endian::Little)));
  expect_ramp(read_metaimage(write("l4.mhd", kHeader3 + "ElementDataFile = LIST 3D\nall.raw\n")));

  expect_header_error(kHeader3 + "ElementDataFile = LIST\nslice_0.raw\n", 5, "LIST names 1 files but DimSize needs 2");
  expect_header_error(kHeader3 + "ElementDataFile = LIST\na\nb\nc\n", 8, "more file names than the 2");
  expect_header_error(kHeader3 + "ElementDataFile = LIST 4D\na\n", 5, "must be 1D..3D");
  const std::string missing = write("l5.mhd", kHeader3 + "ElementDataFile = LIST\nslice_0.raw\nnot_there.raw\n");
  expect_error([&] { read_metaimage(missing); }, missing, position_is(line_position(7)), "data file 'not_there.raw'");
  // A listed file of the wrong size is named itself.
  write("short.raw", concat("", std::vector<std::byte>(5)));
  const std::string bad_slice = write("l6.mhd", kHeader3 + "ElementDataFile = LIST\nslice_0.raw\nshort.raw\n");
  expect_error([&] { read_metaimage(bad_slice); }, (dir / "short.raw").string(), position_is("byte 0"),
               "data is short: DimSize and ElementType need 12 bytes, the file holds 5");
}

TEST_F(MetaImageTest, NumberedFilePattern) {
  const auto values = ramp(24);
  auto slice = [&](int z) {
    return concat("", std::vector<std::byte>(reinterpret_cast<const std::byte*>(values.data()) + 12 * z,
                                             reinterpret_cast<const std::byte*>(values.data()) + 12 * (z + 1)));
  };
  write("im001.raw", slice(0));
  write("im002.raw", slice(1));
  expect_ramp(read_metaimage(write("p1.mhd", kHeader3 + "ElementDataFile = im%03d.raw 1 2 1\n")));
  expect_ramp(read_metaimage(write("p2.mhd", kHeader3 + "ElementDataFile = im%03d.raw\n")));  // default 1, step 1
  write("s4.raw", slice(0));
  write("s8.raw", slice(1));
  expect_ramp(read_metaimage(write("p3.mhd", kHeader3 + "ElementDataFile = s%d.raw 4 8 4\n")));
  write("b10.raw", slice(0));
  write("b9.raw", slice(1));
  expect_ramp(read_metaimage(write("p4.mhd", kHeader3 + "ElementDataFile = b%d.raw 10 9 -1\n")));

  expect_header_error(kHeader3 + "ElementDataFile = im%03d.raw 1 5 1\n", 5, "do not give the 2 files");
  expect_header_error(kHeader3 + "ElementDataFile = im%03d.raw 1 2 0\n", 5, "step of the ElementDataFile pattern is 0");
  expect_header_error(kHeader3 + "ElementDataFile = im%s.raw 1 2 1\n", 5, "unsupported file name pattern");
  expect_header_error(kHeader3 + "ElementDataFile = im%d_%d.raw 1 2 1\n", 5, "exactly one %d");
  expect_header_error(kHeader3 + "ElementDataFile = im%d.raw one 2 1\n", 5, "'one' in the ElementDataFile pattern");
}

// Pattern numbers at the ends of int64 were divided and multiplied in int64: a range from 0 down
// to INT64_MIN in steps of -1 trapped (SIGFPE), and a step that carries the count past INT64_MAX
// overflowed. Each is a clear refusal naming the line now, in either order.
TEST_F(MetaImageTest, PatternNumbersAtTheEndsOfInt64AreRefusedNotOverflowed) {
  expect_header_error(kHeader3 + "ElementDataFile = s%d.raw 0 -9223372036854775808 -1\n", 5, "do not give the 2 files");
  expect_header_error(kHeader3 + "ElementDataFile = s%d.raw -9223372036854775808 0 1\n", 5, "do not give the 2 files");
  expect_header_error(kHeader3 + "ElementDataFile = s%d.raw -9223372036854775808 9223372036854775807 1\n", 5,
                      "do not give the 2 files");
  expect_header_error(kHeader3 + "ElementDataFile = s%d.raw 9223372036854775807\n", 5, "go past the largest file number");
  // Numbers at the ends of int64 that do give the two files are read: INT64_MIN and INT64_MIN +
  // INT64_MAX = -1, and INT64_MIN with the default step.
  write("a-9223372036854775808.raw", concat("", std::vector<std::byte>(12)));
  write("a-1.raw", concat("", std::vector<std::byte>(12)));
  write("a-9223372036854775807.raw", concat("", std::vector<std::byte>(12)));
  EXPECT_EQ(read_metaimage(write("ends.mhd", kHeader3 + "ElementDataFile = a%d.raw -9223372036854775808 -1 "
                                                        "9223372036854775807\n"))
                .byte_size(),
            24u);
  EXPECT_EQ(read_metaimage(write("min.mhd", kHeader3 + "ElementDataFile = a%d.raw -9223372036854775808\n")).byte_size(), 24u);
}

TEST_F(MetaImageTest, TextData) {
  const Volume v = read_metaimage(write("t.mha", "NDims = 3\nDimSize = 2 2 1\nElementType = MET_SHORT\n"
                                                 "BinaryData = False\nElementByteOrderMSB = True\n"
                                                 "ElementDataFile = LOCAL\n-3 7\n  32767\t-32768\n"));
  EXPECT_EQ(v.voxels<std::int16_t>()[0], -3);
  EXPECT_EQ(v.voxels<std::int16_t>()[1], 7);
  EXPECT_EQ(v.voxels<std::int16_t>()[2], 32767);
  EXPECT_EQ(v.voxels<std::int16_t>()[3], -32768);
  const Volume f = read_metaimage(write("f.mha", "NDims = 2\nDimSize = 3 1\nElementType = MET_FLOAT\nBinaryData = False\n"
                                                 "ElementDataFile = LOCAL\n0.5 -1e3 2\n"));
  EXPECT_FLOAT_EQ(f.voxels<float>()[1], -1000.0f);

  // Errors name the byte offset of the offending value (or of the data for a wrong count).
  auto text_file = [&](const std::string& name, const char* type, const char* dims, const std::string& data,
                       std::size_t* data_start) {
    const std::string header = std::string("NDims = 2\nDimSize = ") + dims + "\nElementType = " + type +
                               "\nBinaryData = False\nElementDataFile = LOCAL\n";
    *data_start = header.size();
    return write(name, header + data);
  };
  std::size_t at = 0;
  const std::string overflow = text_file("o.mha", "MET_UCHAR", "2 1", "12 256\n", &at);
  expect_error([&] { read_metaimage(overflow); }, overflow, position_is("byte " + std::to_string(at + 3)),
               "text value 1 '256' is not a valid u8");
  const std::string fraction = text_file("fr.mha", "MET_INT", "2 1", "1.5 2\n", &at);
  expect_error([&] { read_metaimage(fraction); }, fraction, position_is("byte " + std::to_string(at)),
               "'1.5' is not a valid i32");
  const std::string few = text_file("few.mha", "MET_INT", "2 2", "1 2 3\n", &at);
  expect_error([&] { read_metaimage(few); }, few, position_is("byte " + std::to_string(at)),
               "text data holds 3 values but DimSize needs 4");
  const std::string many = text_file("many.mha", "MET_INT", "1 1", "1  2\n", &at);
  expect_error([&] { read_metaimage(many); }, many, position_is("byte " + std::to_string(at + 3)),
               "more than the 1 values");
  expect_header_error(kHeader3 + "BinaryData = False\nCompressedData = True\nElementDataFile = bad.raw\n", 7,
                      "compressed text");
}

TEST_F(MetaImageTest, IntensityFunctionBecomesTheValueMapping) {
  const Volume v = read_metaimage(write("i.mha", concat(kHeader3 + "ElementToIntensityFunctionSlope = 0.5\n"
                                                                   "ElementToIntensityFunctionOffset = -100\n"
                                                                   "ElementDataFile = LOCAL\n",
                                                        bytes_in_order(ramp(24), Endian::Little))));
  EXPECT_EQ(v.type(), ScalarType::U8);
  EXPECT_DOUBLE_EQ(v.value(5), ramp(24)[5] * 0.5 - 100.0);
}

TEST_F(MetaImageTest, DataShorterOrLongerThanTheHeaderSays) {
  const std::string text = kHeader3 + "ElementDataFile = LOCAL\n";
  const std::string shorter = write("short.mha", concat(text, std::vector<std::byte>(23)));
  expect_error([&] { read_metaimage(shorter); }, shorter, position_is("byte " + std::to_string(text.size())),
               "data is short: DimSize and ElementType need 24 bytes, the file holds 23");
  const std::string longer = write("long.mha", concat(text, std::vector<std::byte>(25)));
  expect_error([&] { read_metaimage(longer); }, longer, position_is("byte " + std::to_string(text.size())),
               "data is too long");
}

TEST_F(MetaImageTest, MissingFiles) {
  const std::string missing = (dir / "nope.mhd").string();
  expect_error([&] { read_metaimage(missing); }, missing, position_is(""), "does not exist");
  const std::string path = write("m.mhd", kHeader3 + "ElementDataFile = nope.raw\n");
  expect_error([&] { read_metaimage(path); }, path, position_is(line_position(5)), "data file 'nope.raw'");
  expect_error([&] { read_metaimage(path); }, path, position_is(line_position(5)), "does not exist");
}

TEST_F(MetaImageTest, MalformedHeaderLinesNameTheLine) {
  expect_header_error("NDims = 3\nDimSize 4 3 2\n", 2, "expected 'Key = Value', found 'DimSize 4 3 2'");
  expect_header_error("NDims = 3\n = 4\n", 2, "has no key");
  expect_header_error("NDims = 3\nDimSize =\n", 2, "DimSize has no value");
  expect_header_error("NDims = three\n", 1, "NDims 'three' is not an integer");
  expect_header_error("NDims = 3\nDimSize = 4 3x 2\n", 2, "DimSize value '3x' is not a finite number");
  expect_header_error("NDims = 3\nDimSize = 4 3\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", 2,
                      "DimSize has 2 values but NDims is 3");
  expect_header_error(kHeader3 + "ElementSpacing = 1 1 1 1\nElementDataFile = bad.raw\n", 5,
                      "ElementSpacing has 4 values but NDims is 3");
  expect_header_error(kHeader3 + "ElementSpacing = 1 nan 1\nElementDataFile = bad.raw\n", 5, "'nan' is not a finite");
  expect_header_error(kHeader3 + "ElementSpacing = 1 0 1\nElementDataFile = bad.raw\n", 5, "must be positive");
  expect_header_error(kHeader3 + "Offset = 1 2\nElementDataFile = bad.raw\n", 5, "Offset has 2 values");
  expect_header_error(kHeader3 + "ElementByteOrderMSB = Maybe\n", 5, "expected True or False");
  expect_header_error(kHeader3 + "HeaderSize = -2\n", 5, "HeaderSize '-2' is not a byte count");
  expect_header_error(kHeader3 + "CompressedDataSize = 1.5\n", 5, "CompressedDataSize '1.5' is not a byte count");
  expect_header_error(kHeader3 + "NDims = 3\n", 5, "NDims is given twice (first on line 2)");
  expect_header_error(kHeader3 + "elementspacing = 1 1 1\n", 5, "case-sensitive: 'elementspacing' should be written ElementSpacing");
  expect_header_error(kHeader3 + "ElementByteOrderMSB = True\nBinaryDataByteOrderMSB = False\n", 6, "disagree");
}

TEST_F(MetaImageTest, UnknownAndUnsupportedValuesNameTheLine) {
  const std::string start = "NDims = 3\nDimSize = 4 3 2\n";
  expect_header_error(start + "ElementType = MET_UNSIGNED\n", 3, "unknown ElementType 'MET_UNSIGNED'");
  expect_header_error(start + "ElementType = MET_LONG_LONG\n", 3, "unsupported ElementType MET_LONG_LONG (64-bit integers)");
  expect_header_error(start + "ElementType = MET_ULONG_LONG\n", 3, "64-bit integers");
  expect_header_error(start + "ElementType = MET_FLOAT_MATRIX\n", 3, "unsupported ElementType");
  expect_header_error("ObjectType = Tube\n", 1, "only Image objects");
  expect_header_error(kHeader3 + "ElementNumberOfChannels = 3\n", 5, "one channel");
  expect_header_error(kHeader3 + "ElementNumberOfChannels = 0\n", 5, "not a positive integer");
  expect_header_error("NDims = 11\n", 1, "must be 1..10");
  expect_header_error("NDims = 1\nDimSize = 24\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", 1,
                      "one-dimensional");
  expect_header_error("NDims = 4\nDimSize = 4 3 2 2\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", 2,
                      "only one 3-D volume");
}

TEST_F(MetaImageTest, FourDimensionsOfWhichTheLastIsOneAreAVolume) {
  write("four.raw", concat("", bytes_in_order(ramp(24), Endian::Little)));
  const Volume v = read_metaimage(write("four.mhd", "NDims = 4\nDimSize = 4 3 2 1\nElementSpacing = 1 2 3 9\n"
                                                    "ElementType = MET_UCHAR\nElementDataFile = four.raw\n"));
  EXPECT_EQ(v.dims(), (Dims{4, 3, 2}));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{1, 2, 3}));
  expect_ramp(v);
}

TEST_F(MetaImageTest, MissingRequiredFieldsAndFieldsAfterElementDataFile) {
  expect_header_error(kHeader3, 0, "ElementDataFile is missing");
  expect_header_error("DimSize = 4 3 2\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", 3, "NDims is missing");
  expect_header_error("NDims = 3\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", 3, "DimSize is missing");
  expect_header_error("NDims = 3\nDimSize = 4 3 2\nElementDataFile = bad.raw\n", 3, "ElementType is missing");
  expect_header_error(kHeader3 + "ElementDataFile = bad.raw\nElementSpacing = 1 1 1\n", 6,
                      "ElementDataFile must be the last field, but 'ElementSpacing = 1 1 1' follows it");
}

TEST_F(MetaImageTest, ZeroAndOverflowingDimSize) {
  expect_header_error("NDims = 3\nDimSize = 4 0 2\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", 2,
                      "DimSize value 0.000000 (axis 1) is not a positive integer");
  expect_header_error("NDims = 3\nDimSize = 4 -3 2\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", 2,
                      "not a positive integer");
  expect_header_error("NDims = 3\nDimSize = 4 2.5 2\nElementType = MET_UCHAR\nElementDataFile = bad.raw\n", 2,
                      "not a positive integer");
  expect_header_error("NDims = 3\nDimSize = 4000000 4000000 4000000\nElementType = MET_DOUBLE\nElementDataFile = bad.raw\n",
                      0, "overflows");
}

TEST_F(MetaImageTest, HeaderSizeAndCompressionApplyToEachListedFile) {
  const auto values = ramp(24);
  std::string names;
  for (int z = 0; z < 2; ++z) {
    std::vector<std::byte> slice(reinterpret_cast<const std::byte*>(values.data()) + 12 * z,
                                 reinterpret_cast<const std::byte*>(values.data()) + 12 * (z + 1));
    auto with_header = slice;
    with_header.insert(with_header.begin(), 7, std::byte{0xcd});
    write("hz" + std::to_string(z) + ".raw", with_header);
    write("cz" + std::to_string(z) + ".zraw", zlib_compress(slice));
  }
  expect_ramp(read_metaimage(write("lh.mhd", kHeader3 + "HeaderSize = 7\nElementDataFile = LIST\nhz0.raw\nhz1.raw\n")));
  expect_ramp(read_metaimage(write("lt.mhd", kHeader3 + "HeaderSize = -1\nElementDataFile = LIST\nhz0.raw\nhz1.raw\n")));
  expect_ramp(read_metaimage(write("lc.mhd", kHeader3 + "CompressedData = True\nElementDataFile = LIST\ncz0.zraw\ncz1.zraw\n")));
}
