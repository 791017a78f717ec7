// The workbench's Gallery panel under Xvfb: Generate renders on a worker while frames go on; a
// gallery generated around the document shows the TFs `tfwb gallery` shows for the same volume,
// start and seed; clicking a thumbnail (or the script's gallery_pick) loads that TF as one
// undoable edit. Skips without xvfb-run.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

using tfwb::test::quoted;

}  // namespace

TEST(GuiGallery, APickedThumbnailLoadsItsTfAsOneUndoableEdit) {
  if (test::run_command("command -v xvfb-run >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  test::write_text(dir / "script.txt", R"(wait 2
save_preset start.json
move_to gallery
press
release
wait 2
move_to gallery_generate
press
release
wait 1
dump_state running.json
gallery_generate 8 3
wait 2
dump_state shown.json
move_to gallery_1
press
release
wait 1
save_preset clicked.json
undo
save_preset undone.json
gallery_pick 2
save_preset picked.json
dump_state picked_state.json
quit
)");
  const auto r = test::run_command("cd " + quoted(dir.path()) + " && XDG_STATE_HOME=" + quoted(dir / "state") +
                                   " " + test::under_xvfb() + " " + test::tfwb_exe() +
                                   " gui synthetic:phantom --script script.txt 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto cli = test::run_command(test::tfwb_exe() + " gallery synthetic:phantom --from " + quoted(dir / "start.json") + " --count 8 --clusters 3 -o " +
                                     quoted(dir / "cli.png") + " --json " + quoted(dir / "cli.json") + " 2>&1");
  ASSERT_EQ(cli.exit_code, 0) << cli.output;

  // The button's gallery of 64 renders on the worker while the window goes on drawing frames;
  // gallery_generate then replaces it (the running job is asked to stop).
  const nlohmann::json running = nlohmann::json::parse(test::read_text(dir / "running.json"));
  EXPECT_EQ(running["gallery"]["running"], true);
  EXPECT_EQ(running["gallery"]["shown"], 0);
  const nlohmann::json shown = nlohmann::json::parse(test::read_text(dir / "shown.json"));
  EXPECT_EQ(shown["gallery"]["shown"], 3);
  EXPECT_EQ(shown["gallery"]["running"], false);
  EXPECT_EQ(shown["gallery"]["error"], "");
  const TfDocument start = load_preset(dir / "start.json").document;
  EXPECT_EQ(start, default_document());
  EXPECT_EQ(load_preset(dir / "clicked.json").document, load_preset(dir / "cli_1.json").document);
  EXPECT_NE(load_preset(dir / "clicked.json").document, start);
  EXPECT_EQ(load_preset(dir / "undone.json").document, start);
  EXPECT_EQ(load_preset(dir / "picked.json").document, load_preset(dir / "cli_2.json").document);
  EXPECT_EQ(nlohmann::json::parse(test::read_text(dir / "picked_state.json"))["gallery"]["picked"], 2);
}

TEST(GuiGallery, APickBeyondTheGalleryFailsTheScriptByName) {
  if (test::run_command("command -v xvfb-run >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  test::write_text(dir / "script.txt", "wait 1\ngallery_generate 4 2\ngallery_pick 2\nquit\n");
  const auto r = test::run_command("cd " + quoted(dir.path()) + " && XDG_STATE_HOME=" + quoted(dir / "state") +
                                   " " + test::under_xvfb() + " " + test::tfwb_exe() +
                                   " gui synthetic:phantom --script script.txt 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("line 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("the gallery shows 2 TFs, none numbered 2"), std::string::npos) << r.output;
}

TEST(GuiGallery, BadGalleryActionsAreRefusedByLine) {
  test::TempDir dir;
  const auto parse = [&](const std::string& line) {
    test::write_text(dir / "bad.txt", "wait 1\n" + line + "\n");
    // Refused while parsed, before a window opens: no display is needed.
    return test::run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + test::tfwb_exe() + " gui synthetic:phantom:16 --script " +
                             quoted(dir / "bad.txt") + " 2>&1");
  };
  for (const auto& [line, message] : {std::pair<std::string, std::string>{"gallery_pick -1", "gallery_pick takes a TF's index"},
                                      {"gallery_pick two", "expected a number"},
                                      {"gallery_generate 0", "the gallery's count must be a whole number"},
                                      {"gallery_generate 8 3 1", "takes 0 to 2 arguments"}}) {
    const auto r = parse(line);
    EXPECT_NE(r.exit_code, 0) << line;
    EXPECT_NE(r.output.find("line 2"), std::string::npos) << line << ": " << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << line << ": " << r.output;
  }
}

TEST(GuiGallery, AGalleryTheEngineRefusesFailsTheScriptWithItsReason) {
  if (test::run_command("command -v xvfb-run >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  test::write_text(dir / "script.txt", "wait 1\ngallery_generate 5000\nquit\n");
  const auto r = test::run_command("cd " + quoted(dir.path()) + " && XDG_STATE_HOME=" + quoted(dir / "state") +
                                   " " + test::under_xvfb() + " " + test::tfwb_exe() +
                                   " gui synthetic:phantom:16 --script script.txt 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("count must be in 1..4096, got 5000"), std::string::npos) << r.output;
}
