// tfwb histogram --2d --y-volume FILE: the joint histogram of two volumes on one grid, its CSV
// against a count made here, and a y volume on another grid refused naming the file.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "classify/io/nrrd_writer.h"
#include "classify/volume.h"
#include "support/test_support.h"

using tfwb::test::read_text;
using tfwb::test::run_command;
using tfwb::test::tfwb_exe;

namespace {

tfwb::Volume u8_volume(tfwb::Dims dims, std::size_t multiplier, std::size_t modulus) {
  tfwb::Volume v(dims, tfwb::ScalarType::U8);
  auto voxels = v.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<std::uint8_t>((i * multiplier) % modulus);
  return v;
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    rows.emplace_back();
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, ',')) rows.back().push_back(cell);
  }
  return rows;
}

}  // namespace

TEST(CliJointHistogram, CsvCountsEveryPairOfTheTwoVolumes) {
  tfwb::test::TempDir dir;
  // Values 0..9 and y 0..3 (whole numbers): with 10 value bins and 4 y bins each value and each y
  // has its own bin, so the count of (value a, y b) is the CSV's cell.
  const tfwb::Volume v = u8_volume({8, 6, 5}, 7, 10), y = u8_volume({8, 6, 5}, 3, 4);
  tfwb::write_nrrd(v, (dir / "t1.nrrd").string());
  tfwb::write_nrrd(y, (dir / "flair.nrrd").string());
  const auto png = dir / "joint.png", csv = dir / "joint.csv";
  const auto r = run_command(tfwb_exe() + " histogram " + (dir / "t1.nrrd").string() + " --2d --y-volume " +
                             (dir / "flair.nrrd").string() + " --bins 10 --gradient-bins 4 -o " + png.string() +
                             " --csv " + csv.string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("y bins of flair.nrrd over [0, 3]"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(png));
  std::vector<double> expected(40, 0.0);
  for (std::size_t i = 0; i < v.voxel_count(); ++i)
    expected[static_cast<std::size_t>(y.value(i)) * 10 + static_cast<std::size_t>(v.value(i))] += 1.0;
  const auto rows = csv_rows(read_text(csv));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][0], "y_lo");
  EXPECT_EQ(rows[0][1], "y_hi");
  for (std::size_t b = 0; b < 4; ++b) {
    ASSERT_EQ(rows[b + 1].size(), 12u);
    EXPECT_DOUBLE_EQ(std::stod(rows[b + 1][0]), 0.75 * static_cast<double>(b));
    for (std::size_t a = 0; a < 10; ++a)
      EXPECT_EQ(std::stod(rows[b + 1][a + 2]), expected[b * 10 + a]) << "value " << a << ", y " << b;
  }
}

TEST(CliJointHistogram, YVolumeOnAnotherGridIsRefusedNamingItAndWritesNothing) {
  tfwb::test::TempDir dir;
  tfwb::write_nrrd(u8_volume({8, 6, 5}, 7, 10), (dir / "t1.nrrd").string());
  tfwb::write_nrrd(u8_volume({8, 6, 4}, 3, 4), (dir / "flair.nrrd").string());
  const auto png = dir / "joint.png";
  const std::string y = (dir / "flair.nrrd").string();
  const auto r = run_command(tfwb_exe() + " histogram " + (dir / "t1.nrrd").string() + " --2d --y-volume " + y +
                             " -o " + png.string() + " 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(y), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("8 x 6 x 4"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("8 x 6 x 5"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(png));
  const auto no_2d = run_command(tfwb_exe() + " histogram " + (dir / "t1.nrrd").string() + " --y-volume " + y +
                                 " -o " + png.string() + " 2>&1");
  EXPECT_NE(no_2d.exit_code, 0);
  EXPECT_NE(no_2d.output.find("--2d"), std::string::npos) << no_2d.output;
  const std::string missing = (dir / "missing.nrrd").string();
  const auto absent = run_command(tfwb_exe() + " histogram " + (dir / "t1.nrrd").string() + " --2d --y-volume " +
                                  missing + " -o " + png.string() + " 2>&1");
  EXPECT_NE(absent.exit_code, 0);
  EXPECT_NE(absent.output.find(missing), std::string::npos) << absent.output;
  EXPECT_FALSE(std::filesystem::exists(png));
}
