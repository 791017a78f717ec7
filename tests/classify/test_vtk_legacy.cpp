// Legacy VTK reader against VTK itself: the real ironProt.vtk and files that VTK's
// vtkStructuredPointsWriter writes in ASCII and BINARY for each voxel type, both arrays of each;
// and hand-made files for what VTK's writer never writes (no LOOKUP_TABLE, ASPECT_RATIO, other
// sections to step over, METADATA, %20 in names).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "classify/io/volume_io.h"
#include "classify/io/vtk_legacy_reader.h"
#include "support/byte_order.h"
#include "support/temp_folder_test.h"
#include "support/test_support.h"
#include "support/vtk_reference.h"

using namespace tfwb;

namespace {

std::vector<std::byte> text_bytes(const std::string& text, const std::vector<std::byte>& data = {}) {
  std::vector<std::byte> out(text.size());
  std::memcpy(out.data(), text.data(), text.size());
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

class VtkLegacyTest : public test::TempFolderTest {
 protected:
  using TempFolderTest::write;
  std::string write(const std::string& name, const std::string& text) { return write(name, text_bytes(text)); }
  static Volume read(const std::string& path, const std::string& array = "") {
    ReadOptions options;
    options.array = array;
    return read_vtk_legacy(path, options);
  }
};

}  // namespace

TEST_F(VtkLegacyTest, IronProtAgreesWithVtk) {
  TFWB_REQUIRE_SHARED_DATA();
  TFWB_REQUIRE_VTK_PYTHON();
  const auto path = test::shared_data_dir() / "ironprot/ironProt.vtk";
  const Volume v = load_volume(path.string());
  EXPECT_EQ(v.metadata().reader, "VTK legacy");
  EXPECT_EQ(v.metadata().space, "");
  EXPECT_EQ(v.dims(), (Dims{68, 68, 68}));
  EXPECT_EQ(v.type(), ScalarType::U8);
  EXPECT_EQ(v.range().max, 255.0);
  test::expect_same_as_vtk(v, test::vtk_read("legacy", path, dir.path()), "ironProt.vtk");
}

TEST_F(VtkLegacyTest, EveryTypeVtkWritesInAsciiAndBinaryBothArrays) {
  TFWB_REQUIRE_VTK_PYTHON();
  const auto r = test::run_command("/usr/bin/python3 " + test::vtk_reference_script() + " write " + dir.path().string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<std::pair<std::string, ScalarType>> types{{"u8", ScalarType::U8},   {"i16", ScalarType::I16},
                                                              {"u16", ScalarType::U16}, {"i32", ScalarType::I32},
                                                              {"f32", ScalarType::F32}, {"f64", ScalarType::F64}};
  for (const auto& [name, type] : types) {
    for (const std::string mode : {"ascii", "binary"}) {
      const auto path = dir / (name + "_" + mode + ".vtk");
      const Volume first = read(path.string());
      EXPECT_EQ(first.type(), type) << path;
      EXPECT_EQ(first.spacing_mm(), (Vec3d{0.5, 1.25, 2.0})) << path;
      EXPECT_EQ(first.origin_mm(), (Vec3d{-1.0, 2.5, 3.0})) << path;
      const std::string written = (dir / (name + "_" + mode)).string();
      test::expect_same_as_vtk(first, test::vtk_reading(written + ".first"), path.string() + " first");
      // VTK writes the second array as a FIELD array: --array finds it by name.
      const Volume second = read(path.string(), "second");
      test::expect_same_as_vtk(second, test::vtk_reading(written + ".second"), path.string() + " second");
      EXPECT_NE(std::memcmp(first.bytes().data(), second.bytes().data(), first.byte_size()), 0) << path;
    }
  }
}

TEST_F(VtkLegacyTest, AsciiWithoutLookupTableAspectRatioAndSectionsToStepOver) {
  const std::string path = write("hand.vtk",
                                 "# vtk DataFile Version 2.0\n"
                                 "made by hand\n"
                                 "ascii\n"
                                 "dataset structured_points\n"
                                 "ORIGIN 1 2 3\n"
                                 "ASPECT_RATIO 0.25 0.5 4\n"
                                 "DIMENSIONS 3 2 1\n"
                                 "FIELD FieldData 1\n"
                                 "TIME 1 1 double\n"
                                 "7.5\n"
                                 "POINT_DATA 6\n"
                                 "VECTORS v float\n"
                                 "0 0 0 1 1 1 2 2 2 3 3 3 4 4 4 5 5 5\n"
                                 "METADATA\n"
                                 "COMPONENT_NAMES\n"
                                 "x\ny\nz\n"
                                 "\n"
                                 "SCALARS density short 1\n"
                                 "-7 0 12\n  32767\n-32768 5\n"
                                 "COLOR_SCALARS rgb 3\n"
                                 "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0\n"
                                 "COLOR_SCALARS grey 1\n"
                                 "0 0.5 1 0.2 0.002 0.998\n"
                                 "SCALARS my%20array unsigned_char\n"
                                 "LOOKUP_TABLE default\n"
                                 "1 2 3 4 5 6\n");
  const Volume v = read(path);
  EXPECT_EQ(v.dims(), (Dims{3, 2, 1}));
  EXPECT_EQ(v.type(), ScalarType::I16);
  EXPECT_EQ(v.spacing_mm(), (Vec3d{0.25, 0.5, 4}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{1, 2, 3}));
  const std::vector<double> expected{-7, 0, 12, 32767, -32768, 5};
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(v.value(i), expected[i]) << i;
  // The second SCALARS by its name, %20 read as a space.
  const Volume named = read(path, "my array");
  EXPECT_EQ(named.type(), ScalarType::U8);
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(named.value(i), static_cast<double>(i + 1)) << i;
  // COLOR_SCALARS in ASCII are fractions of 255, rounded as VTK rounds them.
  const Volume grey = read(path, "grey");
  EXPECT_EQ(grey.type(), ScalarType::U8);
  const std::vector<double> bytes{0, 128, 255, 51, 1, 254};
  for (std::size_t i = 0; i < bytes.size(); ++i) EXPECT_EQ(grey.value(i), bytes[i]) << i;
}

TEST_F(VtkLegacyTest, BinaryIsBigEndianAfterTheLineEndAndSkipsVectorsAndLookupTables) {
  const std::vector<float> vectors(2 * 2 * 2 * 3, 9.0f);
  const std::vector<std::int32_t> values{-2147483647 - 1, -1, 0, 1, 256, 65536, 2147483647, 42};
  std::vector<std::byte> data = text_bytes(
      "# vtk DataFile Version 3.0\ntitle\nBINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 2\nSPACING 1 2 3\n"
      "POINT_DATA 8\nVECTORS v float\n",
      test::bytes_in_order(vectors, Endian::Big));
  const auto append = [&](const std::string& text, const std::vector<std::byte>& bytes = {}) {
    const auto more = text_bytes(text, bytes);
    data.insert(data.end(), more.begin(), more.end());
  };
  append("\nLOOKUP_TABLE colours 2\n", std::vector<std::byte>(8, std::byte{0x0a}));  // line ends as data
  append("\nSCALARS ints int\n", test::bytes_in_order(values, Endian::Big));  // no LOOKUP_TABLE line
  append("\n");
  const Volume v = read(write("bin.vtk", data));
  EXPECT_EQ(v.type(), ScalarType::I32);
  EXPECT_EQ(v.spacing_mm(), (Vec3d{1, 2, 3}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{0, 0, 0}));
  for (std::size_t i = 0; i < values.size(); ++i) EXPECT_EQ(v.value(i), values[i]) << i;
}

TEST_F(VtkLegacyTest, WithoutScalarsTheFirstFieldArrayIsReadAndSaidSo) {
  const std::string path = write("field.vtk",
                                 "# vtk DataFile Version 4.2\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 1 1\n"
                                 "POINT_DATA 2\nFIELD FieldData 2\nwide 2 2 float\n1 2 3 4\nnarrow 1 2 double\n0.5 -0.25\n");
  const Volume v = load_volume(path);
  EXPECT_EQ(v.type(), ScalarType::F64);
  EXPECT_EQ(v.value(0), 0.5);
  EXPECT_EQ(v.value(1), -0.25);
  ASSERT_EQ(v.metadata().notes.size(), 1u);
  EXPECT_NE(v.metadata().notes[0].find("read FIELD array 'narrow'"), std::string::npos) << v.metadata().notes[0];
}

TEST_F(VtkLegacyTest, OnlyTwoHexDigitsAfterAPercentSignAreAnEscape) {
  const std::string path = write("names.vtk",
                                 "# vtk DataFile Version 4.2\nt\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 1 1 1\n"
                                 "POINT_DATA 1\nSCALARS odd%-1 float\n5\nSCALARS pct%41%4 float\n6\n");
  EXPECT_EQ(read(path, "odd%-1").value(0), 5.0);
  EXPECT_EQ(read(path, "pctA%4").value(0), 6.0);
}
