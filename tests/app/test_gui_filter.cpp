// The reconstruction filter from the workbench: the script's `set filter` (as the render
// settings' combo) redraws the view with the cubic, the saved preset holds it, undo brings
// trilinear back, and dump_state says what the view drew.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "render/image/image.h"
#include "render/image/image_io.h"
#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

namespace tfwb {
namespace {

TEST(GuiFilter, SetFilterRedrawsWithTheCubicSavesItAndUndoes) {
  if (!test::have_xvfb()) GTEST_SKIP() << "Xvfb is not installed";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:marschner-lobb", R"(set mode post
set shading on
wait 2
screenshot trilinear.png
dump_state trilinear.json
set filter bspline
wait 3
screenshot bspline.png
dump_state bspline.json
save_preset bspline_preset.json
undo
save_preset undone.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto state = [&](const char* name) { return nlohmann::json::parse(test::read_text(dir / name)); };
  const nlohmann::json tri = state("trilinear.json"), bs = state("bspline.json");
  EXPECT_EQ(tri["render"]["filter"], "trilinear");
  EXPECT_EQ(bs["render"]["filter"], "bspline") << "the view drew a frame with it";
  EXPECT_EQ(bs["render"]["error"], "");
  EXPECT_GT(bs["render"]["renders"].get<int>(), tri["render"]["renders"].get<int>());
  // The images differ: the cubic's smooth normals on Marschner-Lobb's rings.
  const RgbaImage a = read_png(dir / "trilinear.png"), b = read_png(dir / "bspline.png");
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_GT(compare_images(a, b).max_abs, 0.05);
  EXPECT_EQ(load_preset(dir / "bspline_preset.json").document.render.filter, ReconstructionFilter::BSpline);
  EXPECT_EQ(load_preset(dir / "undone.json").document.render.filter, ReconstructionFilter::Trilinear);
}

}  // namespace
}  // namespace tfwb
