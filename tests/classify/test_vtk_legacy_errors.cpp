// Legacy VTK reader's refusals, each on a hand-made file: the Error names the file, the line (or
// the byte, in BINARY data) and what is wrong.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/io/vtk_legacy_reader.h"
#include "support/expect_error.h"
#include "support/temp_folder_test.h"

using namespace tfwb;

namespace {

using test::expect_error;
using test::position_is;

const std::string kHead = "# vtk DataFile Version 3.0\ntitle\n";
// Lines 1-6; POINT_DATA 24 on line 6.
const std::string kAsciiGrid = kHead + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 3 2\nPOINT_DATA 24\n";
const std::string kBinaryGrid = kHead + "BINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 3 2\nPOINT_DATA 24\n";

std::string values(std::size_t n, const std::string& value = "1") {
  std::string out;
  for (std::size_t i = 0; i < n; ++i) out += value + (i + 1 == n ? "\n" : " ");
  return out;
}

class VtkLegacyErrorTest : public test::TempFolderTest {
 protected:
  // Writes `text` and expects read_vtk_legacy to refuse it at `position` with `message`.
  void expect_refused(const std::string& text, const std::string& position, const std::string& message,
                      const std::string& array = "") {
    std::vector<std::byte> bytes(text.size());
    std::memcpy(bytes.data(), text.data(), text.size());
    const std::string path = write("bad.vtk", bytes);
    ReadOptions options;
    options.array = array;
    expect_error([&] { read_vtk_legacy(path, options); }, path, position_is(position), message);
  }
};

}  // namespace

TEST_F(VtkLegacyErrorTest, BadMagicLine) {
  expect_refused("# vtk DataFile\ntitle\nASCII\n", "line 1", "not a legacy VTK file");
  expect_refused("NRRD0004\n", "line 1", "'# vtk DataFile Version x.y', not 'NRRD0004'");
}

TEST_F(VtkLegacyErrorTest, NeitherAsciiNorBinary) {
  expect_refused(kHead + "TEXT\nDATASET STRUCTURED_POINTS\n", "line 3", "must say ASCII or BINARY, not 'TEXT'");
}

TEST_F(VtkLegacyErrorTest, OtherDatasetsAndUnknownOnes) {
  expect_refused(kHead + "ASCII\nDATASET RECTILINEAR_GRID\n", "line 4",
                 "tfwb reads STRUCTURED_POINTS (image data); this file holds a RECTILINEAR_GRID");
  expect_refused(kHead + "ASCII\nDATASET POLYDATA\n", "line 4", "this file holds a POLYDATA");
  expect_refused(kHead + "ASCII\nDATASET UNSTRUCTURED_GRID\n", "line 4", "this file holds a UNSTRUCTURED_GRID");
  expect_refused(kHead + "ASCII\nDATASET STRUCTURED_GRID\n", "line 4", "this file holds a STRUCTURED_GRID");
  expect_refused(kHead + "ASCII\nDATASET IMAGE\n", "line 4", "unknown DATASET type 'IMAGE'");
  expect_refused(kHead + "ASCII\nFIELD data 1\n", "line 4", "expected DATASET STRUCTURED_POINTS after ASCII");
}

TEST_F(VtkLegacyErrorTest, GeometryFields) {
  const std::string grid = kHead + "ASCII\nDATASET STRUCTURED_POINTS\n";
  expect_refused(grid + "DIMENSIONS 4 0 2\n", "line 5", "DIMENSIONS' y value must be a whole number of at least 1");
  expect_refused(grid + "DIMENSIONS 4 3 2\nSPACING 1 -1 1\n", "line 6", "SPACING's y value must be greater than 0");
  expect_refused(grid + "DIMENSIONS 4 3 2\nORIGIN 0 nan 0\n", "line 6", "ORIGIN's y value must be a finite number");
  expect_refused(grid + "DIMENSIONS 4 3 2\nDIMENSIONS 4 3 2\n", "line 6", "DIMENSIONS is given twice (first on line 5)");
  expect_refused(grid + "DIMENSIONS 4 3 2\nEXTENT 0 3\n", "line 6", "unknown keyword 'EXTENT'");
  expect_refused(grid + "POINT_DATA 24\n", "line 5", "DIMENSIONS must come before POINT_DATA");
  expect_refused(grid + "DIMENSIONS 4 3 2\n", "line 6", "the file ends before POINT_DATA");
}

