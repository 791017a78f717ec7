// NIfTI-1 reader against nifti1.h: both byte orders, all scalar datatypes, scaling, units,
// origin, extensions before vox_offset, gzip, the .hdr/.img pair, and every refusal.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/nifti_reader.h"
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
using test::put_in_order;
using test::position_containing;

// ---- A small NIfTI-1 writer, field by field from nifti1.h (offsets in bytes). ----
struct NiftiSpec {
  std::int32_t sizeof_hdr = 348;
  std::array<std::int16_t, 8> dim{3, 4, 3, 2, 1, 1, 1, 1};
  std::int16_t datatype = 2;  // UINT8
  std::int16_t bitpix = 8;
  std::array<float, 8> pixdim{1.0f, 0.5f, 0.75f, 2.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  float vox_offset = 352.0f;
  float scl_slope = 0.0f;
  float scl_inter = 0.0f;
  std::uint8_t xyzt_units = 2;  // NIFTI_UNITS_MM
  std::int16_t qform_code = 0;
  std::int16_t sform_code = 0;
  std::array<float, 3> qoffset{0, 0, 0};
  std::array<float, 3> srow_translation{0, 0, 0};
  std::string magic = std::string("n+1\0", 4);
  bool big_endian = false;
};

std::vector<std::byte> header_bytes(const NiftiSpec& s) {
  std::vector<std::byte> h(348, std::byte{0});
  const Endian be = big_endian_if(s.big_endian);
  put_in_order(h, 0, s.sizeof_hdr, be);
  for (std::size_t i = 0; i < 8; ++i) put_in_order(h, 40 + 2 * i, s.dim[i], be);
  put_in_order(h, 70, s.datatype, be);
  put_in_order(h, 72, s.bitpix, be);
  for (std::size_t i = 0; i < 8; ++i) put_in_order(h, 76 + 4 * i, s.pixdim[i], be);
  put_in_order(h, 108, s.vox_offset, be);
  put_in_order(h, 112, s.scl_slope, be);
  put_in_order(h, 116, s.scl_inter, be);
  h[123] = std::byte{s.xyzt_units};
  put_in_order(h, 252, s.qform_code, be);
  put_in_order(h, 254, s.sform_code, be);
  for (std::size_t i = 0; i < 3; ++i) put_in_order(h, 268 + 4 * i, s.qoffset[i], be);
  for (std::size_t i = 0; i < 3; ++i) put_in_order(h, 280 + 16 * i + 12, s.srow_translation[i], be);
  std::memcpy(h.data() + 344, s.magic.data(), std::min<std::size_t>(4, s.magic.size()));
  return h;
}

// Header, the 4-byte extension flag (plus `extension` bytes), padding up to vox_offset, data.
std::vector<std::byte> nii_file(const NiftiSpec& s, const std::vector<std::byte>& data,
                                const std::vector<std::byte>& extension = {}) {
  std::vector<std::byte> file = header_bytes(s);
  file.resize(352, std::byte{0});
  if (!extension.empty()) {
    file[348] = std::byte{1};
    file.insert(file.end(), extension.begin(), extension.end());
  }
  if (file.size() < static_cast<std::size_t>(s.vox_offset)) file.resize(static_cast<std::size_t>(s.vox_offset));
  file.insert(file.end(), data.begin(), data.end());
  return file;
}

std::vector<std::uint8_t> ramp_u8(std::size_t n) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>(i * 7 + 3);
  return v;
}

class NiftiTest : public test::TempFolderTest {
 protected:
  std::string write_u8(const std::string& name, const NiftiSpec& s) {
    return write(name, nii_file(s, bytes_in_order(ramp_u8(24), big_endian_if(s.big_endian))));
  }
};

}  // namespace

