// NRRD reading and writing, checked against the format specification (teem's format.html):
// round trips, every field form the reader accepts, the geometry it derives, and the precise
// error for each way a file can be wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/nrrd_reader.h"
#include "classify/io/nrrd_writer.h"
#include "classify/io/volume_io.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;
namespace fs = std::filesystem;

namespace {

// A small u8 header around `fields` (one per line), with `data` attached after the blank line.
std::string attached(const std::string& fields, const std::string& data) {
  return "NRRD0004\n" + fields + "\n" + data;
}

const std::string kU8Fields = "type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n";

std::string ramp(std::size_t n) {
  std::string bytes(n, '\0');
  for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<char>(i * 7 + 1);
  return bytes;
}

void expect_ramp(const Volume& v, std::size_t n) {
  ASSERT_EQ(v.byte_size(), n);
  EXPECT_EQ(std::memcmp(v.bytes().data(), ramp(n).data(), n), 0);
}

// Writes `text` as dir/name and returns the Error that reading it throws.
Error read_error(const TempDir& dir, const std::string& name, const std::string& text) {
  write_bytes(dir / name, text);
  return capture_error([&] { read_nrrd((dir / name).string()); });
}

}  // namespace

// ---------------------------------------------------------------- round trips

std::string round_trip_name(
    const ::testing::TestParamInfo<std::tuple<ScalarType, NrrdWriteOptions::Encoding, bool>>& info) {
  static const char* const encodings[] = {"raw", "gzip", "ascii"};
  return std::string(scalar_name(std::get<0>(info.param))) + "_" + encodings[static_cast<int>(std::get<1>(info.param))] +
         (std::get<2>(info.param) ? "_detached" : "_attached");
}

class NrrdRoundTrip : public ::testing::TestWithParam<std::tuple<ScalarType, NrrdWriteOptions::Encoding, bool>> {};

