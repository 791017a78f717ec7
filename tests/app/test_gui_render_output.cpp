// File > Save render view image... and File > Turntable... through their script actions
// (save_render PATH [WxH], turntable N PATH [WxH]): the render view's image alone at the chosen
// size (default the view's), and turntable frames that are `tfwb render`'s images of the same
// document, camera and size turned by 360/N degrees each; a turntable that cannot be written
// fails the script naming the file and leaves no frame. Skips without xvfb-run.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "render/image/image_io.h"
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

TEST(GuiRenderOutput, SavesTheRenderViewAndATurntableAtTheChosenSize) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir,
                         "wait 2\nset shading off\nview 40 25\nwait 1\nsave_preset doc.json\n"
                         "save_render sized.png 96x64\nsave_render view.png\nturntable 4 t_%02d.png 48x40\n"
                         "turntable 3 t.avi 64x48\nwait 1\ndump_state state.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json state = nlohmann::json::parse(test::read_text(dir / "state.json"));
  const RgbaImage sized = read_png(dir / "sized.png"), view = read_png(dir / "view.png");
  EXPECT_EQ(sized.width, 96);
  EXPECT_EQ(sized.height, 64);
  EXPECT_EQ(view.width, state["render"]["width"].get<int>());  // the view's own size
  EXPECT_EQ(view.height, state["render"]["height"].get<int>());
  EXPECT_EQ(state["render"]["full_quality"], true);  // the view drew itself again afterwards
  EXPECT_EQ(state["camera"]["azimuth_deg"], 40.0);   // the turntable left the view's camera as it was
  EXPECT_NE(state["status"].get<std::string>().find("wrote the turntable t.avi (3 frames, MJPG, 25 fps)"), std::string::npos)
      << state["status"];

  for (int k = 0; k < 4; ++k) {
    const std::string name = "t_0" + std::to_string(k) + ".png";
    const auto cli = test::run_command(test::tfwb_exe() + " render synthetic:phantom:48 --preset " + quoted(dir / "doc.json") +
                                       " --azimuth " + std::to_string(40 + 90 * k) + " --elevation 25 --size 48x40 -o " +
                                       quoted(dir / ("cli_" + name)) + " 2>&1");
    ASSERT_EQ(cli.exit_code, 0) << cli.output;
    const RgbaImage frame = read_png(dir / name), single = read_png(dir / ("cli_" + name));
    ASSERT_EQ(frame.width, 48);
    ASSERT_EQ(frame.height, 40);
    // The window's GL and the command's headless GL: the same llvmpipe, within a code.
    EXPECT_LE(compare_images(frame, single).max_abs, 1.5 / 255.0) << name;
  }
  EXPECT_GT(compare_images(read_png(dir / "t_00.png"), read_png(dir / "t_01.png")).max_abs, 0.05);
  cv::VideoCapture capture((dir / "t.avi").string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  int count = 0;
  for (cv::Mat frame; capture.read(frame); ++count) EXPECT_EQ(frame.size(), cv::Size(64, 48));
  EXPECT_EQ(count, 3);
}

TEST(GuiRenderOutput, ATurntableThatCannotBeWrittenFailsTheScriptAndLeavesNoFrame) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  fs::create_directory(dir / "t_2.png");
  const auto r = run_gui(dir, "wait 1\nturntable 4 t_%d.png\nquit\n");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("t_2.png: turntable: is a folder"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("script.txt"), std::string::npos) << "the script's line is named\n" << r.output;
  EXPECT_FALSE(fs::exists(dir / "t_0.png"));
  const auto bad = run_gui(dir, "wait 1\nsave_render a.png 4x4000\nquit\n");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("save_render takes a size WIDTHxHEIGHT with both in 8..8192, got '4x4000'"), std::string::npos)
      << bad.output;
  const auto pattern = run_gui(dir, "wait 1\nturntable 4 t.png\nquit\n");
  EXPECT_NE(pattern.exit_code, 0);
  EXPECT_NE(pattern.output.find("t.png: turntable: names no frame number"), std::string::npos) << pattern.output;
}

// As the dialogs draw them (start_save_render, start_turntable): each frame in steps across UI
// frames, one step per UI frame with `set step_budget_ms 1`, while the view keeps its last frame
// and a click is answered; the files are those the scripts' drawn-at-once actions write, bit for
// bit, also when a drawn-at-once image comes between the steps of a turntable's frame.
TEST(GuiRenderOutput, TheDialogsDrawTheirFramesInStepsAndWriteWhatTheScriptActionsWrite) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir,
                         "wait 2\ncreate_widget box 0.5 0.5\nwait 2\nsave_render once.png 96x64\n"
                         "turntable 3 once_%d.png 64x48\nset step_budget_ms 1\n"
                         "start_save_render steps.png 96x64\nwait 2\ndump_state drawing.json\ntf_click 0.02 0.98\n"
                         "wait 200\ndump_state saved.json\nstart_turntable 3 steps_%d.png 64x48\nwait 3\n"
                         "save_render between.png 96x64\nwait 400\n"
                         "dump_state turned.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto state = [&](const char* name) { return nlohmann::json::parse(test::read_text(dir / name)); };
  const nlohmann::json drawing = state("drawing.json"), saved = state("saved.json"), turned = state("turned.json");
  EXPECT_TRUE(drawing["render_output"]["busy"].get<bool>()) << "two UI frames were not enough to draw it";
  EXPECT_NE(drawing["status"].get<std::string>().find("drawing the render view image"), std::string::npos) << drawing["status"];
  EXPECT_EQ(saved["selection"], nlohmann::json::array({1})) << "the click during the drawing selected the default widget";
  EXPECT_FALSE(saved["render_output"]["busy"].get<bool>());
  EXPECT_GE(saved["render_output"]["ui_frames"].get<int>(), 3) << saved["render_output"];
  EXPECT_EQ(read_png(dir / "steps.png").pixels, read_png(dir / "once.png").pixels);
  EXPECT_EQ(read_png(dir / "between.png").pixels, read_png(dir / "once.png").pixels);
  EXPECT_FALSE(turned["render_output"]["busy"].get<bool>()) << turned["status"];
  EXPECT_GE(turned["render_output"]["ui_frames"].get<int>(), 9) << "three frames, each over UI frames";
  for (int k = 0; k < 3; ++k) {
    const std::string n = std::to_string(k) + ".png";
    EXPECT_EQ(read_png(dir / ("steps_" + n)).pixels, read_png(dir / ("once_" + n)).pixels) << n;
  }
}
