// `tfwb info` and `tfwb histogram`, run as the real executable.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.h"

using tfwb::test::run_command;
using tfwb::test::tfwb_exe;

namespace {

using tfwb::test::read_text;

// Sum of every count in a 1D CSV (last column) or a 2D CSV (columns after g_lo, g_hi).
double csv_count_sum(const std::string& text, bool two_d) {
  std::stringstream in(text);
  std::string line;
  std::getline(in, line);  // header
  double sum = 0.0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) cells.push_back(cell);
    if (two_d) {
      for (std::size_t c = 2; c < cells.size(); ++c) sum += std::stod(cells[c]);
    } else {
      sum += std::stod(cells.back());
    }
  }
  return sum;
}

template <class T>
void write_raw(const std::filesystem::path& path, const std::vector<T>& voxels) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(voxels.data()), static_cast<std::streamsize>(voxels.size() * sizeof(T)));
}

}  // namespace

TEST(CliInfo, RawFileShowsItsLayoutAndNonFiniteVoxels) {
  tfwb::test::TempDir dir;
  const auto raw = dir / "field.raw";
  std::vector<float> voxels(5 * 4 * 3, 1.5f);
  voxels[7] = std::numeric_limits<float>::quiet_NaN();
  voxels[8] = -2.0f;
  write_raw(raw, voxels);
  const auto r = run_command(tfwb_exe() + " info " + raw.string() + " --dims 5,4,3 --type f32 --spacing 0.5,1,2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("dims         5 x 4 x 3  (60 voxels)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("type         f32"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("spacing      0.5 x 1 x 2 mm"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("value range  -2 .. 1.5"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("non-finite   1 voxel (NaN or Inf"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("memory       240 B  (4 bytes per voxel)"), std::string::npos) << r.output;
}

TEST(CliHistogram, RawFileHandCheckedCsv) {
  // 0 0 1 2 2 2 3 4 4 5 over the default window [0, 5] in 5 bins of 1: the closed last bin gets 4, 4, 5.
  tfwb::test::TempDir dir;
  const auto raw = dir / "ramp.raw", csv = dir / "ramp.csv";
  write_raw(raw, std::vector<std::uint8_t>{0, 0, 1, 2, 2, 2, 3, 4, 4, 5});
  const auto r = run_command(tfwb_exe() + " histogram " + raw.string() + " --dims 10,1,1 --type u8 --bins 5 -o " +
                             (dir / "ramp.png").string() + " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(csv), "bin,value_lo,value_hi,count\n0,0,1,2\n1,1,2,1\n2,2,3,3\n3,3,4,1\n4,4,5,3\n");
}

TEST(CliHistogram, EngineCt) {
  TFWB_REQUIRE_SHARED_DATA();
  const auto engine = tfwb::test::shared_data_dir() / "engine" / "engine.nii.gz";
  if (!std::filesystem::exists(engine)) GTEST_SKIP() << engine << " not found";
  tfwb::test::TempDir dir;
  const auto png = dir / "engine.png", csv = dir / "engine.csv";
  const auto r = run_command(tfwb_exe() + " histogram " + engine.string() + " --2d -o " + png.string() + " --csv " +
                             csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(image.cols, 256);
  EXPECT_EQ(image.rows, 256);
  EXPECT_EQ(csv_count_sum(read_text(csv), true), 256.0 * 256.0 * 128.0);
}

TEST(CliInfo, PrintsDimsTypeSpacingAndGradientMax) {
  const auto r = run_command(tfwb_exe() + " info synthetic:phantom:24");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("24 x 24 x 24"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("13824 voxels"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("i16"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("spacing      1 x 1 x 1 mm"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("value range  -1000 .."), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("g_max"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("non-finite"), std::string::npos) << r.output;  // only shown when there are some
}

TEST(CliInfo, MissingFileFailsAndNamesIt) {
  tfwb::test::TempDir dir;
  const std::string missing = (dir / "no-such-volume.nrrd").string();
  const auto r = run_command(tfwb_exe() + " info " + missing);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
}

TEST(CliInfo, HelpWorksAndBadArgumentsFail) {
  EXPECT_EQ(run_command(tfwb_exe() + " info --help").exit_code, 0);
  EXPECT_EQ(run_command(tfwb_exe() + " histogram --help").exit_code, 0);
  EXPECT_NE(run_command(tfwb_exe() + " info").exit_code, 0);  // VOLUME is required
  EXPECT_NE(run_command(tfwb_exe() + " info synthetic:no-such-thing").exit_code, 0);
}

TEST(CliHistogram, OneDimensionalPngAndCsvCountEveryVoxel) {
  tfwb::test::TempDir dir;
  const auto png = dir / "h1.png", csv = dir / "h1.csv";
  const auto r = run_command(tfwb_exe() + " histogram synthetic:sphere:20 --bins 64 -o " + png.string() + " --csv " +
                             csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 64 * 8);  // 512 / 64 pixels per bar
  EXPECT_EQ(image.rows, 256);
  const std::string text = read_text(csv);
  EXPECT_EQ(text.substr(0, text.find('\n')), "bin,value_lo,value_hi,count");
  EXPECT_EQ(csv_count_sum(text, false), 20.0 * 20.0 * 20.0);
}

TEST(CliHistogram, LogOnlyViewHasNoBlackBars) {
  tfwb::test::TempDir dir;
  const auto png = dir / "log.png";
  ASSERT_EQ(run_command(tfwb_exe() + " histogram synthetic:sphere:16 --log -o " + png.string()).exit_code, 0);
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(image.empty());
  double lo = 0, hi = 0;
  cv::minMaxLoc(image, &lo, &hi);
  EXPECT_GT(lo, 0.0);  // only grey and white
  EXPECT_EQ(hi, 255.0);
}

TEST(CliHistogram, TwoDimensionalPngAndCsvCountEveryVoxel) {
  tfwb::test::TempDir dir;
  const auto png = dir / "h2.png", csv = dir / "h2.csv";
  const auto r = run_command(tfwb_exe() + " histogram synthetic:phantom:24 --2d --bins 128 --gradient-bins 64 -o " +
                             png.string() + " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 128 * 2);
  EXPECT_EQ(image.rows, 64 * 4);
  const std::string text = read_text(csv);
  EXPECT_EQ(text.substr(0, 10), "g_lo,g_hi,");
  EXPECT_EQ(csv_count_sum(text, true), 24.0 * 24.0 * 24.0);
}

TEST(CliHistogram, WindowExcludesAndReports) {
  tfwb::test::TempDir dir;
  const auto csv = dir / "w.csv";
  const auto r = run_command(tfwb_exe() + " histogram synthetic:phantom:16 --window=0,500 -o " +
                             (dir / "w.png").string() + " --csv " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("below"), std::string::npos) << r.output;
  const double binned = csv_count_sum(read_text(csv), false);
  EXPECT_GT(binned, 0.0);
  EXPECT_LT(binned, 16.0 * 16.0 * 16.0);  // air and bone lie outside [0, 500]
}

TEST(CliHistogram, BadArgumentsFailWithAMessageAndWriteNothing) {
  tfwb::test::TempDir dir;
  const auto png = dir / "x.png";
  const std::string base = tfwb_exe() + " histogram synthetic:sphere:8 -o " + png.string();
  for (const std::string extra : {" --bins 0", " --bins abc", " --2d --bins 2000", " --gradient-bins 16",
                                  " --window 5,1", " --2d --gradient-percentile 101", " --no-such-option"}) {
    const auto r = run_command(base + extra);
    EXPECT_NE(r.exit_code, 0) << extra;
    EXPECT_FALSE(r.output.empty()) << extra;
  }
  EXPECT_NE(run_command(tfwb_exe() + " histogram synthetic:sphere:8").exit_code, 0);  // -o is required
  EXPECT_FALSE(std::filesystem::exists(png));
  const std::string missing = (dir / "missing.raw").string();
  const auto r = run_command(tfwb_exe() + " histogram " + missing + " --dims 4,4,4 --type u8 -o " + png.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(missing), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(png));
}

TEST(CliHistogram, UnwritableOutputFailsAndKeepsNoPartialFile) {
  tfwb::test::TempDir dir;
  const auto png = dir / "no-folder" / "h.png";
  const auto r = run_command(tfwb_exe() + " histogram synthetic:sphere:8 -o " + png.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(png.string()), std::string::npos) << r.output;
}
