// `tfwb info` on a .vti file with two point-data arrays, run as the real executable: the
// default array (PointData's Scalars), another one by --array, and an unknown name refused with
// the names the file has.
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.h"
#include "support/vti_files.h"

using namespace tfwb::test;

namespace {

class VtiCli : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string arrays = data_array("UInt16", "density", "ascii", "1 2 3 4") +
                               data_array("Float32", "pressure", "ascii", "0.5 1.5 -2 8");
    write_text(path, vti_xml("", point_data(arrays, "density")) + "</VTKFile>\n");
  }
  CommandResult info(const std::string& args) { return run_command(tfwb_exe() + " info " + path + " " + args); }
  TempDir dir;
  std::string path = (dir / "two.vti").string();
};

TEST_F(VtiCli, InfoReadsTheScalarsArrayOrTheOneNamedByArray) {
  const CommandResult scalars = info("");
  ASSERT_EQ(scalars.exit_code, 0) << scalars.output;
  EXPECT_NE(scalars.output.find("u16"), std::string::npos) << scalars.output;
  EXPECT_NE(scalars.output.find("1 .. 4"), std::string::npos) << scalars.output;
  const CommandResult pressure = info("--array pressure");
  ASSERT_EQ(pressure.exit_code, 0) << pressure.output;
  EXPECT_NE(pressure.output.find("f32"), std::string::npos) << pressure.output;
  EXPECT_NE(pressure.output.find("-2 .. 8"), std::string::npos) << pressure.output;
}

TEST_F(VtiCli, AnUnknownArrayIsRefusedWithTheNamesTheFileHas) {
  const CommandResult r = info("--array velocity");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(
      r.output.find(path + ": line 5, <PointData>: no point-data array named 'velocity'; the file has density and "
                           "pressure"),
      std::string::npos)
      << r.output;
}

}  // namespace