TEST_P(NrrdRoundTrip, VoxelsBitExactDimsSpacingAndOriginKept) {
  const auto [type, encoding, detached] = GetParam();
  TempDir dir;
  const Dims dims{5, 4, 3};
  const Vec3d spacing{0.3, 1.0 / 3.0, 2.5e-3};
  const Vec3d origin{-12.25, 0.1, 1e6 + 0.5};
  visit_scalar(type, [&](auto tag) {
    using T = decltype(tag);
    const Volume original = volume_of<T>(dims, telling_values<T>(60), spacing, origin);
    const fs::path path = dir / (detached ? "vol.nhdr" : "vol.nrrd");
    write_nrrd(original, path.string(), {encoding, detached});
    const Volume back = read_nrrd(path.string());
    EXPECT_EQ(back.type(), type);
    EXPECT_EQ(back.dims(), dims);
    EXPECT_EQ(back.spacing_mm(), spacing);
    EXPECT_EQ(back.origin_mm(), origin);
    EXPECT_TRUE(same_bytes(original, back)) << scalar_name(type);
    EXPECT_EQ(back.scale(), 1.0);
    EXPECT_EQ(back.offset(), 0.0);
  });
  if (detached) {
    const char* data_name = encoding == NrrdWriteOptions::Encoding::Raw    ? "vol.raw"
                            : encoding == NrrdWriteOptions::Encoding::Gzip ? "vol.raw.gz"
                                                                           : "vol.txt";
    EXPECT_TRUE(fs::exists(dir / data_name));
    EXPECT_TRUE(contains(read_text(dir / "vol.nhdr"), std::string("data file: ") + data_name + "\n"));
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllTypesEncodingsAndLayouts, NrrdRoundTrip,
    ::testing::Combine(::testing::Values(ScalarType::U8, ScalarType::I8, ScalarType::U16, ScalarType::I16,
                                         ScalarType::U32, ScalarType::I32, ScalarType::F32, ScalarType::F64),
                       ::testing::Values(NrrdWriteOptions::Encoding::Raw, NrrdWriteOptions::Encoding::Gzip,
                                         NrrdWriteOptions::Encoding::Ascii),
                       ::testing::Bool()),
    round_trip_name);

TEST(NrrdWriter, ValueMappingIsStoredAsKeysAndAppliedOnRead) {
  TempDir dir;
  Volume v = volume_of<std::int16_t>({2, 2, 1}, {-1000, 0, 1, 3071});
  v.set_value_mapping(0.5, -1024.0);
  write_nrrd(v, (dir / "ct.nrrd").string());
  const std::string text = read_text(dir / "ct.nrrd");
  EXPECT_TRUE(contains(text, "tfwb_value_scale:=0.5\n"));
  EXPECT_TRUE(contains(text, "tfwb_value_offset:=-1024\n"));
  const Volume back = read_nrrd((dir / "ct.nrrd").string());
  EXPECT_TRUE(same_bytes(v, back));  // the stored values, not the data values
  EXPECT_EQ(back.scale(), 0.5);
  EXPECT_EQ(back.offset(), -1024.0);
  EXPECT_DOUBLE_EQ(back.value(0), -1524.0);
}

TEST(NrrdWriter, IdentityMappingWritesNoKeys) {
  TempDir dir;
  write_nrrd(volume_of<std::uint8_t>({1, 1, 1}, {7}), (dir / "a.nrrd").string());
  EXPECT_FALSE(contains(read_text(dir / "a.nrrd"), "tfwb_value"));
}

TEST(NrrdWriter, WritesTheDocumentedHeader) {
  TempDir dir;
  write_nrrd(volume_of<std::uint16_t>({2, 1, 1}, {1, 2}, {0.5, 1, 2}, {1, 2, 3}), (dir / "a.nrrd").string());
  const std::string text = read_text(dir / "a.nrrd");
  EXPECT_EQ(text.rfind("NRRD0004\n", 0), 0u);
  for (const char* line : {"type: unsigned short\n", "dimension: 3\n", "space: left-posterior-superior\n",
                           "sizes: 2 1 1\n", "space directions: (0.5,0,0) (0,1,0) (0,0,2)\n",
                           "space origin: (1,2,3)\n", "encoding: raw\n"})
    EXPECT_TRUE(contains(text, line)) << line;
  EXPECT_TRUE(contains(text, host_endian() == Endian::Little ? "endian: little\n" : "endian: big\n"));
}

TEST(NrrdWriter, FailureLeavesExistingFilesUntouched) {
  TempDir dir;
  write_bytes(dir / "old.nhdr", "old header");
  write_bytes(dir / "old.raw", "old data");
  // The data file's place is taken by a folder: the data cannot be written.
  fs::remove(dir / "old.raw");
  fs::create_directory(dir / "old.raw");
  const Error e = capture_error([&] {
    write_nrrd(volume_of<std::uint8_t>({1, 1, 1}, {1}), (dir / "old.nhdr").string(), {{}, true});
  });
  EXPECT_TRUE(contains(e.file(), "old.raw")) << e.what();
  EXPECT_EQ(read_text(dir / "old.nhdr"), "old header");
  for (const auto& entry : fs::directory_iterator(dir.path()))  // no temporary left behind
    EXPECT_TRUE(entry.path().filename() == "old.nhdr" || entry.path().filename() == "old.raw") << entry.path();
  // An unwritable folder: nothing is created.
  const Error e2 = capture_error([&] {
    write_nrrd(volume_of<std::uint8_t>({1, 1, 1}, {1}), (dir / "missing" / "a.nrrd").string());
  });
  EXPECT_TRUE(contains(e2.file(), "a.nrrd")) << e2.what();
}

// ---------------------------------------------------------------- header forms the reader accepts

TEST(NrrdReader, AcceptsEveryTypeSpellingOfTheSpec) {
  const std::pair<const char*, ScalarType> spellings[] = {
      {"signed char", ScalarType::I8},       {"int8", ScalarType::I8},           {"int8_t", ScalarType::I8},
      {"uchar", ScalarType::U8},             {"unsigned char", ScalarType::U8},  {"uint8", ScalarType::U8},
      {"uint8_t", ScalarType::U8},           {"short", ScalarType::I16},         {"short int", ScalarType::I16},
      {"signed short", ScalarType::I16},     {"signed short int", ScalarType::I16}, {"int16", ScalarType::I16},
      {"int16_t", ScalarType::I16},          {"ushort", ScalarType::U16},        {"unsigned short", ScalarType::U16},
      {"unsigned short int", ScalarType::U16}, {"uint16", ScalarType::U16},      {"uint16_t", ScalarType::U16},
      {"int", ScalarType::I32},              {"signed int", ScalarType::I32},    {"int32", ScalarType::I32},
      {"int32_t", ScalarType::I32},          {"uint", ScalarType::U32},          {"unsigned int", ScalarType::U32},
      {"uint32", ScalarType::U32},           {"uint32_t", ScalarType::U32},      {"float", ScalarType::F32},
      {"double", ScalarType::F64},           {"UNSIGNED SHORT", ScalarType::U16}};
  TempDir dir;
  for (const auto& [name, type] : spellings) {
    const std::size_t size = scalar_size(type);
    write_bytes(dir / "t.nrrd", attached(std::string("type: ") + name +
                                             "\ndimension: 3\nsizes: 1 1 2\nendian: little\nencoding: raw\n",
                                         ramp(2 * size)));
    const Volume v = read_nrrd((dir / "t.nrrd").string());
    EXPECT_EQ(v.type(), type) << name;
  }
}

TEST(NrrdReader, RefusesValidButUnsupportedTypesClearly) {
  TempDir dir;
  for (const char* name : {"int64", "long long int", "unsigned long long", "uint64_t", "block"}) {
    const Error e = read_error(dir, "t.nrrd", attached(std::string("type: ") + name +
                                                           "\ndimension: 1\nsizes: 1\nencoding: raw\n", ""));
    EXPECT_EQ(e.position(), "line 2") << name;
    EXPECT_TRUE(contains(e.message(), "not supported")) << e.what();
  }
}

TEST(NrrdReader, AcceptsMagicsNRRD0001ToNRRD0005AndTheOldOne) {
  TempDir dir;
  for (const char* magic : {"NRRD0001", "NRRD0002", "NRRD0003", "NRRD0004", "NRRD0005", "NRRD00.01"}) {
    write_bytes(dir / "m.nrrd", std::string(magic) + "\n" + kU8Fields + "\n" + ramp(24));
    expect_ramp(read_nrrd((dir / "m.nrrd").string()), 24);
  }
}

TEST(NrrdReader, ToleratesCrLfLineEndsCommentsAndKeyValuePairs) {
  TempDir dir;
  write_bytes(dir / "w.nrrd",
              "NRRD0004\r\n# a comment\r\ntype: uchar\r\n#\r\ndimension: 3\r\nsizes: 2 3 4\r\n"
              "content: a: b:=c\r\nmy key:=a value: with colons\r\nencoding: raw\r\n\r\n" + ramp(24));
  expect_ramp(read_nrrd((dir / "w.nrrd").string()), 24);
}

TEST(NrrdReader, AcceptsSpacelessAndCapitalisedFieldNamesAsTeemDoes) {
  TempDir dir;
  write_bytes(dir / "d.raw", ramp(24));
  write_bytes(dir / "d.nhdr", "NRRD0004\nType: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: RAW\nlineskip: 0\n"
                              "byteskip: 0\noldmin: 0\ncenterings: cell cell cell\ndatafile: d.raw\n");
  expect_ramp(read_nrrd((dir / "d.nhdr").string()), 24);
}

TEST(NrrdReader, ParsesAndIgnoresTheDescriptiveFields) {
  TempDir dir;
  write_bytes(dir / "f.nrrd",
              attached("type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\ncontent: a test\nnumber: 24\n"
                       "min: 0\nmax: 255\nold min: -1\nold max: nan\nsample units: HU\nthicknesses: 1 1 nan\n"
                       "centers: cell node ???\nkinds: domain space time\nlabels: \"x\" \"y axis\" \"\"\n"
                       "units: \"mm\" \"mm\" \"s\"\nspace dimension: 3\nspace units: \"mm\" \"mm\" \"mm\"\n"
                       "measurement frame: (1,0,0) (0,1,0) (0,0,1)\nblock size: 1\n",
                       ramp(24)));
  expect_ramp(read_nrrd((dir / "f.nrrd").string()), 24);
}

TEST(NrrdReader, ReadsEveryEncodingSpelling) {
  TempDir dir;
  const std::string text = "1 8 15 22 29 36 43 50 57 64 71 78 85 92 99 106 113 120 127 134 141 148 155 162\n";
  const std::vector<std::byte> gz = gzip_bytes(std::span(reinterpret_cast<const std::byte*>(ramp(24).data()), 24));
  const std::string gzip(reinterpret_cast<const char*>(gz.data()), gz.size());
  std::string hex;
  for (unsigned char c : ramp(24)) {
    char two[3];
    std::snprintf(two, sizeof two, "%02X", c);
    hex += two;
    if (hex.size() % 17 == 0) hex += "\n";
  }
  const std::pair<const char*, std::string> cases[] = {{"raw", ramp(24)}, {"txt", text},   {"text", text},
                                                       {"ascii", text},   {"gz", gzip},    {"gzip", gzip},
                                                       {"hex", hex},      {"Hex", hex}};
  for (const auto& [encoding, data] : cases) {
    write_bytes(dir / "e.nrrd",
                attached(std::string("type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: ") + encoding + "\n", data));
    expect_ramp(read_nrrd((dir / "e.nrrd").string()), 24);
  }
}

TEST(NrrdReader, AsciiAcceptsCommasIntegralFloatsNanAndInf) {
  TempDir dir;
  write_bytes(dir / "a.nrrd", attached("type: int\ndimension: 2\nsizes: 3 2\nencoding: ascii\n", "1, 2,3\n-4 1e3 +6.0"));
  const Volume v = read_nrrd((dir / "a.nrrd").string());
  EXPECT_EQ(std::vector<std::int32_t>(v.voxels<std::int32_t>().begin(), v.voxels<std::int32_t>().end()),
            (std::vector<std::int32_t>{1, 2, 3, -4, 1000, 6}));
  write_bytes(dir / "f.nrrd", attached("type: double\ndimension: 2\nsizes: 2 2\nencoding: ascii\n", "nan inf -inf 0.1"));
  const Volume f = read_nrrd((dir / "f.nrrd").string());
  EXPECT_TRUE(std::isnan(f.voxels<double>()[0]));
  EXPECT_EQ(f.voxels<double>()[1], std::numeric_limits<double>::infinity());
  EXPECT_EQ(f.voxels<double>()[2], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(f.voxels<double>()[3], 0.1);
  // Values below the type's range round to zero or a denormal, as C's strtod does; above it, an error.
  write_bytes(dir / "u.nrrd", attached("type: float\ndimension: 2\nsizes: 2 2\nencoding: ascii\n", "1e-50 -1e-42 1e-400 3e38"));
  const Volume u = read_nrrd((dir / "u.nrrd").string());
  EXPECT_EQ(u.voxels<float>()[0], 0.0f);
  EXPECT_EQ(u.voxels<float>()[1], static_cast<float>(-1e-42));
  EXPECT_EQ(u.voxels<float>()[2], 0.0f);
  EXPECT_EQ(u.voxels<float>()[3], 3e38f);
  const Error e = read_error(dir, "o.nrrd", attached("type: float\ndimension: 2\nsizes: 2 1\nencoding: ascii\n", "1 1e39"));
  EXPECT_TRUE(contains(e.message(), "\"1e39\", is not a value of type float")) << e.what();
}

TEST(NrrdReader, SwapsBigEndianData) {
  TempDir dir;
  const std::vector<std::uint16_t> u16 = {1, 258, 65535, 4096, 0, 12345};
  const std::vector<float> f32 = {1.5f, -2.25f, 1e-30f, 3.0e38f, 0.0f, -0.0f};
  const std::vector<double> f64 = {1.5, -2.25, 1e-300, 3.0e300, 0.1, -7.0};
  write_bytes(dir / "u.nrrd", attached("type: ushort\ndimension: 3\nsizes: 3 2 1\nendian: big\nencoding: raw\n",
                                       swapped_bytes_of(u16)));
  write_bytes(dir / "f.nrrd", attached("type: float\ndimension: 3\nsizes: 3 2 1\nendian: big\nencoding: raw\n",
                                       swapped_bytes_of(f32)));
  const std::string big = swapped_bytes_of(f64);
  const auto gz = gzip_bytes(std::span(reinterpret_cast<const std::byte*>(big.data()), big.size()));
  write_bytes(dir / "d.nrrd", attached("type: double\ndimension: 3\nsizes: 3 2 1\nendian: big\nencoding: gzip\n",
                                       std::string(reinterpret_cast<const char*>(gz.data()), gz.size())));
  ASSERT_EQ(host_endian(), Endian::Little);  // the files above are big-endian, the opposite of this host
  EXPECT_TRUE(same_bytes(read_nrrd((dir / "u.nrrd").string()), volume_of<std::uint16_t>({3, 2, 1}, u16)));
  EXPECT_TRUE(same_bytes(read_nrrd((dir / "f.nrrd").string()), volume_of<float>({3, 2, 1}, f32)));
  EXPECT_TRUE(same_bytes(read_nrrd((dir / "d.nrrd").string()), volume_of<double>({3, 2, 1}, f64)));
  write_bytes(dir / "l.nrrd", attached("type: ushort\ndimension: 3\nsizes: 3 2 1\nendian: little\nencoding: raw\n",
                                       bytes_of(u16)));
  EXPECT_TRUE(same_bytes(read_nrrd((dir / "l.nrrd").string()), volume_of<std::uint16_t>({3, 2, 1}, u16)));
}

TEST(NrrdReader, HonoursLineSkipAndByteSkip) {
  TempDir dir;
  // A foreign file: two text lines, then 5 junk bytes, then the data, then a trailer.
  write_bytes(dir / "foreign.dat", "P5 header\r\n# 2nd line\nJUNK!" + ramp(24) + "trailer");
  write_bytes(dir / "a.nhdr", "NRRD0004\n" + kU8Fields + "line skip: 2\nbyte skip: 5\ndata file: foreign.dat\n");
  expect_ramp(read_nrrd((dir / "a.nhdr").string()), 24);
  // byte skip -1: the data are the last bytes of the file.
  write_bytes(dir / "tail.dat", "whatever comes first" + ramp(24));
  write_bytes(dir / "b.nhdr", "NRRD0004\n" + kU8Fields + "byte skip: -1\ndata file: tail.dat\n");
  expect_ramp(read_nrrd((dir / "b.nhdr").string()), 24);
  // In an attached file, the skips count from the end of the header.
  write_bytes(dir / "c.nrrd", attached(kU8Fields + "line skip: 1\nbyte skip: 3\n", "skip me\nabc" + ramp(24)));
  expect_ramp(read_nrrd((dir / "c.nrrd").string()), 24);
  // With gzip, the byte skip counts decompressed bytes; -1 takes the last ones.
  const std::string plain = "1234567" + ramp(24);
  const auto gz = gzip_bytes(std::span(reinterpret_cast<const std::byte*>(plain.data()), plain.size()));
  write_bytes(dir / "g.raw.gz", std::string(reinterpret_cast<const char*>(gz.data()), gz.size()));
  for (const char* skip : {"7", "-1"}) {
    write_bytes(dir / "g.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: gzip\nbyte skip: " +
                                    std::string(skip) + "\ndata file: g.raw.gz\n");
    expect_ramp(read_nrrd((dir / "g.nhdr").string()), 24);
  }
}

TEST(NrrdReader, DetachedDataFileRelativeToTheHeaderFolderOrAbsolute) {
  TempDir dir;
  fs::create_directories(dir / "hdr" / "sub");
  write_bytes(dir / "hdr" / "sub" / "v.raw", ramp(24));
  write_bytes(dir / "hdr" / "a.nhdr", "NRRD0001\n" + kU8Fields + "data file: ./sub/v.raw\n");
  write_bytes(dir / "hdr" / "b.nhdr", "NRRD0004\n" + kU8Fields + "data file: sub/v.raw\n");
  write_bytes(dir / "hdr" / "c.nhdr", "NRRD0004\n" + kU8Fields + "data file: " + (dir / "hdr/sub/v.raw").string() + "\n");
  // An attached-looking .nrrd may name a data file too; the data then come from there.
  write_bytes(dir / "hdr" / "d.nrrd", "NRRD0004\n" + kU8Fields + "data file: sub/v.raw\n\nnot the data");
  for (const char* name : {"a.nhdr", "b.nhdr", "c.nhdr", "d.nrrd"}) expect_ramp(read_nrrd((dir / "hdr" / name).string()), 24);
}

TEST(NrrdReader, NumberedDataFilesIncludingNegativeStepsAndPieceDimension) {
  TempDir dir;
  const std::string all = ramp(24);
  for (int z = 0; z < 4; ++z) write_bytes(dir / ("slice." + std::to_string(z + 1)), all.substr(z * 6, 6));
  write_bytes(dir / "f.nhdr", "NRRD0004\n" + kU8Fields + "data file: slice.%d 1 4 1\n");
  expect_ramp(read_nrrd((dir / "f.nhdr").string()), 24);
  // Descending numbers: the files are concatenated in the order the range gives.
  for (int z = 0; z < 4; ++z) write_bytes(dir / ("rev." + std::to_string(8 - 2 * z)), all.substr(z * 6, 6));
  write_bytes(dir / "r.nhdr", "NRRD0004\n" + kU8Fields + "data file: rev.%d 8 2 -2\n");
  expect_ramp(read_nrrd((dir / "r.nhdr").string()), 24);
  // Zero padded names, and 1-D pieces (each file one x row: 12 files).
  for (int row = 0; row < 12; ++row) {
    char name[32];
    std::snprintf(name, sizeof name, "row%03d.raw", row);
    write_bytes(dir / name, all.substr(row * 2, 2));
  }
  write_bytes(dir / "p.nhdr", "NRRD0004\n" + kU8Fields + "data file: row%03d.raw 0 11 1 1\n");
  expect_ramp(read_nrrd((dir / "p.nhdr").string()), 24);
  // 3-D pieces: two slabs of two slices each.
  write_bytes(dir / "slab0", all.substr(0, 12));
  write_bytes(dir / "slab1", all.substr(12, 12));
  write_bytes(dir / "s.nhdr", "NRRD0004\n" + kU8Fields + "data file: slab%d 0 1 1 3\n");
  expect_ramp(read_nrrd((dir / "s.nhdr").string()), 24);
}

TEST(NrrdReader, ListOfDataFiles) {
  TempDir dir;
  const std::string all = ramp(24);
  write_bytes(dir / "first part", all.substr(0, 6));
  write_bytes(dir / "b.raw", all.substr(6, 6));
  fs::create_directory(dir / "more");
  write_bytes(dir / "more" / "c.raw", all.substr(12, 6));
  write_bytes(dir / "d.raw", all.substr(18, 6));
  write_bytes(dir / "l.nhdr", "NRRD0004\n" + kU8Fields + "data file: LIST\nfirst part\nb.raw\r\nmore/c.raw\nd.raw\n");
  expect_ramp(read_nrrd((dir / "l.nhdr").string()), 24);
  // LIST with a piece dimension of 2 and gzip: each file holds two whole slices, compressed alone.
  for (int i = 0; i < 2; ++i) {
    const std::string part = all.substr(i * 12, 12);
    const auto gz = gzip_bytes(std::span(reinterpret_cast<const std::byte*>(part.data()), part.size()));
    write_bytes(dir / (std::string("z") + std::to_string(i) + ".gz"), std::string(reinterpret_cast<const char*>(gz.data()), gz.size()));
  }
  write_bytes(dir / "g.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: gz\ndata file: LIST 3\nz0.gz\nz1.gz\n");
  expect_ramp(read_nrrd((dir / "g.nhdr").string()), 24);
}

// ---------------------------------------------------------------- geometry

TEST(NrrdReader, SpacingIsTheLengthOfEachSpaceDirection) {
  TempDir dir;
  write_bytes(dir / "o.nrrd", attached(std::string("type: uchar\ndimension: 3\nspace: RAS\nsizes: 2 3 4\n") +
                                           "space directions: (0.6,0.8,0) (0,0,-2) (1,2,2)\n"
                                           "space origin: (-10.5, 20, 3e2)\nencoding: raw\n",
                                       ramp(24)));
  const Volume v = read_nrrd((dir / "o.nrrd").string());
  EXPECT_DOUBLE_EQ(v.spacing_mm()[0], 1.0);
  EXPECT_DOUBLE_EQ(v.spacing_mm()[1], 2.0);
  EXPECT_DOUBLE_EQ(v.spacing_mm()[2], 3.0);
  EXPECT_EQ(v.origin_mm(), (Vec3d{-10.5, 20.0, 300.0}));
  expect_ramp(v, 24);
}

TEST(NrrdReader, SpacingsFieldUnknownSpacingAndAxisMins) {
  TempDir dir;
  write_bytes(dir / "s.nrrd", attached(kU8Fields + "spacings: 0.5 nan -2\naxis mins: 10 nan 4\ncenters: node node cell\n",
                                       ramp(24)));
  const Volume v = read_nrrd((dir / "s.nrrd").string());
  EXPECT_EQ(v.spacing_mm(), (Vec3d{0.5, 1.0, 2.0}));  // nan: unknown -> 1; a negative spacing flips, length 2
  EXPECT_EQ(v.origin_mm(), (Vec3d{10.0, 0.0, 5.0}));  // cell-centred: the first sample is half a spacing in
}

TEST(NrrdReader, DimensionTwoIsOneSlice) {
  TempDir dir;
  write_bytes(dir / "i.nrrd", attached("type: uchar\ndimension: 2\nsizes: 4 6\nspacings: 0.25 0.5\nencoding: raw\n", ramp(24)));
  const Volume v = read_nrrd((dir / "i.nrrd").string());
  EXPECT_EQ(v.dims(), (Dims{4, 6, 1}));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{0.25, 0.5, 1.0}));
  expect_ramp(v, 24);
}

