// More lights from the workbench: the render settings' "add light" button (clicked where the
// panel drew it) adds an unshadowed light that the view draws with, `set extra_lights` sets them
// as a list, the saved preset holds them, undo takes each change back, and a bad list is refused
// naming the script's line.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "render/image/image.h"
#include "render/image/image_io.h"
#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

namespace tfwb {
namespace {

TEST(GuiExtraLights, TheButtonAndTheScriptAddLightsThatThePresetKeepsAndUndoTakesBack) {
  if (!test::have_xvfb()) GTEST_SKIP() << "Xvfb is not installed";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:sphere", R"(set mode post
set shading on
wait 2
move_to render_settings
press
release
wait 2
screenshot key.png
move_to add_light
press
release
wait 2
screenshot added.png
dump_state state_added.json
save_preset added.json
set extra_lights 1,0,0,1,0,0;0,-1,0.5,0,0,1
wait 2
dump_state state_two.json
save_preset two.json
undo
undo
wait 2
save_preset undone.json
dump_state state_undone.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto state = [&](const char* name) { return nlohmann::json::parse(test::read_text(dir / name)); };
  EXPECT_EQ(state("state_added.json")["render"]["extra_lights"], 1) << "the view drew with the added light";
  EXPECT_EQ(state("state_two.json")["render"]["extra_lights"], 2);
  EXPECT_EQ(state("state_undone.json")["render"]["extra_lights"], 0);
  EXPECT_GT(compare_images(read_png(dir / "key.png"), read_png(dir / "added.png")).max_abs, 0.02);
  EXPECT_EQ(load_preset(dir / "added.json").document.render.extra_lights.size(), 1u);
  const auto two = load_preset(dir / "two.json").document.render.extra_lights;
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].color, (std::array<double, 3>{1.0, 0.0, 0.0}));
  EXPECT_NEAR(two[1].direction[1], -1.0 / std::sqrt(1.25), 1e-12);  // made unit
  EXPECT_TRUE(load_preset(dir / "undone.json").document.render.extra_lights.empty());
}

TEST(GuiExtraLights, ABadListIsRefusedNamingTheLine) {
  if (!test::have_xvfb()) GTEST_SKIP() << "Xvfb is not installed";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:sphere", "wait 1\nset extra_lights 1,0\nquit\n");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("extra_lights"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tfwb
