// The DICOM reader on real series (../shared/data): a Philips CT folder equal to pydicom's
// reading voxel for voxel in HU, with its geometry; the same series through one of its files and
// through its DICOMDIR; one MR image in nine transfer syntaxes decoding to identical pixels; the
// tilted, unevenly spaced GE series resampled as its geometry says.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "classify/io/volume_io.h"
#include "support/dicom_test_support.h"

using namespace tfwb;
namespace fs = std::filesystem;

namespace {

fs::path data(const std::string& name) { return test::shared_data_dir() / name; }

bool has_note(const Volume& v, const std::string& part) {
  for (const std::string& note : v.metadata().notes)
    if (note.find(part) != std::string::npos) return true;
  return false;
}

void expect_same_voxels(const Volume& a, const Volume& b) {
  ASSERT_EQ(a.dims(), b.dims());
  ASSERT_EQ(a.type(), b.type());
  for (std::size_t i = 0; i < a.voxel_count(); ++i) ASSERT_EQ(a.value(i), b.value(i)) << "voxel " << i;
}

}  // namespace

TEST(DicomReader, APhilipsCtFolderEqualsPydicomVoxelForVoxelInHounsfieldUnits) {
  TFWB_REQUIRE_SHARED_DATA();
  TFWB_REQUIRE_PYDICOM();
  test::TempDir dir;
  const Volume v = load_volume(data("dicom_ct_philips").string());
  const test::PydicomVolume reference = test::pydicom_volume(data("dicom_ct_philips"), dir.path());
  ASSERT_EQ(v.dims(), (Dims{512, 512, 28}));
  EXPECT_EQ(reference.geometry["dims"], (std::vector<int>{512, 512, 28}));
  EXPECT_EQ(v.type(), ScalarType::I16);  // 12-bit stored values - 1024 fit i16 exactly
  ASSERT_EQ(reference.values.size(), v.voxel_count());
  for (std::size_t i = 0; i < v.voxel_count(); ++i) ASSERT_EQ(v.value(i), reference.values[i]) << "voxel " << i;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(v.spacing_mm()[a], reference.geometry["spacing"][a].get<double>(), 1e-9) << a;
    EXPECT_NEAR(v.origin_mm()[a], reference.geometry["origin"][a].get<double>(), 1e-9) << a;
    for (int b = 0; b < 3; ++b) EXPECT_NEAR(v.metadata().axes[a][b], reference.geometry["axes"][a][b].get<double>(), 1e-12);
  }
  EXPECT_DOUBLE_EQ(v.spacing_mm()[2], 5.0);
  EXPECT_EQ(v.metadata().reader, "DICOM");
  EXPECT_EQ(v.metadata().space, "LPS");
  EXPECT_EQ(v.metadata().units, "HU");
  ASSERT_TRUE(v.metadata().suggested_window);  // WindowCenter 40, WindowWidth 80
  EXPECT_DOUBLE_EQ(v.metadata().suggested_window->lo, 0.0);
  EXPECT_DOUBLE_EQ(v.metadata().suggested_window->hi, 80.0);
  EXPECT_TRUE(has_note(v, "not DICOM: LICENSE"));
  EXPECT_TRUE(has_note(v, "DICOMDIR DIRFILE"));
  EXPECT_FALSE(has_note(v, "resampled")) << "5 mm apart, untilted: read as stored";
}

TEST(DicomReader, OneFileOfASeriesAndTheSeriesDicomdirReadTheWholeSeries) {
  TFWB_REQUIRE_SHARED_DATA();
  const Volume folder = load_volume(data("dicom_ct_philips").string());
  const Volume one_file = load_volume(data("dicom_ct_philips/I150").string());
  const Volume dicomdir = load_volume(data("dicom_ct_philips/DIRFILE").string());
  expect_same_voxels(folder, one_file);
  expect_same_voxels(folder, dicomdir);
  EXPECT_EQ(dicomdir.origin_mm(), folder.origin_mm());
  EXPECT_EQ(dicomdir.spacing_mm(), folder.spacing_mm());
}

TEST(DicomReader, NineTransferSyntaxesDecodeToIdenticalPixels) {
  TFWB_REQUIRE_SHARED_DATA();
  const Volume first = load_volume(data("dicom_transfer_syntaxes/1.dcm").string());
  ASSERT_EQ(first.dims(), (Dims{384, 384, 1}));
  EXPECT_EQ(first.type(), ScalarType::U16);
  EXPECT_GT(first.range().max, 1000.0);  // a real image, not zeros
  for (int i = 2; i <= 9; ++i) {
    SCOPED_TRACE("file " + std::to_string(i));
    expect_same_voxels(first, load_volume(data("dicom_transfer_syntaxes/" + std::to_string(i) + ".dcm").string()));
  }
}

TEST(DicomReader, TheUncompressedTransferSyntaxImageEqualsPydicom) {
  TFWB_REQUIRE_SHARED_DATA();
  TFWB_REQUIRE_PYDICOM();
  test::TempDir dir;
  fs::create_directory(dir / "one");
  fs::copy_file(data("dicom_transfer_syntaxes/1.dcm"), dir / "one" / "1.dcm");
  const Volume v = load_volume((dir / "one").string());
  const test::PydicomVolume reference = test::pydicom_volume(dir / "one", dir.path());
  ASSERT_EQ(reference.values.size(), v.voxel_count());
  for (std::size_t i = 0; i < v.voxel_count(); ++i) ASSERT_EQ(v.value(i), reference.values[i]) << "voxel " << i;
}

TEST(DicomReader, TheTiltedUnevenGeSeriesIsResampledAlongItsNormalAndSaysHow) {
  TFWB_REQUIRE_SHARED_DATA();
  const Volume v = load_volume(data("dicom_ct_ge").string());
  EXPECT_TRUE(has_note(v, "tilted 18.50 degrees")) << (v.metadata().notes.empty() ? "" : v.metadata().notes.back());
  EXPECT_TRUE(has_note(v, "slice gaps are not equal (1.081 mm to 6.999 mm)"));
  EXPECT_TRUE(has_note(v, "37 slices 4.002 mm apart"));
  EXPECT_FALSE(has_note(v, "missing")) << "7 mm gaps after 4 mm ones are a change of spacing, not lost slices";
  EXPECT_EQ(v.dims(), (Dims{512, 512, 37}));
  EXPECT_EQ(v.type(), ScalarType::I16);
  EXPECT_NEAR(v.spacing_mm()[2], 4.002, 1e-3);
  // The grid's axes: the rows, the tilted columns, and their normal (not the stacking direction).
  const auto& axes = v.metadata().axes;
  EXPECT_NEAR(axes[1][1], 0.9483237, 1e-6);
  EXPECT_NEAR(axes[1][2], -0.3173047, 1e-6);
  EXPECT_NEAR(axes[2][1], 0.3173047, 1e-6);
  EXPECT_NEAR(axes[2][2], 0.9483237, 1e-6);
  // Interpolation stays within the values of the slices (pydicom's reading, not resampled), and
  // the padding value (-1500) fills what no slice covers.
  EXPECT_EQ(v.range().min, -1500.0);
  if (!test::pydicom_available()) return;
  test::TempDir dir;
  const test::PydicomVolume slices = test::pydicom_volume(data("dicom_ct_ge"), dir.path());
  EXPECT_EQ(slices.geometry["dims"], (std::vector<int>{512, 512, 28}));
  EXPECT_LE(v.range().max, *std::max_element(slices.values.begin(), slices.values.end()));
  EXPECT_GE(v.range().max, 0.9 * *std::max_element(slices.values.begin(), slices.values.end()));
}