TEST(NrrdReader, DimensionFourDropsItsSizeOneAxis) {
  TempDir dir;
  // A leading stub axis (as "unu axinsert -a 0" makes), with "none" direction.
  write_bytes(dir / "a.nrrd", attached(std::string("type: uchar\ndimension: 4\nspace dimension: 3\nsizes: 1 2 3 4\n") +
                                           "space directions: none (2,0,0) (0,3,0) (0,0,4)\nkinds: stub domain domain domain\nencoding: raw\n",
                                       ramp(24)));
  Volume a = read_nrrd((dir / "a.nrrd").string());
  EXPECT_EQ(a.dims(), (Dims{2, 3, 4}));
  EXPECT_EQ(a.spacing_mm(), (Vec3d{2.0, 3.0, 4.0}));
  expect_ramp(a, 24);
  // A trailing single time point, marked by kinds.
  write_bytes(dir / "b.nrrd", attached("type: uchar\ndimension: 4\nsizes: 2 3 4 1\nspacings: 5 6 7 nan\n"
                                       "kinds: space space space time\nencoding: raw\n", ramp(24)));
  Volume b = read_nrrd((dir / "b.nrrd").string());
  EXPECT_EQ(b.dims(), (Dims{2, 3, 4}));
  EXPECT_EQ(b.spacing_mm(), (Vec3d{5.0, 6.0, 7.0}));
  // A size-1 scalar axis in the middle; the kinds say which one to drop.
  write_bytes(dir / "c.nrrd", attached("type: uchar\ndimension: 4\nsizes: 1 2 1 12\nspacings: 9 8 nan 6\n"
                                       "kinds: domain domain scalar domain\nencoding: raw\n", ramp(24)));
  Volume c = read_nrrd((dir / "c.nrrd").string());
  EXPECT_EQ(c.dims(), (Dims{1, 2, 12}));
  EXPECT_EQ(c.spacing_mm(), (Vec3d{9.0, 8.0, 6.0}));
}

