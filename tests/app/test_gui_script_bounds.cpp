// GUI scripts are bounded while parsed: 2,000 lines of `wait 100000` took 3 GB, and a 3 KB script
// of `move_to` waits 7 GB, then "std::bad_alloc" without a line number. A script now expands to at
// most 324,000 frames; the line that goes past is named with the file, before any window opens.
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.h"

using namespace tfwb;

namespace {

using tfwb::test::quoted;

test::CommandResult run_script(const std::filesystem::path& script) {
  // No display is needed: the script is parsed, and refused, before the window opens.
  return test::run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + test::tfwb_exe() +
                           " gui synthetic:phantom:16 --script " + quoted(script) + " 2>&1");
}

}  // namespace

TEST(GuiScriptBounds, LongWaitsAreRefusedAtTheLineThatGoesPastTheBound) {
  test::TempDir dir;
  std::string text;
  for (int i = 0; i < 2000; ++i) text += "wait 100000\n";
  test::write_text(dir / "waits.txt", text);
  const auto r = run_script(dir / "waits.txt");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("waits.txt: line 4: the script runs to more than 324000 frames"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("std::"), std::string::npos) << r.output;
}

TEST(GuiScriptBounds, MoveToStepsCountTowardTheBound) {
  test::TempDir dir;
  std::string text;
  for (int i = 0; i < 100; ++i) text += "move_to render_settings 1 2 100000\n";
  test::write_text(dir / "moves.txt", text);
  const auto r = run_script(dir / "moves.txt");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("moves.txt: line 4: the script runs to more than 324000 frames"), std::string::npos) << r.output;
}

TEST(GuiScriptBounds, AScriptJustWithinTheBoundIsAccepted) {
  // 324,000 frames of waiting parse; the session then needs a display, which is what fails.
  test::TempDir dir;
  test::write_text(dir / "ok.txt", "wait 100000\nwait 100000\nwait 100000\nwait 24000\n");
  const auto r = run_script(dir / "ok.txt");
  EXPECT_EQ(r.output.find("frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
}
