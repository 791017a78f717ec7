// The .vti reader's refusals of an array's data: ascii values that are too few, too many or not
// of the type; size headers that disagree with the extent; base64 that is not base64;
// truncated appended data and offsets beyond it; compression headers that do not add up, and
// zlib, LZ4 and LZMA blocks that are corrupt or inflate to another size than declared. Each
// Error names the file, the line and <DataArray>.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <string>

#include "classify/io/vti_reader.h"
#include "support/expect_error.h"
#include "support/temp_folder_test.h"
#include "support/vti_files.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

// The process's peak resident memory so far, in MiB.
double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

const Bytes kData = values_bytes(std::vector<std::uint16_t>{1, 300, 65535, 7});  // 2 x 2 x 1, 8 bytes

class VtiDataErrorTest : public TempFolderTest {
 protected:
  void expect_refused(const Bytes& file, const std::string& message,
                      const std::string& position = "line 6, <DataArray>") {
    const std::string path = write("bad.vti", file);
    expect_error([&] { read_vti(path); }, path, position_containing(position), message);
  }
  // UInt16 ascii / inline binary / appended raw data in a 2 x 2 x 1 file.
  Bytes ascii(const std::string& text, const std::string& type = "UInt16") {
    return closed(vti_xml("", point_data(data_array(type, "a", "ascii", text))));
  }
  Bytes binary(const std::string& text, const std::string& compressor = "") {
    return closed(vti_xml(compressor.empty() ? "" : "compressor=\"" + compressor + "\"",
                          point_data(data_array("UInt16", "a", "binary", text))));
  }
  Bytes appended(const Bytes& data, const std::string& compressor = "", const std::string& offset = "0") {
    return with_appended(vti_xml(compressor.empty() ? "" : "compressor=\"" + compressor + "\"",
                                 point_data(data_array("UInt16", "a", "appended", "", " offset=\"" + offset + "\""))),
                         data);
  }
};

TEST_F(VtiDataErrorTest, AsciiValuesTooFewTooManyOrNotOfTheType) {
  expect_refused(ascii("1 2 3"), "ascii data holds 3 values but the extent needs 4");
  expect_refused(ascii("1 2 3 4 5"), "ascii data holds more than the 4 values the extent needs");
  expect_refused(ascii("1 2 3.5 4"), "ascii value 2 '3.5' is not a valid u16");
  expect_refused(ascii("1 2 70000 4"), "ascii value 2 '70000' is not a valid u16");
  expect_refused(ascii("1 2 -129 4", "Int8"), "ascii value 2 '-129' is not a valid i8");
}

TEST_F(VtiDataErrorTest, SizeHeaderDisagreesWithTheExtent) {
  expect_refused(binary(base64(words(4, {6}) + kData)), "data size header says 6 bytes but the extent and type need 8");
  expect_refused(appended(words(4, {16}) + kData + kData),
                 "data size header says 16 bytes but the extent and type need 8");
}

TEST_F(VtiDataErrorTest, Base64ThatIsNotBase64OrEndsEarly) {
  std::string text = base64(words(4, {8}) + kData);
  expect_refused(binary(text.substr(0, 8)),
                 "data ends early: 8 bytes are needed for the data but only 2 are left (after base64");
  expect_refused(binary(text.substr(0, text.size() - 2)),
                 "data ends early: 8 bytes are needed for the data but only 6 are left (after base64");
  expect_refused(binary(text.substr(0, 6)), "base64 data ends inside a group of four characters");
  text[5] = '*';
  expect_refused(binary(text), "base64 data holds '*' at character 5, which is not base64");
  expect_refused(binary("AA=A" + text), "base64 data goes on inside a padded group");
}

TEST_F(VtiDataErrorTest, TruncatedAppendedData) {
  // The file ends inside the data, without the closing tags: the data runs to the end of the file.
  const Bytes data = words(4, {8}) + kData;
  const std::size_t footer = bytes_of("\n  </AppendedData>\n</VTKFile>\n").size();
  Bytes file = appended(data);
  file.resize(file.size() - footer - 5);
  expect_refused(file, "data ends early: 8 bytes are needed for the data but only 3 are left");
  file.resize(file.size() - 5);
  expect_refused(file, "data ends early: 4 bytes are needed for the size header but only 2 are left");
  // The white space before </AppendedData> is not data, but too little for 8 bytes.
  expect_refused(appended(Bytes(data.begin(), data.begin() + 8)),
                 "data ends early: 8 bytes are needed for the data but only 7 are left");
}

TEST_F(VtiDataErrorTest, OffsetBeyondTheAppendedData) {
  expect_refused(appended(words(4, {8}) + kData, "", "100"),
                 "offset 100 is beyond the appended data, which holds 15 bytes");
}

TEST_F(VtiDataErrorTest, CorruptZlibBlock) {
  Bytes block = zlib_block(kData);
  block[block.size() / 2] ^= std::byte(0x5a);
  block[2] ^= std::byte(0xff);
  expect_refused(appended(one_block(4, kData, block), "vtkZLibDataCompressor"), "zlib block is corrupt",
                 "line 6, <DataArray>, block 1 of 1");
}

