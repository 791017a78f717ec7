// The .vti reader's refusals of a file's structure: XML that is not well-formed, not image
// data, missing or bad ImageData and Piece attributes, layout attributes it does not know,
// arrays it cannot read or cannot find. Each Error names the file, the line and element, and
// the attribute.
#include <gtest/gtest.h>

#include <string>

#include "classify/io/vti_reader.h"
#include "support/expect_error.h"
#include "support/temp_folder_test.h"
#include "support/vti_files.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

const std::string kArray = point_data(data_array("UInt16", "a", "ascii", "1 2 3 4"));

class VtiErrorTest : public TempFolderTest {
 protected:
  void expect_refused(const Bytes& file, const std::string& position, const std::string& message,
                      const ReadOptions& options = {}) {
    const std::string path = write("bad.vti", file);
    expect_error([&] { read_vti(path, options); }, path, position_containing(position), message);
  }
  void expect_refused(const std::string& xml, const std::string& position, const std::string& message) {
    expect_refused(bytes_of(xml), position, message);
  }
};

TEST_F(VtiErrorTest, NotImageData) {
  std::string xml = vti_xml("", kArray) + "</VTKFile>\n";
  xml.replace(xml.find("ImageData"), 9, "PolyData");
  expect_refused(xml, "line 2, <VTKFile>", "type=\"PolyData\": tfwb reads VTK XML image data");
  expect_refused("<?xml version=\"1.0\"?>\n<Image type=\"ImageData\"/>\n", "line 2, <Image>",
                 "not a VTK XML file: its root element is <Image>");
}

TEST_F(VtiErrorTest, XmlThatIsNotWellFormedNamesTheLine) {
  std::string xml = vti_xml("", kArray) + "</VTKFile>\n";
  xml.replace(xml.find("</Piece>"), 8, "</Peace>");
  expect_refused(xml, "line 8", "not well-formed XML");
  expect_refused("<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">\n  <ImageData WholeExtent=\"0 1 0 1 0 0>\n",
                 "line 3", "not well-formed XML");
}

TEST_F(VtiErrorTest, AnElementLeftOpenBeforeAppendedData) {
  const std::string xml =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\">\n  <ImageData WholeExtent=\"0 0 0 0 0 0\">\n";
  expect_refused(with_appended(xml, words(4, {2, 0})), "line 4", "an element before <AppendedData> is not closed");
}

TEST_F(VtiErrorTest, AppendedDataStartTagNeverClosed) {
  const std::string xml = vti_xml("", point_data(data_array("UInt16", "a", "appended", "", " offset=\"0\"")));
  expect_refused(xml + "  <AppendedData encoding=\"raw\"", "line 10", "the <AppendedData> start tag is never closed");
}

TEST_F(VtiErrorTest, AppendedDataWithoutItsUnderscore) {
  const std::string xml = vti_xml("", point_data(data_array("UInt16", "a", "appended", "", " offset=\"0\"")));
  expect_refused(bytes_of(xml + "  <AppendedData encoding=\"raw\">\n   xyz</AppendedData></VTKFile>"), "line 10",
                 "<AppendedData> has no '_' before its data");
}

TEST_F(VtiErrorTest, WholeExtentMissingShortEmptyOrNotIntegers) {
  std::string xml = vti_xml("", kArray) + "</VTKFile>\n";
  const std::string no_whole = std::string(xml).replace(xml.find(" WholeExtent=\"0 1 0 1 0 0\""), 26, "");
  expect_refused(no_whole, "line 3, <ImageData>", "has no WholeExtent attribute");
  expect_refused(vti_xml("", kArray, "0 1 0 1 0") + "</VTKFile>", "line 3, <ImageData>",
                 "attribute WholeExtent=\"0 1 0 1 0\" needs 6 integers");
  expect_refused(vti_xml("", kArray, "0 1 3 2 0 0") + "</VTKFile>", "line 3, <ImageData>", "is empty along axis y");
  expect_refused(vti_xml("", kArray, "0 1 0 1.5 0 0") + "</VTKFile>", "line 3, <ImageData>",
                 "holds '1.5', not an index");
}

TEST_F(VtiErrorTest, NoImageDataOrNoPiece) {
  expect_refused("<VTKFile type=\"ImageData\">\n</VTKFile>\n", "line 1, <VTKFile>", "has no <ImageData> element");
  expect_refused("<VTKFile type=\"ImageData\">\n<ImageData WholeExtent=\"0 1 0 1 0 0\"/>\n</VTKFile>\n",
                 "line 2, <ImageData>", "has no <Piece>");
}

TEST_F(VtiErrorTest, UnknownLayoutAttributes) {
  expect_refused(vti_xml("compressor=\"vtkSnappyDataCompressor\"", kArray) + "</VTKFile>", "line 2, <VTKFile>",
                 "unknown attribute compressor=\"vtkSnappyDataCompressor\"; tfwb reads vtkZLibDataCompressor");
  expect_refused(vti_xml("byte_order=\"Middle\"", kArray) + "</VTKFile>", "line 2, <VTKFile>",
                 "attribute byte_order=\"Middle\" is neither LittleEndian nor BigEndian");
  expect_refused(vti_xml("header_type=\"Int16\"", kArray) + "</VTKFile>", "line 2, <VTKFile>",
                 "attribute header_type=\"Int16\" is neither UInt32 nor UInt64");
}

