// The walkthrough of docs/gui.md ("Your first transfer function in five minutes"): its script,
// docs/images/walkthrough/steps.txt, still runs in the workbench under Xvfb and makes its six
// 1280x800 screenshots and the preset it saves (one triangle, opacity 0.5, shadows). Run on a
// small phantom so that it takes seconds; make.sh runs the same script on the engine CT.
// Skips without xvfb-run.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <variant>

#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian); {0, 0} if it is no PNG.
std::array<std::uint32_t, 2> png_size(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char head[24] = {};
  if (!in.read(reinterpret_cast<char*>(head), sizeof head) || head[1] != 'P' || head[2] != 'N' || head[3] != 'G')
    return {0, 0};
  const auto be32 = [&](int at) {
    return std::uint32_t(head[at]) << 24 | std::uint32_t(head[at + 1]) << 16 | std::uint32_t(head[at + 2]) << 8 |
           std::uint32_t(head[at + 3]);
  };
  return {be32(16), be32(20)};
}

}  // namespace

TEST(GuiWalkthrough, TheDocsScriptRunsAndMakesItsScreenshotsAndPreset) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const std::string steps = test::read_text(std::filesystem::path(TFWB_SOURCE_DIR) / "docs/images/walkthrough/steps.txt");
  const auto r = test::run_gui_script(dir, "synthetic:phantom:48 --width 1280 --height 800", steps);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int i = 1; i <= 6; ++i) {
    const auto shot = dir / ("step_" + std::to_string(i) + ".png");
    const auto size = png_size(shot);
    EXPECT_EQ(size[0], 1280u) << shot;
    EXPECT_EQ(size[1], 800u) << shot;
  }
  // The default ramp was deleted, C placed a triangle, the inspector set its opacity; Suggest was
  // undone; the lighting is shadows.
  const TfDocument saved = load_preset(dir / "engine_first_tf.json").document;
  ASSERT_EQ(saved.widgets.size(), 1u);
  EXPECT_TRUE(std::holds_alternative<Triangle2D>(saved.widgets[0].shape));
  EXPECT_NEAR(saved.widgets[0].style.opacity, 0.5, 1e-6);
  EXPECT_FALSE(saved.widgets[0].style.use_color_map);
  EXPECT_EQ(saved.render.lighting, Lighting::Shadows);
  EXPECT_TRUE(saved.render.shading);
}