TEST_F(NiftiTest, ReadsDimsTypeSpacingAndValues) {
  NiftiSpec s;
  const std::string path = write("a.nii", nii_file(s, bytes_in_order(ramp_u8(24), Endian::Little)));
  const Volume v = read_nifti(path);
  EXPECT_EQ(v.dims(), (Dims{4, 3, 2}));
  EXPECT_EQ(v.type(), ScalarType::U8);
  EXPECT_DOUBLE_EQ(v.spacing_mm()[0], 0.5);
  EXPECT_DOUBLE_EQ(v.spacing_mm()[1], 0.75);
  EXPECT_DOUBLE_EQ(v.spacing_mm()[2], 2.0);
  EXPECT_EQ(v.source(), path);
  const auto expected = ramp_u8(24);
  for (std::size_t i = 0; i < 24; ++i) EXPECT_EQ(v.value(i), expected[i]) << i;
  EXPECT_DOUBLE_EQ(v.scale(), 1.0);
  EXPECT_DOUBLE_EQ(v.offset(), 0.0);
  // load_volume dispatches on the extension.
  EXPECT_EQ(load_volume(path).voxels<std::uint8_t>()[5], expected[5]);
}

// All eight scalar datatypes, written little- and big-endian, read back to the same values.
template <class T>
void check_type_both_orders(std::int16_t code, std::int16_t bits, ScalarType type,
                            const std::function<std::string(const std::string&, const std::vector<std::byte>&)>& write) {
  std::vector<T> values = {T(0), T(1), std::numeric_limits<T>::max(), std::numeric_limits<T>::lowest(), T(42), T(7)};
  if constexpr (std::is_floating_point_v<T>) values[5] = T(-1.25);
  for (bool big : {false, true}) {
    NiftiSpec s;
    s.dim = {3, 3, 2, 1, 1, 1, 1, 1};
    s.datatype = code;
    s.bitpix = bits;
    s.big_endian = big;
    const std::string name = std::string(scalar_name(type)) + (big ? "_be.nii" : "_le.nii");
    const Volume v = read_nifti(write(name, nii_file(s, bytes_in_order(values, big_endian_if(big)))));
    ASSERT_EQ(v.type(), type) << name;
    const auto got = v.voxels<T>();
    for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(got[i], values[i]) << name << " voxel " << i;
  }
}

TEST_F(NiftiTest, AllScalarDatatypesInBothByteOrders) {
  auto w = [this](const std::string& n, const std::vector<std::byte>& b) { return write(n, b); };
  check_type_both_orders<std::uint8_t>(2, 8, ScalarType::U8, w);
  check_type_both_orders<std::int16_t>(4, 16, ScalarType::I16, w);
  check_type_both_orders<std::int32_t>(8, 32, ScalarType::I32, w);
  check_type_both_orders<float>(16, 32, ScalarType::F32, w);
  check_type_both_orders<double>(64, 64, ScalarType::F64, w);
  check_type_both_orders<std::int8_t>(256, 8, ScalarType::I8, w);
  check_type_both_orders<std::uint16_t>(512, 16, ScalarType::U16, w);
  check_type_both_orders<std::uint32_t>(768, 32, ScalarType::U32, w);
}

TEST_F(NiftiTest, BigEndianHeaderFieldsAreSwapped) {
  NiftiSpec s;
  s.big_endian = true;
  s.dim = {3, 5, 4, 3, 1, 1, 1, 1};
  s.pixdim = {-1.0f, 1.5f, 2.5f, 3.5f, 0, 0, 0, 0};
  s.vox_offset = 400.0f;
  s.scl_slope = 0.5f;
  s.scl_inter = 1.0f;
  s.qform_code = 1;
  s.qoffset = {-10.0f, 20.0f, 30.5f};
  const Volume v = read_nifti(write("be.nii", nii_file(s, bytes_in_order(ramp_u8(60), Endian::Big))));
  EXPECT_EQ(v.dims(), (Dims{5, 4, 3}));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{1.5, 2.5, 3.5}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{-10.0, 20.0, 30.5}));
  EXPECT_DOUBLE_EQ(v.value(59), ramp_u8(60)[59] * 0.5 + 1.0);
}