TEST_F(VtkLegacyErrorTest, PointDataCountMustMatchTheDimensions) {
  expect_refused(kHead + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 3 2\nPOINT_DATA 25\n", "line 6",
                 "POINT_DATA 25 does not match DIMENSIONS 4 3 2 (24 points)");
}

TEST_F(VtkLegacyErrorTest, CellDataIsRefused) {
  expect_refused(kHead + "ASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 4 3 2\nCELL_DATA 6\nSCALARS c float\n",
                 "line 6", "the data is CELL_DATA (one value per cell); tfwb reads POINT_DATA");
  expect_refused(kAsciiGrid + "CELL_DATA 6\nSCALARS c float\n", "", "POINT_DATA holds no arrays and the data is CELL_DATA");
}

TEST_F(VtkLegacyErrorTest, TruncatedBinaryDataFailsBeforeAllocating) {
  expect_refused(kBinaryGrid + "SCALARS s short\nLOOKUP_TABLE default\n" + std::string(47, '\0'), "byte 134",
                 "the file is truncated: SCALARS 's' needs 48 bytes of data here (24 values), the file has 47 left");
  // About 6 GB declared by a file of 150 bytes.
  expect_refused(kHead + "BINARY\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2000 1000 750\nPOINT_DATA 1500000000\n"
                         "SCALARS s float\n" + std::string(8, '\0'),
                 "byte 129", "needs 6000000000 bytes of data here (1500000000 values), the file has 8 left");
  // A section stepped over must be whole too.
  expect_refused(kBinaryGrid + "VECTORS v float\n" + std::string(10, '\0'), "byte 113",
                 "the file is truncated: VECTORS 'v' (line 7) needs 288 bytes of data here, the file has 10 left");
}

TEST_F(VtkLegacyErrorTest, TruncatedAsciiData) {
  expect_refused(kAsciiGrid + "SCALARS s float\n1 2 3\n", "byte 112",
                 "the file is truncated: SCALARS 's' needs at least 24 characters of data here (24 values)");
  expect_refused(kAsciiGrid + "SCALARS s float\n" + values(23) + std::string(10, ' '), "line 9",
                 "the file is truncated: SCALARS 's' ends after 23 of its 24 values");
}

TEST_F(VtkLegacyErrorTest, AsciiValuesOutOfRangeOrNotNumbers) {
  expect_refused(kAsciiGrid + "SCALARS s unsigned_char\nLOOKUP_TABLE default\n" + values(5) + "256\n" + values(18),
                 "line 10", "value 5 of SCALARS 's', '256', is not a unsigned_char (u8): out of its range or not whole");
  expect_refused(kAsciiGrid + "SCALARS s short\n" + values(3) + "1.5 " + values(20), "line 9",
                 "value 3 of SCALARS 's', '1.5', is not a short (i16)");
  expect_refused(kAsciiGrid + "SCALARS s float\n" + values(3) + "1e39 " + values(20), "line 9",
                 "value 3 of SCALARS 's', '1e39', is not a float (f32)");
  expect_refused(kAsciiGrid + "SCALARS s double\n" + values(3) + "abc " + values(20), "line 9",
                 "value 3 of SCALARS 's', 'abc', is not a double (f64)");
  expect_refused(kAsciiGrid + "COLOR_SCALARS c 1\n" + values(3) + "1.5 " + values(20), "line 9",
                 "'1.5', is not a colour value between 0 and 1");
}