TEST_F(VtiErrorTest, TypesAndComponentsTfwbDoesNotRead) {
  expect_refused(vti_xml("", point_data(data_array("Float16", "a", "ascii", "1 2 3 4"))) + "</VTKFile>",
                 "line 6, <DataArray>", "unknown attribute type=\"Float16\"; tfwb reads UInt8, Int8");
  expect_refused(vti_xml("", point_data(data_array("Int64", "a", "ascii", "1 2 3 4"))) + "</VTKFile>",
                 "line 6, <DataArray>", "type=\"Int64\" is not supported: tfwb keeps no 64-bit integer voxels");
  expect_refused(vti_xml("", point_data(data_array("UInt8", "rgb", "ascii", "1 2 3 4 5 6 7 8 9 10 11 12",
                                                   " NumberOfComponents=\"3\""))) +
                     "</VTKFile>",
                 "line 6, <DataArray>", "NumberOfComponents=\"3\": tfwb reads scalar arrays (one component) only");
}

TEST_F(VtiErrorTest, ArraysThatAreNotThere) {
  const std::string two =
      point_data(data_array("UInt16", "u", "ascii", "1 2 3 4") + data_array("Int8", "i", "ascii", "1 2 3 4"));
  ReadOptions options;
  options.array = "density";
  expect_refused(closed(vti_xml("", two)), "line 5, <PointData>",
                 "no point-data array named 'density'; the file has u and i", options);
  expect_refused(closed(vti_xml("", point_data(data_array("UInt16", "u", "ascii", "1 2 3 4"), "v"))),
                 "line 5, <PointData>", "the Scalars array 'v' is not among the arrays; the file has u");
  expect_refused(closed(vti_xml("", "      <CellData>" + data_array("UInt16", "c", "ascii", "1") + "</CellData>\n")),
                 "line 4, <Piece>", "has only cell data; tfwb reads point data");
  expect_refused(closed(vti_xml("", point_data(""))), "line 5, <PointData>", "has no point-data array");
}

TEST_F(VtiErrorTest, FormatsAndAppendedEncodings) {
  expect_refused(closed(vti_xml("", point_data(data_array("UInt16", "a", "hex", "01020304")))), "line 6, <DataArray>",
                 "unknown attribute format=\"hex\"; VTK writes ascii, binary or appended");
  const std::string appended = vti_xml("", point_data(data_array("UInt16", "a", "appended", "", " offset=\"0\"")));
  expect_refused(closed(appended), "line 6, <DataArray>", "format=\"appended\" but the file has no <AppendedData>");
  expect_refused(with_appended(appended, words(4, {8, 0, 0}), "hex"), "line 10, <AppendedData>",
                 "unknown attribute encoding=\"hex\"; VTK writes raw or base64");
  const std::string no_offset = vti_xml("", point_data(data_array("UInt16", "a", "appended", "", " offset=\"-4\"")));
  expect_refused(with_appended(no_offset, words(4, {8, 0, 0})), "line 6, <DataArray>",
                 "attribute offset=\"-4\" is not a byte offset");
}

TEST_F(VtiErrorTest, BadGeometry) {
  expect_refused(closed(vti_xml("", kArray, "0 1 0 1 0 0", " Origin=\"0 x 0\"")), "line 3, <ImageData>",
                 "attribute Origin=\"0 x 0\" holds 'x', not a finite number");
  expect_refused(closed(vti_xml("", kArray, "0 1 0 1 0 0", " Spacing=\"1 0 1\"")), "line 3, <ImageData>",
                 "attribute Spacing=\"1 0 1\" is 0 along y");
  expect_refused(closed(vti_xml("", kArray, "0 1 0 1 0 0", " Direction=\"1 0 0 0 1 0 0 0\"")), "line 3, <ImageData>",
                 "has 8 numbers, not 9");
}

TEST_F(VtiErrorTest, PiecesOutsideTheWholeExtentLeavingGapsOrOfAnotherType) {
  const auto file = [](const std::string& second_extent, const std::string& second_type) {
    return closed(
        "<VTKFile type=\"ImageData\">\n<ImageData WholeExtent=\"0 3 0 0 0 0\">\n<Piece Extent=\"0 1 0 0 0 0\">" +
        point_data(data_array("UInt8", "a", "ascii", "1 2")) + "</Piece>\n<Piece Extent=\"" + second_extent + "\">" +
        point_data(data_array(second_type, "a", "ascii", "3 4")) + "</Piece>\n</ImageData>\n");
  };
  expect_refused(file("3 4 0 0 0 0", "UInt8"), "line 7, <Piece>", "reaches outside the WholeExtent along x");
  expect_refused(file("1 2 0 0 0 0", "UInt8"), "line 2, <ImageData>",
                 "its 2 pieces give no value to 1 of the WholeExtent's 4 points");
  expect_refused(file("2 3 0 0 0 0", "Int8"), "<DataArray>", "has another type than in the first piece");
}

}  // namespace
