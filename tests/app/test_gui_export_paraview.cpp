// File > Export for ParaView (script: export_paraview FOLDER) writes what `tfwb export paraview`
// writes for the same document, camera and image size: render.py, README.txt and volume.vti
// byte for byte; a folder that cannot be made fails the script with the folder named. Skips
// without xvfb-run.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <string>

#include "support/gui_script.h"
#include "support/test_support.h"

using namespace tfwb;
namespace fs = std::filesystem;

namespace {

using tfwb::test::quoted;

test::CommandResult run_gui(const test::TempDir& dir, const std::string& script) {
  return test::run_gui_script(dir, "synthetic:phantom:48", script);
}

}  // namespace

TEST(GuiExportParaView, WritesWhatTheCommandWritesForTheViewsCameraAndSize) {
  if (test::run_command("command -v xvfb-run >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, "wait 2\nset shading off\nview 40 25\nwait 1\nsave_preset doc.json\nexport_paraview pv\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string script = test::read_text(dir / "pv" / "render.py");
  std::smatch size;
  ASSERT_TRUE(std::regex_search(script, size, std::regex(R"(SIZE = \[(\d+), (\d+)\])"))) << script.substr(0, 800);
  EXPECT_GT(std::stoi(size[1]), 100);
  const auto cli = test::run_command(test::tfwb_exe() + " export paraview synthetic:phantom:48 --preset " +
                                     quoted(dir / "doc.json") + " --azimuth 40 --elevation 25 --size " + size[1].str() +
                                     "x" + size[2].str() + " -o " + quoted(dir / "cli") + " 2>&1");
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  EXPECT_EQ(script, test::read_text(dir / "cli" / "render.py"));
  EXPECT_EQ(test::read_text(dir / "pv" / "README.txt"), test::read_text(dir / "cli" / "README.txt"));
  EXPECT_EQ(test::read_text(dir / "pv" / "volume.vti"), test::read_text(dir / "cli" / "volume.vti"));
  EXPECT_NE(script.find("SHADE = False"), std::string::npos) << "the document's shading carries over";
}

TEST(GuiExportParaView, AFolderThatCannotBeMadeFailsTheScriptNamingIt) {
  if (test::run_command("command -v xvfb-run >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  test::write_text(dir / "file", "a file where the folder's parent should be");
  const auto r = run_gui(dir, "wait 1\nexport_paraview file/pv\nquit\n");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("file/pv"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("script.txt"), std::string::npos) << "the script's line is named\n" << r.output;
}
