// The workbench's clipping (the render settings' crop box and clip plane; the script's `crop` and
// `clip_plane`): the frame draws with them (dump_state's render.clip, in the box frame's mm, and
// a redraw), `off` removes them, and bad values fail the script naming its line. Skips without
// xvfb-run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "support/gui_script.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

using tfwb::test::quoted;

test::CommandResult run_gui(const test::TempDir& dir, const std::string& script) {
  return test::run_gui_script(dir, "synthetic:phantom:32", script);
}

nlohmann::json render_of(const test::TempDir& dir, const std::string& name) {
  return nlohmann::json::parse(test::read_text(dir / name))["render"];
}

}  // namespace

TEST(GuiClip, CropAndPlaneReachTheFrameAndGoOff) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, "wait 2\ndump_state none.json\ncrop 0:32,8:24,16:32\nwait 1\ndump_state crop.json\n"
                              "clip_plane 0,0,2,3\nwait 1\ndump_state both.json\ncrop off\nclip_plane off\nwait 1\n"
                              "dump_state off.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json none = render_of(dir, "none.json"), crop = render_of(dir, "crop.json");
  const nlohmann::json both = render_of(dir, "both.json"), off = render_of(dir, "off.json");
  EXPECT_FALSE(none["clip"]["crop"].get<bool>());
  ASSERT_TRUE(crop["clip"]["crop"].get<bool>()) << crop.dump();
  // synthetic:phantom:32 spans 32 voxels of 1 mm: voxel 8 starts 8 mm from the corner at -16 mm.
  EXPECT_EQ(crop["clip"]["crop_lo_mm"], nlohmann::json::array({-16.0, -8.0, 0.0}));
  EXPECT_EQ(crop["clip"]["crop_hi_mm"], nlohmann::json::array({16.0, 8.0, 16.0}));
  EXPECT_GT(crop["renders"].get<int>(), none["renders"].get<int>());  // the view drew again
  ASSERT_TRUE(both["clip"]["plane"].get<bool>());
  EXPECT_EQ(both["clip"]["plane_normal"], nlohmann::json::array({0.0, 0.0, 1.0}));  // made unit, the offset with it
  EXPECT_DOUBLE_EQ(both["clip"]["plane_offset_mm"].get<double>(), 1.5);
  EXPECT_FALSE(off["clip"]["crop"].get<bool>());
  EXPECT_FALSE(off["clip"]["plane"].get<bool>());
}

TEST(GuiClip, BadValuesFailTheScriptNamingTheLine) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  auto r = run_gui(dir, "wait 1\ncrop 0:40,0:32,0:32\nquit\n");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("script.txt: line 2: crop:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("end within the volume"), std::string::npos) << r.output;
  r = run_gui(dir, "wait 1\nclip_plane 0,0,0,1\nquit\n");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("non-zero normal"), std::string::npos) << r.output;
}
