// MetaImage's TransformMatrix (and its other names Rotation, Orientation) as the volume's axes in
// LPS, as ITK's MetaImageIO reads it (row i the direction of index axis i), and its refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/io/metaimage_reader.h"
#include "support/expect_error.h"
#include "support/temp_folder_test.h"

using namespace tfwb;

namespace {

class MetaImageOrientationTest : public test::TempFolderTest {
 protected:
  // A 4 x 3 x 2 unsigned char volume with `fields` before ElementDataFile.
  std::string write_header(const std::string& fields, const std::string& dims = "NDims = 3\nDimSize = 4 3 2\n") {
    write("v.raw", std::vector<std::byte>(24));
    std::string header = "ObjectType = Image\n" + dims + "ElementType = MET_UCHAR\n" + fields + "ElementDataFile = v.raw\n";
    const std::vector<std::byte> bytes(reinterpret_cast<const std::byte*>(header.data()),
                                       reinterpret_cast<const std::byte*>(header.data()) + header.size());
    return write("v.mhd", bytes);
  }
  void expect_axes(const Volume& v, const std::array<Vec3d, 3>& axes) {
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(v.metadata().axes[i][c], axes[i][c], 1e-12) << i << " " << c;
  }
};

TEST_F(MetaImageOrientationTest, TransformMatrixRowsAreTheIndexAxesInLps) {
  const Volume v = read_metaimage(write_header("TransformMatrix = 0 1 0 -1 0 0 0 0 1\n"));
  EXPECT_EQ(v.metadata().space, "LPS");
  expect_axes(v, {{{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}}});
  EXPECT_EQ(orientation_letters(v.metadata()), "PRS");
}

TEST_F(MetaImageOrientationTest, RowsAreNormalisedAndTheOtherNamesWork) {
  const Volume r = read_metaimage(write_header("Rotation = 2 0 0 0 0 -3 0 0.5 0\n"));
  expect_axes(r, {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}});
  const Volume o = read_metaimage(write_header("Orientation = -1 0 0 0 1 0 0 0 1\n"));
  expect_axes(o, {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
}

TEST_F(MetaImageOrientationTest, WithoutAMatrixTheVolumeHasNoOrientation) {
  const Volume v = read_metaimage(write_header(""));
  EXPECT_EQ(v.metadata().space, "");
  expect_axes(v, {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}});
}

TEST_F(MetaImageOrientationTest, ATwoDimensionalMatrixTurnsTheSliceInItsPlane) {
  const Volume v = read_metaimage(write_header("TransformMatrix = 0 1 1 0\n", "NDims = 2\nDimSize = 4 6\n"));
  expect_axes(v, {{{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}});
}

TEST_F(MetaImageOrientationTest, BadMatricesAreRefusedNamingTheLine) {
  // ObjectType, NDims, DimSize, ElementType: the matrix is line 5.
  const std::string count = write_header("TransformMatrix = 1 0 0 0 1 0\n");
  test::expect_error([&] { read_metaimage(count); }, count, test::position_is("line 5"),
                     "TransformMatrix has 6 values but NDims 3 needs 9 (one row per axis)");
  const std::string zero = write_header("TransformMatrix = 1 0 0 0 0 0 0 0 1\n");
  test::expect_error([&] { read_metaimage(zero); }, zero, test::position_is("line 5"),
                     "TransformMatrix row 1 (index axis 1) has no direction");
  const std::string flat = write_header("TransformMatrix = 1 0 0 0 1 0 1 1 0\n");
  test::expect_error([&] { read_metaimage(flat); }, flat, test::position_is("line 5"),
                     "TransformMatrix's axes are linearly dependent");
  const std::string twice = write_header("TransformMatrix = 1 0 0 0 1 0 0 0 1\nRotation = 1 0 0 0 1 0 0 0 1\n");
  test::expect_error([&] { read_metaimage(twice); }, twice, test::position_is("line 6"), "given twice");
  const std::string nan = write_header("TransformMatrix = 1 0 0 0 nan 0 0 0 1\n");
  test::expect_error([&] { read_metaimage(nan); }, nan, test::position_is("line 5"), "is not a finite number");
}

}  // namespace
