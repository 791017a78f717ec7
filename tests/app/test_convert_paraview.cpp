// ParaView reads what `tfwb convert` writes: a tilted, unevenly spaced DICOM series converted to
// .vti, .nrrd and .nii is opened by pvpython (tests/support/paraview_read.py) with the same
// extent, value range, voxel sum and spacing as tfwb's volume. Skips where ParaView is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "classify/io/volume_io.h"
#include "support/test_support.h"

using namespace tfwb;
namespace fs = std::filesystem;

TEST(ConvertParaView, ParaViewReadsTheVtiNrrdAndNiftiThatConvertWrites) {
  TFWB_REQUIRE_SHARED_DATA();
  if (test::run_command("command -v pvpython >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "pvpython (Debian paraview, python3-paraview) is needed";
  test::TempDir dir;
  const fs::path series = test::shared_data_dir() / "dicom_ct_ge";
  const Volume v = load_volume(series.string());
  double sum = 0.0;
  for (std::size_t i = 0; i < v.voxel_count(); ++i) sum += v.value(i);

  std::string files;
  for (const char* name : {"ct.vti", "ct.nrrd", "ct.nii"}) {
    const auto r = test::run_command(test::tfwb_exe() + " convert '" + series.string() + "' '" + (dir / name).string() + "' 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    files += " '" + (dir / name).string() + "'";
  }
  const auto read = test::run_command("pvpython '" + std::string(TFWB_SOURCE_DIR) + "/tests/support/paraview_read.py'" + files +
                                      " 2>/dev/null");
  ASSERT_EQ(read.exit_code, 0) << read.output;
  std::stringstream lines(read.output);
  std::string line;
  int seen = 0;
  while (std::getline(lines, line)) {
    if (line.empty() || line[0] != '{') continue;
    const nlohmann::json j = nlohmann::json::parse(line);
    SCOPED_TRACE(j.dump());
    ++seen;
    EXPECT_EQ(j["extent"], (std::vector<int>{0, 511, 0, 511, 0, 36}));
    EXPECT_EQ(j["range"][0].get<double>(), v.range().min);
    EXPECT_EQ(j["range"][1].get<double>(), v.range().max);
    EXPECT_EQ(j["sum"].get<double>(), sum);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(j["spacing"][a].get<double>(), v.spacing_mm()[a], 1e-6 * v.spacing_mm()[a]);
  }
  EXPECT_EQ(seen, 3) << read.output;
}