// ---------------------------------------------------------------- errors

TEST(NrrdReaderErrors, MissingHeaderOrDataFile) {
  TempDir dir;
  const std::string missing = (dir / "nope.nrrd").string();
  const Error e = capture_error([&] { read_nrrd(missing); });
  EXPECT_EQ(e.file(), missing);
  EXPECT_TRUE(contains(e.message(), "does not exist"));
  write_bytes(dir / "h.nhdr", "NRRD0004\n" + kU8Fields + "data file: gone.raw\n");
  const Error d = capture_error([&] { read_nrrd((dir / "h.nhdr").string()); });
  EXPECT_EQ(d.file(), (dir / "gone.raw").string());
  EXPECT_TRUE(contains(d.message(), "does not exist")) << d.what();
  EXPECT_TRUE(contains(d.message(), "h.nhdr")) << d.what();  // and which header named it
  // The third of four numbered files is missing.
  for (int i : {1, 2, 4}) write_bytes(dir / (std::string("s") + std::to_string(i)), ramp(6));
  write_bytes(dir / "n.nhdr", "NRRD0004\n" + kU8Fields + "data file: s%d 1 4 1\n");
  EXPECT_EQ(capture_error([&] { read_nrrd((dir / "n.nhdr").string()); }).file(), (dir / "s3").string());
  // A folder is not a file.
  fs::create_directory(dir / "folder.nrrd");
  EXPECT_TRUE(contains(capture_error([&] { read_nrrd((dir / "folder.nrrd").string()); }).message(), "folder"));
}

