// DICOM on the command line: `tfwb info` on a folder of several series lists them (number, UID,
// modality, description, size, slice count) and every other command asks for --series; --series
// by number and by UID; what info says about one series (reader, orientation, units, window,
// skipped files).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_support.h"

using namespace tfwb;
namespace fs = std::filesystem;

namespace {

test::CommandResult run_tfwb(const std::string& args) { return test::run_command(test::tfwb_exe() + " " + args + " 2>&1"); }

std::string q(const fs::path& p) { return "'" + p.string() + "'"; }

// A folder holding both CT series (links to the files of ../shared/data).
fs::path two_series(const test::TempDir& dir) {
  const fs::path folder = dir / "study";
  fs::create_directories(folder);
  for (const char* series : {"dicom_ct_philips", "dicom_ct_ge"})
    for (const auto& entry : fs::directory_iterator(test::shared_data_dir() / series))
      fs::create_symlink(entry.path(), folder / (std::string(series) + "_" + entry.path().filename().string()));
  return folder;
}

}  // namespace

TEST(CliDicom, InfoOnAFolderOfTwoSeriesListsThemAndOtherCommandsAskForOne) {
  TFWB_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const fs::path study = two_series(dir);
  const auto info = run_tfwb("info " + q(study));
  EXPECT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("series       2; open one with --series N or --series UID"), std::string::npos) << info.output;
  EXPECT_NE(info.output.find("1. 1.2.826.0.1.3680043.9.4245.3115138630835728997848661150714813892 (number 2): CT, 512 x 512, 28 slices"),
            std::string::npos) << info.output;
  EXPECT_NE(info.output.find("2. 1.3.46.670589.33.1.6002432791750815306.26862469513794233732 (number 201): CT 'STD BRAIN 5MM', 512 x 512, 28 slices"),
            std::string::npos) << info.output;

  const auto render = run_tfwb("render " + q(study) + " -o " + q(dir / "r.png") + " --size 32x32");
  EXPECT_NE(render.exit_code, 0);
  EXPECT_NE(render.output.find("holds 2 series; choose one with --series N or --series UID"), std::string::npos) << render.output;
  EXPECT_FALSE(fs::exists(dir / "r.png"));

  const auto by_number = run_tfwb("info " + q(study) + " --series 2");
  EXPECT_EQ(by_number.exit_code, 0) << by_number.output;
  EXPECT_NE(by_number.output.find("spacing      0.451172 x 0.451172 x 5 mm"), std::string::npos) << by_number.output;
  const auto by_uid = run_tfwb("info " + q(study) + " --series 1.2.826.0.1.3680043.9.4245.3115138630835728997848661150714813892");
  EXPECT_EQ(by_uid.exit_code, 0) << by_uid.output;
  EXPECT_NE(by_uid.output.find("dims         512 x 512 x 37"), std::string::npos) << by_uid.output;
  const auto wrong = run_tfwb("info " + q(study) + " --series 3");
  EXPECT_NE(wrong.exit_code, 0);
  EXPECT_NE(wrong.output.find("--series: no series '3' here: give a number from 1 to 2"), std::string::npos) << wrong.output;
}

TEST(CliDicom, InfoSaysTheReaderOrientationUnitsWindowAndWhatWasSkipped) {
  TFWB_REQUIRE_SHARED_DATA();
  const auto info = run_tfwb("info " + q(test::shared_data_dir() / "dicom_ct_philips"));
  ASSERT_EQ(info.exit_code, 0) << info.output;
  for (const char* line : {"reader       DICOM", "space        LPS (patient coordinates, mm)",
                           "orientation  LPS: index axes x (1, 0, 0), y (0, 1, 0), z (0, 0, 1)", "units        HU",
                           "window       0 .. 80  (the file's own; centre 40, width 80)",
                           "note         skipped 1 file(s) that are not DICOM: LICENSE", "type         i16",
                           "value range  -1024 .. 782"})
    EXPECT_NE(info.output.find(line), std::string::npos) << line << "\n" << info.output;
  const auto render = run_tfwb("render " + q(test::shared_data_dir() / "dicom_ct_philips") + " --size 32x32 -o /dev/null");
  EXPECT_NE(render.output.find("tfwb: note: skipped 1 file(s) that are not DICOM: LICENSE"), std::string::npos)
      << render.output;
}
