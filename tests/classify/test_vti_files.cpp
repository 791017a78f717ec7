// The .vti reader on hand-made files, for what VTK's writer does not show: the size header and
// the data base64-encoded as one stream or as two, full last blocks, arrays chosen by name, by
// Scalars or first, pieces put together, and the geometry (extent start, negative spacing,
// Direction, defaults).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "classify/io/vti_reader.h"
#include "support/temp_folder_test.h"
#include "support/vti_files.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

const std::vector<std::uint16_t> kValues{1, 300, 65535, 7};  // 2 x 2 x 1

class VtiFileTest : public TempFolderTest {
 protected:
  Volume read(const Bytes& file, const ReadOptions& options = {}) { return read_vti(write("v.vti", file), options); }
  void expect_values(const Volume& v, const std::vector<double>& expected) {
    ASSERT_EQ(v.voxel_count(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(v.value(i), expected[i]) << i;
  }
  void expect_k_values(const Volume& v) {
    EXPECT_EQ(v.type(), ScalarType::U16);
    expect_values(v, {1, 300, 65535, 7});
  }
};

TEST_F(VtiFileTest, AsciiWithoutGeometryAttributesHasVtksDefaults) {
  const Volume v = read(closed(vti_xml("", point_data(data_array("UInt16", "a", "ascii", "\n 1 300\n 65535   7 \n")))));
  expect_k_values(v);
  EXPECT_EQ(v.dims(), (Dims{2, 2, 1}));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{1, 1, 1}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{0, 0, 0}));
  EXPECT_EQ(v.metadata().axes[1], (Vec3d{0, 1, 0}));
  EXPECT_EQ(v.metadata().space, "");
}

TEST_F(VtiFileTest, InlineBase64HeaderAndDataInOneStreamOrTwo) {
  const Bytes data = values_bytes(kValues);
  for (std::size_t header : {4u, 8u}) {
    const std::string attrs = header == 4 ? "header_type=\"UInt32\"" : "header_type=\"UInt64\"";
    const std::string one = base64(words(header, {data.size()}) + data);
    const std::string two = base64(words(header, {data.size()})) + base64(data);
    EXPECT_NE(one, two);
    for (const std::string& text : {one, two})
      expect_k_values(
          read(closed(vti_xml(attrs, point_data(data_array("UInt16", "a", "binary", "\n   " + text + "\n"))))));
  }
}

TEST_F(VtiFileTest, InlineCompressedBlocksWithEachCompressor) {
  const Bytes data = values_bytes(kValues);
  const std::pair<std::string, Bytes> cases[] = {{"vtkZLibDataCompressor", zlib_block(data)},
                                                 {"vtkLZ4DataCompressor", lz4_block(data)},
                                                 {"vtkLZMADataCompressor", xz_block(data)}};
  for (const auto& [compressor, block] : cases) {
    SCOPED_TRACE(compressor);
    const std::string text = base64(words(4, {1, 8, 8, block.size()})) + base64(block);
    expect_k_values(read(
        closed(vti_xml("compressor=\"" + compressor + "\"", point_data(data_array("UInt16", "a", "binary", text))))));
  }
}

TEST_F(VtiFileTest, FullLastBlockIsDeclaredAsZero) {
  // Two blocks of 4 bytes; lastblocksize 0: the last block is full, as VTK writes it.
  const Bytes data = values_bytes(kValues);
  const Bytes a = zlib_block(Bytes(data.begin(), data.begin() + 4)),
              b = zlib_block(Bytes(data.begin() + 4, data.end()));
  const std::string xml = vti_xml("compressor=\"vtkZLibDataCompressor\" header_type=\"UInt64\"",
                                  point_data(data_array("UInt16", "a", "appended", "", " offset=\"0\"")));
  expect_k_values(read(with_appended(xml, words(8, {2, 4, 0, a.size(), b.size()}) + a + b)));
}

TEST_F(VtiFileTest, ArrayByNameByScalarsOrTheFirst) {
  const Bytes first = words(4, {8}) + values_bytes(kValues);
  const Bytes second = words(4, {32}) + values_bytes(std::vector<double>{0.5, -2, 3, 4});
  const std::string offset = " offset=\"" + std::to_string(base64(first).size()) + "\"";
  const std::string arrays =
      data_array("UInt16", "u", "appended", "", " offset=\"0\"") + data_array("Float64", "d", "appended", "", offset);
  const Bytes data = bytes_of(base64(first) + base64(second));
  const std::vector<double> d{0.5, -2, 3, 4};
  expect_k_values(read(with_appended(vti_xml("", point_data(arrays)), data, "base64")));
  expect_values(read(with_appended(vti_xml("", point_data(arrays, "d")), data, "base64")), d);
  ReadOptions by_name;
  by_name.array = "u";
  expect_k_values(read(with_appended(vti_xml("", point_data(arrays, "d")), data, "base64"), by_name));
}

TEST_F(VtiFileTest, PiecesArePutTogetherIntoTheWholeExtent) {
  // Whole extent x 1..4, y 0..1; two pieces split along x, the first written after the second.
  const std::string xml =
      "<VTKFile type=\"ImageData\" version=\"1.0\">\n"
      "<ImageData WholeExtent=\"1 4 0 1 0 0\" Origin=\"10 0 0\" Spacing=\"2 1 1\">\n"
      "<Piece Extent=\"3 4 0 1 0 0\"><PointData>" +
      data_array("Int8", "a", "ascii", "3 4 7 8") + "</PointData></Piece>\n<Piece Extent=\"1 2 0 1 0 0\"><PointData>" +
      data_array("Int8", "a", "ascii", "1 2 5 -6") + "</PointData></Piece>\n</ImageData>\n";
  const Volume v = read(closed(xml));
  EXPECT_EQ(v.dims(), (Dims{4, 2, 1}));
  expect_values(v, {1, 2, 3, 4, 5, -6, 7, 8});
  EXPECT_EQ(v.origin_mm(), (Vec3d{12, 0, 0}));  // the first point, at x index 1
}

TEST_F(VtiFileTest, NegativeSpacingFlipsItsAxis) {
  const Volume v = read(closed(vti_xml("", point_data(data_array("UInt16", "a", "ascii", "1 300 65535 7")),
                                       "0 1 2 3 0 0", " Origin=\"1 2 3\" Spacing=\"0.5 -2 1\"")));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{0.5, 2, 1}));
  EXPECT_EQ(v.metadata().axes[1], (Vec3d{0, -1, 0}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{1, 2 - 2 * 2, 3}));  // index y 2 at Origin + 2 x (-2)
}

TEST_F(VtiFileTest, DirectionColumnsAreTheIndexAxes) {
  // Row-major 3x3: index x goes along world y, index y along world -x.
  const Volume v = read(closed(vti_xml("", point_data(data_array("UInt16", "a", "ascii", "1 300 65535 7")),
                                       "1 2 0 1 0 0", " Spacing=\"3 1 1\" Direction=\"0 -1 0  1 0 0  0 0 1\"")));
  EXPECT_EQ(v.metadata().axes[0], (Vec3d{0, 1, 0}));
  EXPECT_EQ(v.metadata().axes[1], (Vec3d{-1, 0, 0}));
  EXPECT_EQ(v.metadata().axes[2], (Vec3d{0, 0, 1}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{0, 3, 0}));  // index x 1 at 1 x 3 along world y
  EXPECT_EQ(v.metadata().space, "");
}

}  // namespace