// Data file numbers at the ends of int64 were divided in int64: 0 down to INT64_MIN in steps of
// -1 trapped (SIGFPE). Now a count too large for the reader, or a range that cannot be walked.
TEST(NrrdReaderErrors, DataFileNumbersAtTheEndsOfInt64AreRefusedNotOverflowed) {
  TempDir dir;
  const std::pair<const char*, const char*> ranges[] = {
      {"0 -9223372036854775808 -1", "9223372036854775809"},  // 2^63 + 1 files
      {"-9223372036854775808 0 1", "9223372036854775809"},
      {"-9223372036854775808 9223372036854775807 1", "18446744073709551615"},  // 2^64, said as at least 2^64 - 1
      {"9223372036854775807 -9223372036854775808 -1", "18446744073709551615"}};
  for (const auto& [range, count] : ranges) {
    const Error e = read_error(dir, "big.nhdr", "NRRD0004\n" + kU8Fields + "data file: s%d " + range + "\n");
    EXPECT_TRUE(contains(e.message(), std::string(count) + " data files is more than this reader accepts"))
        << range << ": " << e.what();
  }
  const Error away = read_error(dir, "away.nhdr", "NRRD0004\n" + kU8Fields + "data file: s%d 0 -9223372036854775808 1\n");
  EXPECT_TRUE(contains(away.message(), "cannot be reached")) << away.what();
}

