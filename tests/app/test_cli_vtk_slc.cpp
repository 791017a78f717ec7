// `tfwb info` on the legacy VTK and VolVis SLC files of ../shared/data, and --array choosing a
// VTK file's second array on the command line, run as the real executable.
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.h"

using tfwb::test::run_command;
using tfwb::test::tfwb_exe;

namespace {

void expect_info(const std::string& output, const std::string& line) {
  EXPECT_NE(output.find(line), std::string::npos) << "missing '" << line << "' in:\n" << output;
}

}  // namespace

TEST(CliVtkSlc, InfoOnIronProtVtk) {
  TFWB_REQUIRE_SHARED_DATA();
  const auto path = tfwb::test::shared_data_dir() / "ironprot" / "ironProt.vtk";
  const auto r = run_command(tfwb_exe() + " info " + path.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_info(r.output, "dims         68 x 68 x 68  (314432 voxels)");
  expect_info(r.output, "type         u8");
  expect_info(r.output, "spacing      1 x 1 x 1 mm");
  expect_info(r.output, "origin       0, 0, 0 mm");
  expect_info(r.output, "value range  0 .. 255");
}

TEST(CliVtkSlc, InfoOnNeghipSlc) {
  TFWB_REQUIRE_SHARED_DATA();
  const auto path = tfwb::test::shared_data_dir() / "neghip" / "neghip.slc";
  const auto r = run_command(tfwb_exe() + " info " + path.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expect_info(r.output, "dims         66 x 66 x 66  (287496 voxels)");
  expect_info(r.output, "type         u8");
  expect_info(r.output, "spacing      1 x 1 x 1 mm");
  expect_info(r.output, "value range  0 .. 255");
}

TEST(CliVtkSlc, ArrayOptionChoosesTheSecondArrayAndAnUnknownOneIsRefused) {
  tfwb::test::TempDir dir;
  const auto path = dir / "two.vtk";
  tfwb::test::write_text(path,
                         "# vtk DataFile Version 3.0\ntwo arrays\nASCII\nDATASET STRUCTURED_POINTS\n"
                         "DIMENSIONS 2 2 1\nSPACING 0.5 2 1\nPOINT_DATA 4\n"
                         "SCALARS first unsigned_char\nLOOKUP_TABLE default\n1 2 3 4\n"
                         "SCALARS second float\nLOOKUP_TABLE default\n-1.5 0 0.25 9\n");
  const auto first = run_command(tfwb_exe() + " info " + path.string());
  ASSERT_EQ(first.exit_code, 0) << first.output;
  expect_info(first.output, "type         u8");
  expect_info(first.output, "value range  1 .. 4");
  const auto second = run_command(tfwb_exe() + " info " + path.string() + " --array second");
  ASSERT_EQ(second.exit_code, 0) << second.output;
  expect_info(second.output, "type         f32");
  expect_info(second.output, "spacing      0.5 x 2 x 1 mm");
  expect_info(second.output, "value range  -1.5 .. 9");
  const auto unknown = run_command(tfwb_exe() + " info " + path.string() + " --array third");
  EXPECT_NE(unknown.exit_code, 0);
  expect_info(unknown.output, path.string() + ": no point-data array named 'third' (--array); the file holds 'first' "
                                              "(SCALARS), 'second' (SCALARS)");
}