TEST_F(NiftiTest, SclSlopeAndInterMapStoredValuesAndSlopeZeroMeansNone) {
  NiftiSpec s;
  s.datatype = 4;
  s.bitpix = 16;
  s.scl_slope = 2.0f;
  s.scl_inter = -10.0f;
  const std::vector<std::int16_t> stored = {0, 1, -3, 100, 5, 6, 7, 8, 9, 10, 11, 12,
                                            13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24};
  const Volume scaled = read_nifti(write("scaled.nii", nii_file(s, bytes_in_order(stored, Endian::Little))));
  EXPECT_EQ(scaled.type(), ScalarType::I16);  // the native type is kept
  EXPECT_DOUBLE_EQ(scaled.scale(), 2.0);
  EXPECT_DOUBLE_EQ(scaled.offset(), -10.0);
  EXPECT_DOUBLE_EQ(scaled.value(2), -16.0);
  EXPECT_DOUBLE_EQ(scaled.value(3), 190.0);
  EXPECT_EQ(scaled.voxels<std::int16_t>()[3], 100);
  EXPECT_DOUBLE_EQ(scaled.range().min, -16.0);
  EXPECT_DOUBLE_EQ(scaled.range().max, 190.0);

  for (float slope : {0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    s.scl_slope = slope;
    s.scl_inter = 50.0f;  // ignored along with the slope
    const Volume plain = read_nifti(write("plain.nii", nii_file(s, bytes_in_order(stored, Endian::Little))));
    EXPECT_DOUBLE_EQ(plain.scale(), 1.0) << slope;
    EXPECT_DOUBLE_EQ(plain.offset(), 0.0) << slope;
    EXPECT_DOUBLE_EQ(plain.value(3), 100.0) << slope;
  }
}

TEST_F(NiftiTest, NonFiniteInterWithARealSlopeIsRefused) {
  NiftiSpec s;
  s.scl_slope = 1.0f;
  s.scl_inter = std::numeric_limits<float>::quiet_NaN();
  const std::string path = write_u8("nan_inter.nii", s);
  expect_error([&] { read_nifti(path); }, path, position_containing("scl_inter"), "scl_inter is not finite");
}

TEST_F(NiftiTest, SkipsExtensionsBetweenHeaderAndVoxOffset) {
  NiftiSpec s;
  s.vox_offset = 352 + 32;
  // One extension: esize 32 (a multiple of 16), ecode 6 (comment), 24 bytes of text.
  std::vector<std::byte> ext(32, std::byte{'x'});
  put_in_order(ext, 0, std::int32_t{32}, Endian::Little);
  put_in_order(ext, 4, std::int32_t{6}, Endian::Little);
  const std::string path = write("ext.nii", nii_file(s, bytes_in_order(ramp_u8(24), Endian::Little), ext));
  const Volume v = read_nifti(path);
  const auto expected = ramp_u8(24);
  for (std::size_t i = 0; i < 24; ++i) EXPECT_EQ(v.value(i), expected[i]) << i;
}

TEST_F(NiftiTest, TrailingBytesAfterTheVoxelsAreAllowed) {
  NiftiSpec s;
  auto file = nii_file(s, bytes_in_order(ramp_u8(24), Endian::Little));
  file.resize(file.size() + 16, std::byte{0xee});
  const Volume v = read_nifti(write("trailing.nii", file));
  EXPECT_EQ(v.value(23), ramp_u8(24)[23]);
}

TEST_F(NiftiTest, ReadsGzipCompressedFiles) {
  NiftiSpec s;
  s.big_endian = true;
  s.datatype = 512;
  s.bitpix = 16;
  std::vector<std::uint16_t> values(24);
  for (std::size_t i = 0; i < 24; ++i) values[i] = static_cast<std::uint16_t>(1000 * i + 1);
  const auto file = nii_file(s, bytes_in_order(values, Endian::Big));
  const std::string path = write("z.nii.gz", gzip_bytes(file));
  const Volume v = load_volume(path);
  EXPECT_EQ(v.type(), ScalarType::U16);
  for (std::size_t i = 0; i < 24; ++i) EXPECT_EQ(v.voxels<std::uint16_t>()[i], values[i]);

  // A cut-off gzip stream is an error, not a partial volume.
  auto gz = gzip_bytes(file);
  gz.resize(gz.size() / 2);
  const std::string cut = write("cut.nii.gz", gz);
  expect_error([&] { read_nifti(cut); }, cut, position_containing(""), "compressed data");
}

TEST_F(NiftiTest, ReadsHdrImgPairsOpenedByEitherHalf) {
  NiftiSpec s;
  s.magic = std::string("ni1\0", 4);
  s.vox_offset = 0;
  s.datatype = 16;
  s.bitpix = 32;
  std::vector<float> values(24);
  for (std::size_t i = 0; i < 24; ++i) values[i] = 0.25f * static_cast<float>(i) - 2.0f;
  const std::string hdr = write("pair.hdr", header_bytes(s));
  const std::string img = write("pair.img", bytes_in_order(values, Endian::Little));
  for (const std::string& path : {hdr, img}) {
    const Volume v = load_volume(path);
    EXPECT_EQ(v.dims(), (Dims{4, 3, 2}));
    for (std::size_t i = 0; i < 24; ++i) EXPECT_FLOAT_EQ(v.voxels<float>()[i], values[i]) << path;
  }
  // Compressed halves, and a data offset inside the .img.
  s.vox_offset = 16;
  auto img_bytes = bytes_in_order(values, Endian::Little);
  img_bytes.insert(img_bytes.begin(), 16, std::byte{0});
  const std::string hdr_gz = write("zpair.hdr.gz", gzip_bytes(header_bytes(s)));
  write("zpair.img.gz", gzip_bytes(img_bytes));
  EXPECT_FLOAT_EQ(read_nifti(hdr_gz).voxels<float>()[23], values[23]);

  // A missing .img names the file it looked for.
  const std::string lonely = write("lonely.hdr", header_bytes(s));
  expect_error([&] { read_nifti(lonely); }, (dir / "lonely.img").string(), position_containing(""), "does not exist");
}

TEST_F(NiftiTest, MagicDecidesWhereTheDataIs) {
  NiftiSpec s;
  s.magic = std::string("ni1\0", 4);
  const std::string path = write_u8("ni1.nii", s);
  expect_error([&] { read_nifti(path); }, path, position_containing("magic"), "separate .img");
}

TEST_F(NiftiTest, TwoDimensionalImageIsOneSliceAndUnitDimsBeyondThreeAreAccepted) {
  NiftiSpec s;
  s.dim = {2, 6, 4, 0, 0, 0, 0, 0};  // dim[3] unused when dim[0] = 2
  s.pixdim = {1, 0.5f, 0.5f, 0, 0, 0, 0, 0};
  const Volume slice = read_nifti(write_u8("slice.nii", s));
  EXPECT_EQ(slice.dims(), (Dims{6, 4, 1}));
  EXPECT_DOUBLE_EQ(slice.spacing_mm()[2], 1.0);

  s.dim = {5, 4, 3, 2, 1, 1, 0, 0};
  s.pixdim = {1, 1, 1, 1, 2.0f, 0, 0, 0};
  EXPECT_EQ(read_nifti(write_u8("five.nii", s)).dims(), (Dims{4, 3, 2}));
}

TEST_F(NiftiTest, UnitsConvertToMillimetres) {
  NiftiSpec s;
  s.pixdim = {1, 0.001f, 0.002f, 0.003f, 0, 0, 0, 0};
  s.xyzt_units = 1 | 8;  // metres, seconds
  s.sform_code = 1;
  s.srow_translation = {0.5f, -0.25f, 1.0f};
  const Volume m = read_nifti(write_u8("metres.nii", s));
  EXPECT_NEAR(m.spacing_mm()[0], 1.0, 1e-6);
  EXPECT_NEAR(m.spacing_mm()[2], 3.0, 1e-6);
  EXPECT_NEAR(m.origin_mm()[0], 500.0, 1e-6);
  EXPECT_NEAR(m.origin_mm()[1], -250.0, 1e-6);

  s.pixdim = {1, 500.0f, 250.0f, 1000.0f, 0, 0, 0, 0};
  s.xyzt_units = 3;  // microns
  const Volume u = read_nifti(write_u8("microns.nii", s));
  EXPECT_NEAR(u.spacing_mm()[0], 0.5, 1e-9);
  EXPECT_NEAR(u.spacing_mm()[2], 1.0, 1e-9);

  s.xyzt_units = 0;  // unknown: millimetres
  s.pixdim = {1, 2, 3, 4, 0, 0, 0, 0};
  EXPECT_EQ(read_nifti(write_u8("unknown.nii", s)).spacing_mm(), (Vec3d{2, 3, 4}));

  s.xyzt_units = 5;
  const std::string bad = write_u8("bad_units.nii", s);
  expect_error([&] { read_nifti(bad); }, bad, position_containing("xyzt_units"), "undefined spatial unit");
}

TEST_F(NiftiTest, NegativePixdimGivesItsMagnitude) {
  NiftiSpec s;
  s.pixdim = {-1, -0.5f, 0.75f, -2.0f, 0, 0, 0, 0};
  EXPECT_EQ(read_nifti(write_u8("neg.nii", s)).spacing_mm(), (Vec3d{0.5, 0.75, 2.0}));
}

TEST_F(NiftiTest, OriginPrefersSformThenQformThenZero) {
  NiftiSpec s;
  s.qform_code = 1;
  s.qoffset = {1, 2, 3};
  s.sform_code = 2;
  s.srow_translation = {-4, -5, -6};
  EXPECT_EQ(read_nifti(write_u8("both.nii", s)).origin_mm(), (Vec3d{-4, -5, -6}));
  s.sform_code = 0;
  EXPECT_EQ(read_nifti(write_u8("q.nii", s)).origin_mm(), (Vec3d{1, 2, 3}));
  s.qform_code = 0;
  EXPECT_EQ(read_nifti(write_u8("none.nii", s)).origin_mm(), (Vec3d{0, 0, 0}));
}

TEST_F(NiftiTest, MissingAndTooShortFiles) {
  const std::string missing = (dir / "missing.nii").string();
  expect_error([&] { read_nifti(missing); }, missing, position_containing(""), "does not exist");
  const std::string tiny = write("tiny.nii", std::vector<std::byte>(100, std::byte{0}));
  expect_error([&] { read_nifti(tiny); }, tiny, position_containing(""), "too short for the 348-byte");
}

TEST_F(NiftiTest, RefusesOtherHeadersByName) {
  NiftiSpec s;
  s.sizeof_hdr = 540;
  const std::string nifti2 = write_u8("n2.nii", s);
  expect_error([&] { read_nifti(nifti2); }, nifti2, position_containing("sizeof_hdr"), "NIfTI-2");
  s.sizeof_hdr = 123;
  const std::string junk = write_u8("junk.nii", s);
  expect_error([&] { read_nifti(junk); }, junk, position_containing("sizeof_hdr (byte 0)"), "expected 348");
  s.sizeof_hdr = 348;
  s.magic = std::string(4, '\0');
  const std::string analyze = write_u8("analyze.nii", s);
  expect_error([&] { read_nifti(analyze); }, analyze, position_containing("magic (byte 344)"), "Analyze 7.5");
  s.magic = "n+2";
  const std::string wrong = write_u8("wrong.nii", s);
  expect_error([&] { read_nifti(wrong); }, wrong, position_containing("magic"), "'n+2\\x00'");
}

TEST_F(NiftiTest, RefusesBadDims) {
  struct Case {
    std::array<std::int16_t, 8> dim;
    const char* position;
    const char* message;
  };
  const Case cases[] = {
      {{0, 4, 3, 2, 1, 1, 1, 1}, "dim[0] (byte 40)", "must be 1..7"},
      {{8, 4, 3, 2, 1, 1, 1, 1}, "dim[0]", "must be 1..7"},
      {{-3, 4, 3, 2, 1, 1, 1, 1}, "dim[0]", "must be 1..7"},
      {{1, 24, 1, 1, 1, 1, 1, 1}, "dim[0]", "one-dimensional"},
      {{3, 4, 0, 2, 1, 1, 1, 1}, "dim[2] (byte 44)", "dim[2] is 0"},
      {{3, 4, 3, -2, 1, 1, 1, 1}, "dim[3]", "dim[3] is -2"},
      {{4, 4, 3, 2, 2, 1, 1, 1}, "dim[4]", "only one 3-D volume"},
  };
  for (const Case& c : cases) {
    NiftiSpec s;
    s.dim = c.dim;
    const std::string path = write_u8("dims.nii", s);
    expect_error([&] { read_nifti(path); }, path, position_containing(c.position), c.message);
  }
}

TEST_F(NiftiTest, RefusesVolumesTooLargeForMemory) {
  NiftiSpec s;
  s.dim = {3, 32767, 32767, 32767, 1, 1, 1, 1};
  s.datatype = 64;
  s.bitpix = 64;  // 281 TB of doubles
  const std::string path = write_u8("huge.nii", s);
  expect_error([&] { read_nifti(path); }, path, position_containing(""), "memory");
}

TEST_F(NiftiTest, RefusesUnsupportedAndUnknownDatatypesByName) {
  const std::pair<std::int16_t, const char*> unsupported[] = {
      {1, "BINARY"},      {32, "COMPLEX64"},   {128, "RGB24"},       {1024, "INT64"},  {1280, "UINT64"},
      {1536, "FLOAT128"}, {1792, "COMPLEX128"}, {2048, "COMPLEX256"}, {2304, "RGBA32"},
  };
  for (const auto& [code, name] : unsupported) {
    NiftiSpec s;
    s.datatype = code;
    const std::string path = write_u8("type.nii", s);
    expect_error([&] { read_nifti(path); }, path, position_containing("datatype (byte 70)"),
                 "unsupported datatype " + std::to_string(code) + " (" + name + ")");
  }
  NiftiSpec s;
  s.datatype = 3;
  const std::string unknown = write_u8("unknown.nii", s);
  expect_error([&] { read_nifti(unknown); }, unknown, position_containing("datatype"), "unknown datatype 3");
  s.datatype = 4;
  s.bitpix = 8;
  const std::string bitpix = write_u8("bitpix.nii", s);
  expect_error([&] { read_nifti(bitpix); }, bitpix, position_containing("bitpix (byte 72)"),
               "bitpix is 8 but datatype 4 (INT16) has 16");
}

TEST_F(NiftiTest, RefusesZeroOrNonFinitePixdim) {
  for (float bad : {0.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()}) {
    NiftiSpec s;
    s.pixdim[2] = bad;
    const std::string path = write_u8("pixdim.nii", s);
    expect_error([&] { read_nifti(path); }, path, position_containing("pixdim[2] (byte 84)"), "finite non-zero");
  }
}

TEST_F(NiftiTest, RefusesBadVoxOffsets) {
  NiftiSpec s;
  s.vox_offset = 348;
  const std::string small = write("small.nii", [&] {
    auto f = header_bytes(s);
    f.resize(348 + 24, std::byte{1});
    return f;
  }());
  expect_error([&] { read_nifti(small); }, small, position_containing("vox_offset"), "starts at byte 352 or later");

  s.vox_offset = 352.5f;
  const std::string fraction = write_u8("fraction.nii", s);
  expect_error([&] { read_nifti(fraction); }, fraction, position_containing("vox_offset (byte 108)"), "not a whole");

  s.vox_offset = 4096;
  const std::string past = write("past.nii", [&] {
    auto f = header_bytes(s);
    f.resize(400);
    return f;
  }());
  expect_error([&] { read_nifti(past); }, past, position_containing("vox_offset"),
               "points past the end of the data (the file holds 400 bytes)");
}

TEST_F(NiftiTest, ShortDataSaysExpectedAndFoundBytes) {
  NiftiSpec s;
  s.datatype = 4;
  s.bitpix = 16;  // needs 48 bytes
  auto file = nii_file(s, std::vector<std::byte>(30, std::byte{0}));
  const std::string path = write("short.nii", file);
  expect_error([&] { read_nifti(path); }, path, position_containing("byte 352"),
               "needs 48 bytes (4 x 3 x 2 i16) from vox_offset 352, the file holds 30");
  const std::string gz = write("short.nii.gz", gzip_bytes(file));
  expect_error([&] { read_nifti(gz); }, gz, position_containing("byte 352"), "the file holds 30");
}