TEST(NrrdReaderErrors, NotANrrd) {
  TempDir dir;
  Error e = read_error(dir, "p.nrrd", "P5\n2 2\n255\nabcd");
  EXPECT_EQ(e.file(), (dir / "p.nrrd").string());
  EXPECT_EQ(e.position(), "line 1");
  EXPECT_TRUE(contains(e.message(), "not a NRRD file")) << e.what();
  e = read_error(dir, "v.nrrd", "NRRD0009\n" + kU8Fields + "\n" + ramp(24));
  EXPECT_EQ(e.position(), "line 1");
  EXPECT_TRUE(contains(e.message(), "NRRD0001 to NRRD0005")) << e.what();
  e = read_error(dir, "e.nrrd", "");
  EXPECT_TRUE(contains(e.message(), "empty")) << e.what();
  e = read_error(dir, "z.nrrd", std::string("\x1f\x8b\x08\x00", 4));
  EXPECT_TRUE(contains(e.message(), "gzip")) << e.what();
}

TEST(NrrdReaderErrors, MalformedLinesAndUnknownFieldsNameTheirLine) {
  TempDir dir;
  struct Case {
    std::string fields;
    const char* position;
    const char* message;
  };
  const Case cases[] = {
      {"type: uchar\ndimension:3\nsizes: 2 3 4\nencoding: raw\n", "line 3", "malformed line"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\ncolour: blue\n", "line 6", "unknown field \"colour\""},
      {"type: uchar\ndimension: 3\n  # indented\nsizes: 2 3 4\nencoding: raw\n", "line 4", "malformed line"},
      {"type : uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n", "line 2", "unknown field"},
      {"type: char\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n", "line 2", "not a NRRD type"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: zip\n", "line 5", "not a NRRD encoding"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: bzip2\n", "line 5", "not supported"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\nendian: middle\n", "line 6", "not little or big"},
      {"type: uchar\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n", "line 3", "appears twice"},
      {"type: uchar\nsizes: 2 3 4\ndimension: 3\nencoding: raw\n", "line 3", "after \"dimension:\""},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\nspace directions: (1,0,0) (0,1,0) (0,0,1)\n",
       "line 6", "after \"space:\""},
      {"type: uchar\ndimension: 3\nsizes: 2 3\nencoding: raw\n", "line 4", "2 values but the dimension is 3"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 0\nencoding: raw\n", "line 4", "sizes must be positive"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 x\nencoding: raw\n", "line 4", "not an integer"},
      {"type: uchar\ndimension: 3\nsizes: 99999999999 99999999999 99999999999\nencoding: raw\n", "line 4", "overflows"},
      {"type: uchar\ndimension: 0\nsizes: 2\nencoding: raw\n", "line 3", "outside 1..16"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nspacings: 1 one 1\nencoding: raw\n", "line 5", "not a number"},
      {"type: uchar\ndimension: 3\nspace: RAS\nsizes: 2 3 4\nspace directions: (1,0) (0,1,0) (0,0,1)\nencoding: raw\n",
       "line 6", "2 components but the space dimension is 3"},
      {"type: uchar\ndimension: 3\nspace: Mars\nsizes: 2 3 4\nencoding: raw\n", "line 4", "not a space"},
      {"type: uchar\ndimension: 3\nspace: RAS\nspace dimension: 3\nsizes: 2 3 4\nencoding: raw\n", "line 5", "both given"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nkinds: domain domain colour\nencoding: raw\n", "line 5", "not a kind"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nlabels: x y z\nencoding: raw\n", "line 5", "quoted string"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nline skip: -1\nencoding: raw\n", "line 5", "line skip"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nbyte skip: -2\nencoding: raw\n", "line 5", "byte skip"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n:=value\n", "line 6", "empty key"},
      {"type: uchar\ndimension: 3\nspace: RAS\nsizes: 2 3 4\nspacings: 1 1 1\n"
       "space directions: (1,0,0) (0,1,0) (0,0,1)\nencoding: raw\n", "line 6", "both a spacing and a space direction"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\ntfwb_value_scale:=big\n", "line 6", "not a finite number"},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\ntfwb_value_scale:=0\n", "line 6", "zero"},
  };
  for (const Case& c : cases) {
    const Error e = read_error(dir, "bad.nrrd", attached(c.fields, ramp(24)));
    EXPECT_EQ(e.file(), (dir / "bad.nrrd").string());
    EXPECT_EQ(e.position(), c.position) << c.fields << "\n" << e.what();
    EXPECT_TRUE(contains(e.message(), c.message)) << c.fields << "\n" << e.what();
  }
}

TEST(NrrdReaderErrors, MissingRequiredFields) {
  TempDir dir;
  const std::pair<std::string, const char*> cases[] = {
      {"dimension: 3\nsizes: 2 3 4\nencoding: raw\n", "\"type:\""},
      {"type: uchar\nencoding: raw\n", "\"dimension:\""},
      {"type: uchar\ndimension: 3\nencoding: raw\n", "\"sizes:\""},
      {"type: uchar\ndimension: 3\nsizes: 2 3 4\n", "\"encoding:\""},
      {"type: ushort\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n", "\"endian:\""},
      {"type: float\ndimension: 3\nsizes: 2 3 4\nencoding: gzip\n", "\"endian:\""},
  };
  for (const auto& [fields, missing] : cases) {
    const Error e = read_error(dir, "r.nrrd", attached(fields, ramp(96)));
    EXPECT_EQ(e.file(), (dir / "r.nrrd").string());
    EXPECT_TRUE(contains(e.message(), missing)) << e.what();
  }
  // Ascii and single-byte types need no endian.
  write_bytes(dir / "ok.nrrd", attached("type: ushort\ndimension: 2\nsizes: 2 1\nencoding: ascii\n", "1 2"));
  EXPECT_EQ(read_nrrd((dir / "ok.nrrd").string()).voxel_count(), 2u);
}

TEST(NrrdReaderErrors, UnsupportedDimensionsAndKinds) {
  TempDir dir;
  Error e = read_error(dir, "d1.nrrd", attached("type: uchar\ndimension: 1\nsizes: 24\nencoding: raw\n", ramp(24)));
  EXPECT_EQ(e.position(), "line 3");
  EXPECT_TRUE(contains(e.message(), "dimension 1")) << e.what();
  e = read_error(dir, "d5.nrrd", attached("type: uchar\ndimension: 5\nsizes: 1 2 3 4 1\nencoding: raw\n", ramp(24)));
  EXPECT_TRUE(contains(e.message(), "dimension 5")) << e.what();
  e = read_error(dir, "d4.nrrd", attached("type: uchar\ndimension: 4\nsizes: 2 3 2 2\nencoding: raw\n", ramp(24)));
  EXPECT_EQ(e.position(), "line 3");
  EXPECT_TRUE(contains(e.message(), "no axis has size 1")) << e.what();
  e = read_error(dir, "rgb.nrrd", attached("type: uchar\ndimension: 3\nsizes: 3 2 4\nkinds: RGB-color domain domain\n"
                                           "encoding: raw\n", ramp(24)));
  EXPECT_EQ(e.position(), "line 5");
  EXPECT_TRUE(contains(e.message(), "rgb-color")) << e.what();
}

TEST(NrrdReaderErrors, DataShorterThanTheHeaderSays) {
  TempDir dir;
  Error e = read_error(dir, "s.nrrd", attached(kU8Fields, ramp(20)));
  EXPECT_EQ(e.file(), (dir / "s.nrrd").string());
  EXPECT_TRUE(contains(e.message(), "expected 24 bytes but found 20")) << e.what();
  write_bytes(dir / "short.raw", ramp(10));
  write_bytes(dir / "s.nhdr", "NRRD0004\ntype: ushort\ndimension: 3\nsizes: 2 3 4\nendian: little\nencoding: raw\n"
                              "byte skip: 2\ndata file: short.raw\n");
  e = capture_error([&] { read_nrrd((dir / "s.nhdr").string()); });
  EXPECT_EQ(e.file(), (dir / "short.raw").string());
  EXPECT_TRUE(contains(e.message(), "expected 48 bytes but found 8")) << e.what();
  write_bytes(dir / "t.nhdr", "NRRD0004\n" + kU8Fields + "byte skip: -1\ndata file: short.raw\n");
  e = capture_error([&] { read_nrrd((dir / "t.nhdr").string()); });
  EXPECT_TRUE(contains(e.message(), "expected 24 bytes")) << e.what();
  // A header that ends at the end of the file and names no data file holds no data.
  e = read_error(dir, "n.nhdr", "NRRD0004\n" + kU8Fields);
  EXPECT_TRUE(contains(e.message(), "no data")) << e.what();
  e = read_error(dir, "l.nrrd", attached(kU8Fields + "line skip: 3\n", "one line\n"));
  EXPECT_TRUE(contains(e.message(), "line skip")) << e.what();
  e = read_error(dir, "a.nrrd", attached("type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: ascii\n", "1 2 3\n4"));
  EXPECT_TRUE(contains(e.message(), "expected 24 ascii values but found 4")) << e.what();
}

TEST(NrrdReaderErrors, MalformedAsciiAndHexNameTheLine) {
  TempDir dir;
  // Magic, four fields and the blank line: the data start on line 7.
  const std::string fields = "type: uchar\ndimension: 2\nsizes: 2 2\nencoding: ascii\n";
  Error e = read_error(dir, "a.nrrd", attached(fields, "1 2\n3 x4\n"));
  EXPECT_EQ(e.position(), "line 8");
  EXPECT_TRUE(contains(e.message(), "\"x4\"")) << e.what();
  e = read_error(dir, "b.nrrd", attached(fields, "1 2 3 256"));
  EXPECT_EQ(e.position(), "line 7");
  EXPECT_TRUE(contains(e.message(), "\"256\", is not a value of type unsigned char")) << e.what();
  e = read_error(dir, "c.nrrd", attached(fields, "1 2 3 2.5"));
  EXPECT_TRUE(contains(e.message(), "\"2.5\"")) << e.what();
  e = read_error(dir, "d.nrrd", attached(fields, "1 -2 3 4"));
  EXPECT_TRUE(contains(e.message(), "\"-2\"")) << e.what();
  e = read_error(dir, "h.nrrd", attached("type: uchar\ndimension: 2\nsizes: 2 2\nencoding: hex\n", "0102\n03zz"));
  EXPECT_EQ(e.position(), "line 8");
  EXPECT_TRUE(contains(e.message(), "hexadecimal")) << e.what();
  e = read_error(dir, "m.nrrd", attached(fields + "byte skip: -1\n", "1 2 3 4"));
  EXPECT_TRUE(contains(e.message(), "byte skip: -1")) << e.what();
}

TEST(NrrdReaderErrors, CorruptOrTruncatedGzip) {
  TempDir dir;
  const std::string data = ramp(24);
  const auto gz = gzip_bytes(std::span(reinterpret_cast<const std::byte*>(data.data()), data.size()));
  std::string bytes(reinterpret_cast<const char*>(gz.data()), gz.size());
  const std::string fields = "type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: gzip\n";
  Error e = read_error(dir, "t.nrrd", attached(fields, bytes.substr(0, bytes.size() / 2)));
  EXPECT_EQ(e.file(), (dir / "t.nrrd").string());
  EXPECT_TRUE(contains(e.message(), "24")) << e.what();
  std::string corrupt = bytes;
  for (std::size_t i = 10; i < corrupt.size(); ++i) corrupt[i] = static_cast<char>(corrupt[i] ^ 0x5a);
  e = read_error(dir, "c.nrrd", attached(fields, corrupt));
  EXPECT_TRUE(contains(e.message(), "corrupt")) << e.what();
  e = read_error(dir, "n.nrrd", attached(fields, data));  // not gzip at all
  EXPECT_TRUE(contains(e.message(), "corrupt")) << e.what();
}

TEST(NrrdReaderErrors, DataFileForms) {
  TempDir dir;
  struct Case {
    std::string line;
    const char* message;
  };
  const Case cases[] = {
      {"data file: s%d 1 3 1\n", "3 data files given but the sizes call for 4"},
      {"data file: s%d 1 4 0\n", "step must not be zero"},
      {"data file: s%d 1 4 -1\n", "cannot be reached"},
      {"data file: s%s 1 4 1\n", "integer conversion"},
      {"data file: s%d%d 1 4 1\n", "integer conversion"},
      {"data file: s%d 1 4 1 4\n", "between 1 and the dimension 3"},
      {"data file: LIST\na\nb\n", "2 data files given but the sizes call for 4"},
      {"data file: LIST\n", "no file names"},
      {"data file: s%d 1 3 1 3\n", "cannot split axis 2"},
      {"data file: -\n", "standard input"},
  };
  for (const Case& c : cases) {
    const Error e = read_error(dir, "h.nhdr", "NRRD0004\n" + kU8Fields + c.line);
    EXPECT_EQ(e.file(), (dir / "h.nhdr").string()) << c.line;
    EXPECT_EQ(e.position(), "line 6") << c.line << e.what();
    EXPECT_TRUE(contains(e.message(), c.message)) << c.line << e.what();
  }
}

TEST(NrrdReaderErrors, VolumeTooLargeForMemoryNamesTheSizesLine) {
  TempDir dir;
  const Error e = read_error(dir, "huge.nhdr", "NRRD0004\ntype: double\ndimension: 3\nsizes: 1000000 1000000 1000\n"
                                               "endian: little\nencoding: raw\ndata file: none.raw\n");
  EXPECT_EQ(e.position(), "line 4");
  EXPECT_TRUE(contains(e.message(), "memory") || contains(e.message(), "overflow")) << e.what();
}

// ---------------------------------------------------------------- real data

TEST(NrrdRealData, Nucleon) {
  TFWB_REQUIRE_SHARED_DATA();
  const Volume v = load_volume((shared_data_dir() / "nucleon" / "nucleon.nrrd").string());
  EXPECT_EQ(v.dims(), (Dims{41, 41, 41}));
  EXPECT_EQ(v.type(), ScalarType::U8);
  EXPECT_EQ(v.spacing_mm(), (Vec3d{1, 1, 1}));
  EXPECT_EQ(v.range().min, 0.0);  // as "teem-unu minmax" reports
  EXPECT_EQ(v.range().max, 249.0);
}

TEST(NrrdRealData, Walnut) {
  TFWB_REQUIRE_SHARED_DATA();
  const Volume v = load_volume((shared_data_dir() / "walnut" / "walnut.nhdr").string());
  EXPECT_EQ(v.dims(), (Dims{128, 96, 114}));
  EXPECT_EQ(v.type(), ScalarType::U16);
  EXPECT_EQ(v.spacing_mm(), (Vec3d{0.015625, 0.015625, 0.015625}));
  EXPECT_EQ(v.range().max, 22526.0);
}

TEST(NrrdRealData, HeadsqFromNinetyThreeSliceFiles) {
  TFWB_REQUIRE_SHARED_DATA();
  const fs::path folder = shared_data_dir() / "headsq";
  const Volume v = load_volume((folder / "quarter.nhdr").string());
  EXPECT_EQ(v.dims(), (Dims{64, 64, 93}));
  EXPECT_EQ(v.type(), ScalarType::I16);
  EXPECT_EQ(v.spacing_mm(), (Vec3d{3.2, 3.2, 1.5}));
  // Slice 40 is file quarter.41, little-endian 16-bit.
  const std::string slice = read_text(folder / "quarter.41");
  ASSERT_EQ(slice.size(), 64u * 64u * 2u);
  EXPECT_EQ(std::memcmp(v.bytes().data() + 40 * 64 * 64 * 2, slice.data(), slice.size()), 0);
  EXPECT_EQ(v.range().min, 0.0);  // as "teem-unu minmax" reports
  EXPECT_EQ(v.range().max, 3926.0);
}
