// `tfwb histogram --spectrum`: the contour spectrum's CSV beside the histogram's PNG (and CSV),
// run as the real executable; its outputs are written all together or none.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace fs = std::filesystem;
using tfwb::test::read_text;
using tfwb::test::run_command;
using tfwb::test::tfwb_exe;

namespace {

const char* kHeader = "bin_lo,bin_hi,value_centre,count,area_mm2,enclosed_volume_mm3,mean_gradient";

// The CSV's rows after the header, each cell parsed whole by strtod (nan included).
std::vector<std::vector<double>> parse_rows(const std::string& text, std::string& header) {
  std::stringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      char* end = nullptr;
      row.push_back(std::strtod(cell.c_str(), &end));
      EXPECT_TRUE(!cell.empty() && *end == '\0') << "not a number: '" << cell << "' in " << line;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

TEST(CliSpectrum, RawFileHandCheckedCsv) {
  // 0 0 0 0 8 8 8 8 along x in voxels of 2 mm: |grad f| 0 0 0 2 2 0 0 0 per mm, the step's
  // isosurfaces cross 1 mm^2 (see test_contour_spectrum).
  tfwb::test::TempDir dir;
  const auto raw = dir / "step.raw";
  {
    std::ofstream out(raw, std::ios::binary);
    const unsigned char voxels[8] = {0, 0, 0, 0, 8, 8, 8, 8};
    out.write(reinterpret_cast<const char*>(voxels), 8);
  }
  const auto r = run_command(tfwb_exe() + " histogram " + raw.string() +
                             " --dims 8,1,1 --type u8 --spacing 2,1,1 --bins 4 -o " + (dir / "h.png").string() +
                             " --spectrum " + (dir / "s.csv").string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_text(dir / "s.csv"), std::string(kHeader) +
                                          "\n0,2,1,4,2,16,0.5\n2,4,3,0,0,8,nan\n4,6,5,0,0,8,nan\n6,8,7,4,2,8,0.5\n");
  EXPECT_NE(r.output.find("wrote " + (dir / "s.csv").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("contour spectrum: the largest isosurface lies at v = 1 (bin 0), 2 mm^2"), std::string::npos)
      << r.output;
}

TEST(CliSpectrum, OneRowPerBinOverTheHistogramsBinsAndTheSameWithTwoD) {
  tfwb::test::TempDir dir;
  for (const std::string extra : {"", " --2d"}) {
    const auto png = dir / "h.png", csv = dir / "h.csv", spectrum = dir / "s.csv";
    const auto r = run_command(tfwb_exe() + " histogram synthetic:sphere:24 --bins 40 --window -0.5,1" + extra + " -o " +
                               png.string() + " --csv " + csv.string() + " --spectrum " + spectrum.string() + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << extra << "\n" << r.output;
    ASSERT_TRUE(fs::exists(png) && fs::exists(csv));
    std::string header;
    const auto rows = parse_rows(read_text(spectrum), header);
    EXPECT_EQ(header, kHeader);
    ASSERT_EQ(rows.size(), 40u) << extra;
    double counted = 0.0;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      ASSERT_EQ(rows[i].size(), 7u);
      EXPECT_NEAR(rows[i][0], -0.5 + 1.5 * static_cast<double>(i) / 40, 1e-12);
      EXPECT_NEAR(rows[i][1], -0.5 + 1.5 * static_cast<double>(i + 1) / 40, 1e-12);
      EXPECT_DOUBLE_EQ(rows[i][2], 0.5 * (rows[i][0] + rows[i][1]));
      counted += rows[i][3];
      if (i > 0) {
        EXPECT_LE(rows[i][5], rows[i - 1][5]);  // the enclosed volume shrinks as v rises
      }
      // synthetic:sphere has |grad f| = 2 / 24 per voxel of 1 mm wherever the field is smooth.
      if (rows[i][3] > 50) {
        EXPECT_NEAR(rows[i][6], 2.0 / 24, 0.01) << "bin " << i;
      }
      if (rows[i][3] == 0) {
        EXPECT_TRUE(std::isnan(rows[i][6]));
      }
    }
    EXPECT_GT(counted, 0.9 * 24 * 24 * 24);
    EXPECT_LE(counted, 24.0 * 24 * 24);
    // The window starts inside the data: the voxels below it are outside f >= -0.5.
    EXPECT_EQ(rows[0][5], counted);
    if (extra.empty()) {  // the 1D histogram's CSV has the same bins and counts
      std::stringstream h(read_text(csv));
      std::string line;
      std::getline(h, line);
      for (std::size_t i = 0; std::getline(h, line); ++i)
        EXPECT_EQ(std::stod(line.substr(line.rfind(',') + 1)), rows[i][3]) << "bin " << i;
    }
    fs::remove(png), fs::remove(csv), fs::remove(spectrum);
  }
}

TEST(CliSpectrum, AnUnwritableSpectrumPathFailsNamingItAndWritesNothingElse) {
  tfwb::test::TempDir dir;
  const auto png = dir / "h.png", csv = dir / "h.csv";
  const auto missing = dir / "no-such-folder" / "s.csv";
  const auto r = run_command(tfwb_exe() + " histogram synthetic:sphere:16 -o " + png.string() + " --csv " +
                             csv.string() + " --spectrum " + missing.string() + " 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(missing.string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--spectrum"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing was written"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(png));
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(fs::exists(missing));

  // A folder, or the file --csv names, is refused the same way.
  const auto folder = run_command(tfwb_exe() + " histogram synthetic:sphere:16 -o " + png.string() + " --spectrum " +
                                  dir.path().string() + " 2>&1");
  EXPECT_NE(folder.exit_code, 0);
  EXPECT_NE(folder.output.find("is a folder; --spectrum needs a file name"), std::string::npos) << folder.output;
  const auto same = run_command(tfwb_exe() + " histogram synthetic:sphere:16 -o " + png.string() + " --csv " +
                                csv.string() + " --spectrum " + csv.string() + " 2>&1");
  EXPECT_NE(same.exit_code, 0);
  EXPECT_NE(same.output.find("--spectrum and --csv name the same file"), std::string::npos) << same.output;
  EXPECT_TRUE(fs::is_empty(dir.path()));
}
