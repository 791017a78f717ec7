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

// "cd DIR && /usr/bin/python3 tests/support/contour_spectrum_reference.py ARGS": the spectrum
// computed with numpy (and VTK's NIfTI reader) and compared with tfwb's CSV.
tfwb::test::CommandResult reference(const std::string& args) {
  return run_command("/usr/bin/python3 " + (fs::path(TFWB_SOURCE_DIR) / "tests/support/contour_spectrum_reference.py").string() +
                     " " + args + " 2>&1");
}

bool have_numpy(bool vtk) {
  return run_command(std::string("/usr/bin/python3 -c 'import numpy") + (vtk ? ", vtkmodules.vtkIOImage" : "") +
                     "' >/dev/null 2>&1")
             .exit_code == 0;
}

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

TEST(CliSpectrum, EqualsNumpysBinByBinOnAnisotropicVoxels) {
  if (!have_numpy(false)) GTEST_SKIP() << "/usr/bin/python3 cannot import numpy";
  // A smooth field with a ripple in voxels of 0.5 x 1.25 x 2 mm, f32; the window cuts both ends.
  tfwb::test::TempDir dir;
  const auto raw = dir / "field.raw";
  std::vector<float> voxels;
  for (int z = 0; z < 13; ++z)
    for (int y = 0; y < 19; ++y)
      for (int x = 0; x < 29; ++x)
        voxels.push_back(static_cast<float>(std::sin(0.3 * x) * std::cos(0.2 * y) + 0.05 * z * z + 0.01 * ((x * 7 + y * 3) % 5)));
  {
    std::ofstream out(raw, std::ios::binary);
    out.write(reinterpret_cast<const char*>(voxels.data()), static_cast<std::streamsize>(voxels.size() * sizeof(float)));
  }
  const auto csv = dir / "s.csv";
  const auto r = run_command(tfwb_exe() + " histogram " + raw.string() +
                             " --dims 29,19,13 --type f32 --spacing 0.5,1.25,2 --bins 37 --window -0.5,6 -o " +
                             (dir / "h.png").string() + " --spectrum " + csv.string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto check = reference(csv.string() + " 37 -0.5 6 raw " + raw.string() + " 29 19 13 f32 0.5 1.25 2");
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("count 0 enclosed 0"), std::string::npos) << check.output;
}

TEST(CliSpectrum, EngineCtEqualsNumpyAndVtksReader) {
  TFWB_REQUIRE_SHARED_DATA();
  const auto engine = tfwb::test::shared_data_dir() / "engine" / "engine.nii.gz";
  if (!fs::exists(engine)) GTEST_SKIP() << engine << " not found";
  if (!have_numpy(true)) GTEST_SKIP() << "/usr/bin/python3 cannot import numpy and vtkmodules";
  tfwb::test::TempDir dir;
  const auto csv = dir / "engine.csv";
  const auto r = run_command(tfwb_exe() + " histogram " + engine.string() + " -o " + (dir / "e.png").string() +
                             " --spectrum " + csv.string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // docs/guidance.md's table: the largest isosurface is the air's bin, 81 % of the voxels.
  EXPECT_NE(r.output.find("the largest isosurface lies at v = 0.498047 (bin 0)"), std::string::npos) << r.output;
  const auto check = reference(csv.string() + " 256 0 255 nifti " + engine.string());
  EXPECT_EQ(check.exit_code, 0) << check.output;
  EXPECT_NE(check.output.find("occupied 256"), std::string::npos) << check.output;
}
