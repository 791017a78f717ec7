// The workbench draws slow frames in steps across UI frames (app/gui/view_frames.cpp): a click made
// while a shadowed frame is being drawn is answered in the UI frame it is made, the frame goes on
// to its end and is then shown at full quality with the slices of a frame drawn at once; a change
// while drawing begins the frame again. `set step_budget_ms 1` makes each UI frame draw one step,
// so the frame spans many UI frames on any machine. The volume's textures go up in steps before
// the first frame. Skips without xvfb-run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "support/gui_script.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

nlohmann::json state(const test::TempDir& dir, const std::string& name) {
  return nlohmann::json::parse(test::read_text(dir / name));
}

}  // namespace

TEST(GuiFramesInSteps, AClickIsAnsweredWhileASlowFrameIsDrawn) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:phantom:48",
                                      "wait 2\ncreate_widget box 0.5 0.5\nwait 1\ndump_state selected.json\n"
                                      "set step_budget_ms 1\nset lighting shadows\nwait 3\n"
                                      "tf_click 0.02 0.98\nwait 40\ndump_state clicked.json\n"
                                      "set step_budget_ms 10000\nset lighting none\nwait 1\nset lighting shadows\nwait 2\n"
                                      "dump_state at_once.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json selected = state(dir, "selected.json"), clicked = state(dir, "clicked.json");
  ASSERT_EQ(selected["selection"], nlohmann::json::array({2})) << "the new widget is selected";
  // The click away from the box selected the default widget under it, while the frame was drawn
  // in steps (one step per UI frame: its 20-slice preview, then the full frame).
  EXPECT_EQ(clicked["selection"], nlohmann::json::array({1}));
  const nlohmann::json& steps = clicked["render"]["in_steps"];
  EXPECT_GE(steps["inputs_while_drawing"].get<int>(), 1) << steps;
  EXPECT_GE(steps["ui_frames_while_drawing"].get<int>(), 40) << steps;
  EXPECT_GE(steps["last_frame_ui_frames"].get<int>(), 10) << "the full frame too was drawn across UI frames";
  // dump_state draws the frame to its end first: the full-quality shadowed frame is shown.
  EXPECT_FALSE(steps["drawing"].get<bool>());
  EXPECT_TRUE(clicked["render"]["full_quality"].get<bool>());
  EXPECT_EQ(clicked["document"]["render"]["lighting"], "shadows");
  // The same frame drawn in one UI frame (a budget longer than the frame) has the same slices.
  const nlohmann::json at_once = state(dir, "at_once.json");
  EXPECT_EQ(at_once["render"]["slices"], clicked["render"]["slices"]);
  EXPECT_EQ(at_once["render"]["in_steps"]["last_frame_ui_frames"].get<int>(), 1);
}

// The volume's textures go up a slab per step too (DocumentScene::begin_upload), made on a worker
// thread's context: 128^3 voxels of gradients are 8 slabs, so with one step per UI frame the first
// frame's upload spans at least 8 UI frames, and a click made meanwhile is answered.
TEST(GuiFramesInSteps, AClickIsAnsweredWhileTheVolumeGoesUp) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:phantom:128",
                                      "set step_budget_ms 1\ncreate_widget box 0.5 0.5\ntf_click 0.02 0.98\n"
                                      "wait 40\ndump_state clicked.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json clicked = state(dir, "clicked.json");
  EXPECT_EQ(clicked["selection"], nlohmann::json::array({1})) << "the click selected the default widget";
  const nlohmann::json& steps = clicked["render"]["in_steps"];
  EXPECT_GE(steps["inputs_while_drawing"].get<int>(), 1) << steps;
  EXPECT_GE(steps["last_upload_ui_frames"].get<int>(), 8) << steps;
  EXPECT_TRUE(clicked["render"]["full_quality"].get<bool>());
  EXPECT_EQ(clicked["render"]["error"], "");
}

TEST(GuiFramesInSteps, BadBudgetsFailTheScriptNamingTheLine) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  for (const std::string bad : {"0", "-3", "20000", "fast"}) {
    const auto r = test::run_gui_script(dir, "synthetic:phantom:16", "wait 1\nset step_budget_ms " + bad + "\nquit\n");
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.output.find("script.txt: line 2:"), std::string::npos) << r.output;
  }
}

// Preclass classifies in the shader: switching to it and editing its TF draw preclass in the
// next frame, with nothing classified or sent meanwhile.
TEST(GuiFramesInSteps, PreclassDrawsInTheFrameAfterTheSwitchAndAfterAnEdit) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:phantom:64",
                                      "create_widget box 0.5 0.5\nwait 20\nset mode preclass\nwait 1\n"
                                      "dump_state switched.json\ntf_drag 0.5 0.5 0.55 0.5\nwait 1\ndump_state edited.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"switched.json", "edited.json"}) {
    SCOPED_TRACE(name);
    const nlohmann::json dumped = state(dir, name);
    const nlohmann::json& render = dumped["render"];
    EXPECT_EQ(render["mode"], "preclass") << render;
    EXPECT_FALSE(render["table_pending"].get<bool>());
    EXPECT_EQ(render["error"], "");
  }
}
