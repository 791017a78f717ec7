// The DICOM reader on variants of a real series made with pydicom (tests/support/dicom_fixtures.py):
// a raw dataset without preamble, MONOCHROME1, rescale slopes that are not integers or differ per
// slice, a missing slice, shuffled file names and instance numbers; and the errors: repeated
// slices, two image sizes in a series, a corrupt pixel stream, an empty folder, a folder of no
// DICOM.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "classify/io/volume_io.h"
#include "support/dicom_test_support.h"
#include "support/expect_error.h"

using namespace tfwb;
namespace fs = std::filesystem;

namespace {

fs::path philips() { return test::shared_data_dir() / "dicom_ct_philips"; }

class DicomVariants : public ::testing::Test {
 protected:
  void SetUp() override {
    if (test::shared_data_dir().empty()) GTEST_SKIP() << "../shared/data not found";
    if (!test::pydicom_available()) GTEST_SKIP() << "/usr/bin/python3 with pydicom is needed";
  }
  fs::path variant(const std::string& kind, const fs::path& source = philips()) {
    return test::make_dicom_variant(kind, source, dir / kind);
  }
  test::TempDir dir;
};

bool has_note(const Volume& v, const std::string& part) {
  for (const std::string& note : v.metadata().notes)
    if (note.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_F(DicomVariants, ARawDatasetWithoutPreambleIsReadLikeTheFileItCameFrom) {
  const Volume original = load_volume((philips() / "I10").string());
  const fs::path folder = variant("preambleless");
  const Volume v = load_volume((folder / "IM0001").string());
  ASSERT_EQ(v.dims(), (Dims{512, 512, 1}));
  // I10 is the first slice of the series.
  for (std::size_t i = 0; i < v.voxel_count(); ++i) ASSERT_EQ(v.value(i), original.value(i)) << i;
  EXPECT_EQ(v.origin_mm(), original.origin_mm());
}

TEST_F(DicomVariants, MonochromeOneIsInvertedSoThatHigherIsBrighter) {
  const Volume original = load_volume(philips().string());
  const Volume v = load_volume(variant("monochrome1").string());
  ASSERT_EQ(v.dims(), original.dims());
  // Stored values s become 4095 - s (12 bits); data = stored - 1024, so the two sum to 2047.
  for (std::size_t i = 0; i < v.voxel_count(); ++i) ASSERT_EQ(v.value(i) + original.value(i), 2047.0) << i;
  EXPECT_TRUE(has_note(v, "MONOCHROME1"));
  ASSERT_TRUE(v.metadata().suggested_window);  // the window moves with the values: centre 40 -> 2007
  EXPECT_DOUBLE_EQ(v.metadata().suggested_window->lo + v.metadata().suggested_window->hi, 2.0 * 2007.0);
}

TEST_F(DicomVariants, RescaleSlopesGiveExactDataValuesWhetherSharedOrPerSlice) {
  for (const char* kind : {"slope-half", "slope-per-slice"}) {
    SCOPED_TRACE(kind);
    const fs::path folder = variant(kind);
    const Volume v = load_volume(folder.string());
    const test::PydicomVolume reference = test::pydicom_volume(folder, dir.path());
    ASSERT_EQ(reference.values.size(), v.voxel_count());
    for (std::size_t i = 0; i < v.voxel_count(); ++i) ASSERT_EQ(v.value(i), reference.values[i]) << i;
  }
  EXPECT_EQ(load_volume((dir / "slope-half").string()).type(), ScalarType::U16);  // stored type, mapped
  EXPECT_EQ(load_volume((dir / "slope-per-slice").string()).type(), ScalarType::F32);
}

TEST_F(DicomVariants, SlicesAreOrderedByPositionWhateverTheirNamesAndInstanceNumbers) {
  const Volume original = load_volume(philips().string());
  const Volume v = load_volume(variant("shuffled-numbers").string());
  ASSERT_EQ(v.dims(), original.dims());
  for (std::size_t i = 0; i < v.voxel_count(); ++i) ASSERT_EQ(v.value(i), original.value(i)) << i;
}

TEST_F(DicomVariants, AMissingSliceIsWarnedAboutWithItsPositionAndInterpolated) {
  const Volume original = load_volume(philips().string());
  const Volume v = load_volume(variant("missing-slice").string());
  EXPECT_TRUE(has_note(v, "a gap of 10 mm between")) << (v.metadata().notes.empty() ? "" : v.metadata().notes[0]);
  EXPECT_TRUE(has_note(v, "slices seem to be missing"));
  ASSERT_EQ(v.dims(), original.dims());  // 5 mm apart again, the gap filled
  const std::size_t plane = 512 * 512, middle = 14;
  for (std::size_t i = 0; i < plane; i += 97) {
    const double expected = 0.5 * (original.value(i + (middle - 1) * plane) + original.value(i + (middle + 1) * plane));
    ASSERT_NEAR(v.value(i + middle * plane), expected, 0.5) << i;  // rounded to the nearest HU
    ASSERT_EQ(v.value(i + (middle + 1) * plane), original.value(i + (middle + 1) * plane)) << i;
  }
}

TEST_F(DicomVariants, BrokenSeriesAreRefusedNamingTheFile) {
  const fs::path duplicate = variant("duplicate");
  test::expect_error([&] { load_volume(duplicate.string()); }, duplicate.string(), {}, "I10 and I10_copy lie at the same position");
  const fs::path two_sizes = variant("two-sizes");
  test::expect_error([&] { load_volume(two_sizes.string()); }, (two_sizes / "small.dcm").string(),
                     test::position_is("Rows"), "the image is 384 x 384 but I10 of the same series is 512 x 512");
  const fs::path two_types = variant("two-types");
  test::expect_error([&] { load_volume(two_types.string()); }, (two_types / "I120").string(), test::position_is("BitsStored"),
                     "the pixel type differs from I10's in the same series");
  const fs::path corrupt = variant("corrupt-stream", test::shared_data_dir() / "dicom_transfer_syntaxes" / "7.dcm");
  test::expect_error([&] { load_volume(corrupt.string()); }, (corrupt / "broken.dcm").string(), {}, "cannot decode");
}

TEST_F(DicomVariants, EmptyFoldersAndFoldersOfNoDicomAreRefused) {
  fs::create_directory(dir / "empty");
  test::expect_error([&] { load_volume((dir / "empty").string()); }, (dir / "empty").string(), {}, "the folder is empty");
  fs::create_directory(dir / "text");
  test::write_text(dir / "text" / "README", "not an image\n");
  test::write_text(dir / "text" / "notes.txt", "nor this\n");
  test::expect_error([&] { load_volume((dir / "text").string()); }, (dir / "text").string(), {},
                     "the folder holds no DICOM image (README, notes.txt)");
  test::expect_error([&] { load_volume((dir / "text" / "README.dcm").string()); }, (dir / "text" / "README.dcm").string(), {},
                     "no such file");
}

TEST(DicomHeaders, AnUncompressedFileTooSmallForItsDeclaredPixelsIsRefusedBeforeAllocating) {
  // An 8x8 CT (fuzz/corpus/dicom/explicit_le.dcm) whose Rows say 60000: 60000 x 8 pixels of 16
  // bits need 960,000 bytes, the file has 854.
  std::string bytes = test::read_text(std::string(TFWB_SOURCE_DIR) + "/fuzz/corpus/dicom/explicit_le.dcm");
  const std::string rows_tag("\x28\x00\x10\x00US\x02\x00", 8);
  const auto at = bytes.find(rows_tag);
  ASSERT_NE(at, std::string::npos);
  bytes[at + 8] = char(60000 & 0xff), bytes[at + 9] = char(60000 >> 8);
  test::TempDir dir;
  test::write_text(dir / "big.dcm", bytes);
  test::expect_error([&] { load_volume((dir / "big.dcm").string()); }, (dir / "big.dcm").string(),
                     test::position_is("PixelData"), "the file is 854 bytes, too small for its 8 x 60000 pixels of 16 bits");
}

TEST(DicomHeaders, AFileGdcmStopsOnIsAnErrorNamingIt) {
  // Found by fuzz_dicom: an element of group 0002 with a VR DICOM does not define makes GDCM abort
  // (an assertion in gdcmFileMetaInformation.cxx) or reach for more memory than its header can
  // need. GDCM reads in a contained child, so tfwb lives on and names the file, given alone or in
  // its folder.
  const std::string file = std::string(TFWB_SOURCE_DIR) + "/fuzz/corpus/dicom/gdcm_meta_assert.dcm";
  test::TempDir dir;
  test::write_text(dir / "x.dcm", test::read_text(file));
  test::expect_error([&] { load_volume((dir / "x.dcm").string()); }, (dir / "x.dcm").string(), {},
                     "GDCM stopped while reading its header (");
  test::expect_error([&] { load_volume(dir.path().string()); }, (dir / "x.dcm").string(), {}, "): the file is damaged");
}

TEST(DicomHeaders, AnElementLongerThanItsFileIsRefusedWithinAFewTimesTheFileSize) {
  // Found by fuzz_dicom: a 780-byte file whose element declares about 2 GB made GDCM allocate and
  // clear all of it before finding the file short (11 s under ASan). The contained read may use
  // 32 MiB plus a few times the file's size.
  const std::string file = std::string(TFWB_SOURCE_DIR) + "/fuzz/corpus/dicom/gdcm_huge_element.dcm";
  test::TempDir dir;
  test::write_text(dir / "h.dcm", test::read_text(file));
#ifdef __SANITIZE_ADDRESS__
  // Under AddressSanitizer the failed allocation ends the child with ASan's out-of-memory report
  // (its operator new does not throw): the same refusal, ended by a signal.
  test::expect_error([&] { load_volume((dir / "h.dcm").string()); }, (dir / "h.dcm").string(), {},
                     "GDCM stopped while reading its header (");
#else
  test::expect_error([&] { load_volume((dir / "h.dcm").string()); }, (dir / "h.dcm").string(), {},
                     "GDCM stopped while reading its header (more memory than the 32 MiB allowed): the file is damaged");
#endif
}