TEST_F(VtkLegacyErrorTest, TypesTfwbCannotHold) {
  expect_refused(kAsciiGrid + "SCALARS s quaternion\n", "line 7", "unknown data type 'quaternion'");
  expect_refused(kAsciiGrid + "SCALARS s long\n" + values(24), "line 7", "SCALARS 's' holds 'long' values");
  expect_refused(kAsciiGrid + "SCALARS s vtktypeint64\n" + values(24), "line 7", "64-bit integers");
  expect_refused(kAsciiGrid + "SCALARS s bit\n" + values(24), "line 7", "bit values (eight to a byte)");
  // A 'long' array before the one wanted cannot be stepped over in BINARY: its size is not known.
  expect_refused(kBinaryGrid + "SCALARS a long\n" + std::string(96, '\0') + "\nSCALARS b short\n", "line 7",
                 "cannot step over SCALARS 'a' (line 7)", "b");
}

TEST_F(VtkLegacyErrorTest, SeveralComponentsAndNonScalarSections) {
  expect_refused(kAsciiGrid + "SCALARS rgb float 3\nLOOKUP_TABLE default\n" + values(72), "line 7",
                 "SCALARS 'rgb' has 3 components; tfwb reads one value per point");
  expect_refused(kAsciiGrid + "VECTORS v float\n" + values(72), "line 7",
                 "array 'v' is VECTORS (3 components per point)", "v");
  expect_refused(kAsciiGrid + "FIELD f 1\nshort 1 10 float\n" + values(10), "line 8",
                 "FIELD 'short' has 10 values, but POINT_DATA has 24 points");
  expect_refused(kAsciiGrid + "NORMALS n float\n" + values(72), "line 6",
                 "POINT_DATA holds no SCALARS, COLOR_SCALARS or FIELD array to read; it holds 'n' (NORMALS)");
}

TEST_F(VtkLegacyErrorTest, UnknownArrayNameListsTheArrays) {
  expect_refused(kAsciiGrid + "SCALARS first float\n" + values(24) + "VECTORS v float\n" + values(72) +
                     "FIELD f 1\nthird 1 24 int\n" + values(24),
                 "", "no point-data array named 'zzz' (--array); the file holds 'first' (SCALARS), 'v' (VECTORS), 'third' (FIELD)",
                 "zzz");
}

TEST_F(VtkLegacyErrorTest, UnknownSectionsAndMalformedLines) {
  expect_refused(kAsciiGrid + "GHOSTS g float\n", "line 7", "unknown point-data section 'GHOSTS'");
  expect_refused(kAsciiGrid + "SCALARS\n", "line 7", "SCALARS needs a name and a data type");
  expect_refused(kAsciiGrid + "SCALARS s float 0\n", "line 7", "SCALARS' number of components must be a whole number");
  expect_refused(kAsciiGrid + "FIELD f\n", "line 7", "FIELD needs a name and a number of arrays");
  expect_refused(kAsciiGrid + "FIELD f 1\nthird 1 -2 float\n", "line 8",
                 "the number of tuples of FIELD array 'third' must be a whole number, not '-2'");
  expect_refused(kAsciiGrid + "FIELD f 1\nhuge 4611686018427387904 8 float\n", "line 8",
                 "FIELD 'huge' (line 8) declares more values than can be counted");
  expect_refused(kAsciiGrid + "FIELD f 1\nnames 1 24 string\na\n", "line 8",
                 "cannot step over FIELD 'names' (line 8): its values are text, not numbers", "x");
  expect_refused(kAsciiGrid + "LOOKUP_TABLE t\n", "line 7", "LOOKUP_TABLE needs a name and a size");
  expect_refused(kAsciiGrid + "COLOR_SCALARS c\n", "line 7", "COLOR_SCALARS needs a name and a number of values");
  expect_refused(kAsciiGrid + "TEXTURE_COORDINATES t 2\n", "line 7",
                 "TEXTURE_COORDINATES needs a name, a dimension and a data type");
  expect_refused("# vtk DataFile Version 3.0", "line 1", "the file ends after its first line");
  expect_refused(kAsciiGrid + "FIELD f 1\nthird 1\n", "line 9",
                 "the file ends where the number of tuples of 'third' should follow");
}