TEST_F(VtiDataErrorTest, BlocksThatInflateToAnotherSizeThanDeclared) {
  // Two blocks of 4 bytes declared; the first holds all 8.
  const Bytes half(kData.begin(), kData.begin() + 4);
  const auto two_blocks = [&](const Bytes& a, const Bytes& b) {
    return words(4, {2, 4, 4, a.size(), b.size()}) + a + b;
  };
  expect_refused(appended(two_blocks(zlib_block(kData), zlib_block(half)), "vtkZLibDataCompressor"),
                 "zlib block inflates to more than its declared 4 bytes", "block 1 of 2");
  expect_refused(appended(two_blocks(zlib_block(half), zlib_block(Bytes(2))), "vtkZLibDataCompressor"),
                 "zlib block inflates to 2 bytes, not its declared 4", "block 2 of 2");
  expect_refused(appended(two_blocks(lz4_block(kData), lz4_block(half)), "vtkLZ4DataCompressor"),
                 "LZ4 block is corrupt or inflates to more than its declared 4 bytes", "block 1 of 2");
  expect_refused(appended(two_blocks(lz4_block(half), lz4_block(Bytes(2))), "vtkLZ4DataCompressor"),
                 "LZ4 block inflates to 2 bytes, not its declared 4", "block 2 of 2");
  expect_refused(appended(two_blocks(xz_block(kData), xz_block(half)), "vtkLZMADataCompressor"),
                 "LZMA block inflates to more than its declared 4 bytes", "block 1 of 2");
  expect_refused(appended(two_blocks(xz_block(half), xz_block(Bytes(2))), "vtkLZMADataCompressor"),
                 "LZMA block inflates to 2 bytes, not its declared 4", "block 2 of 2");
  Bytes corrupt = xz_block(kData);
  corrupt[corrupt.size() / 2] ^= std::byte(0xff);
  expect_refused(appended(one_block(4, kData, corrupt), "vtkLZMADataCompressor"), "LZMA block is corrupt");
}

TEST_F(VtiDataErrorTest, CompressionHeadersThatDoNotAddUp) {
  const Bytes block = zlib_block(kData);
  expect_refused(appended(words(4, {1, 6, 6, block.size()}) + block, "vtkZLibDataCompressor"),
                 "the compression header (1 blocks of 6 bytes, the last 6) does not give the 8 bytes");
  // An absurd block count is refused before anything is allocated for it.
  expect_refused(appended(words(4, {4000000000u, 4, 0}) + block, "vtkZLibDataCompressor"),
                 "does not give the 8 bytes the extent and type need");
  expect_refused(appended(words(4, {2, 4, 4, 10}), "vtkZLibDataCompressor"),
                 "data ends early: 8 bytes are needed for the compressed block sizes but only 7 are left");
  expect_refused(appended(words(4, {1, 8, 8, 500}) + block, "vtkZLibDataCompressor"),
                 "data ends early: 500 bytes are needed for block 1 of 1");
  const Bytes huge = words(8, {1, 8, 8, std::uint64_t(1) << 63}) + block;
  expect_refused(with_appended(vti_xml("compressor=\"vtkZLibDataCompressor\" header_type=\"UInt64\"",
                                       point_data(data_array("UInt16", "a", "appended", "", " offset=\"0\""))),
                               huge),
                 "block 1 of 1 declares an impossible compressed size 9223372036854775808");
}

// A small file that declares 1 GiB of values is refused from what its data can hold, before the
// volume is allocated: the peak memory does not grow by the gigabyte.
TEST_F(VtiDataErrorTest, AHugeExtentWithLittleDataIsRefusedBeforeTheVolumeIsAllocated) {
  const std::string whole = "0 1023 0 1023 0 1023";  // 2^30 UInt8 points
  const auto file = [&](const std::string& file_attrs, const std::string& array) {
    return vti_xml(file_attrs, point_data(array), whole);
  };
  const double before = peak_rss_mib();
  expect_refused(closed(file("", data_array("UInt8", "a", "ascii", "1 2 3 4 5 6"))),
                 "ascii data holds 6 values but the extent needs 1073741824");
  expect_refused(closed(file("", data_array("UInt8", "a", "binary", base64(words(4, {1u << 30}) + kData)))),
                 "data ends early: 1073741824 bytes are needed for the data but only");
  const Bytes one_gib = words(8, {1, 1u << 30, 1u << 30});
  const Bytes block = zlib_block(kData);
  expect_refused(with_appended(file("header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
                                    data_array("UInt8", "a", "appended", "", " offset=\"0\"")),
                               one_gib + words(8, {block.size()}) + block),
                 "declares 1073741824 bytes from a compressed block of " + std::to_string(block.size()) +
                     ", more than its compressor can inflate to",
                 "block 1 of 1");
  expect_refused(with_appended(file("header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\"",
                                    data_array("UInt8", "a", "appended", "", " offset=\"0\"")),
                               one_gib + words(8, {1u << 20}) + block),
                 "data ends early: 1048576 bytes are needed for block 1 of 1 but only");
  EXPECT_LT(peak_rss_mib() - before, 256.0);
}

TEST_F(VtiDataErrorTest, PiecesHoldingFewerPointsThanTheWholeExtentAreRefusedFirst) {
  const Bytes file = closed(
      "<VTKFile type=\"ImageData\">\n<ImageData WholeExtent=\"0 1023 0 1023 0 1023\">\n<Piece Extent=\"0 1 0 0 0 0\">" +
      point_data(data_array("UInt8", "a", "ascii", "1 2")) + "</Piece>\n</ImageData>\n");
  expect_refused(file, "its 1 pieces hold 2 points, fewer than the WholeExtent's 1073741824", "line 2, <ImageData>");
}

}  // namespace
