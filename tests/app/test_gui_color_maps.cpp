// Classify here's colours and the colour-map library in the workbench under Xvfb: five successive
// placements get five distinct colours and a moved widget keeps its own; the script actions
// `color_map` and `widget_color_map`, and the 1D editor's right click on its colour strips, apply
// a library map as one undoable edit (undo restores the document exactly); an unknown map name
// ends the script naming its line. Skips without xvfb-run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/color_map_library.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

using tfwb::test::quoted;

test::CommandResult run_gui(const test::TempDir& dir, const std::string& script) {
  return test::run_gui_script(dir, "synthetic:phantom", script);
}

double rgb_distance(const Rgb& a, const Rgb& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

TEST(GuiColorMaps, FiveClassifyHerePlacementsGetDistinctColoursAndAMoveKeepsItsColour) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  std::string script = "wait 2\nsave_preset start.json\nprobe 288 407\n";
  for (int i = 0; i < 5; ++i) script += std::string("select none\nclassify_here ") + (i % 2 ? "material" : "boundary") + "\n";
  script += "save_preset placed.json\nclassify_here material\nsave_preset moved.json\nquit\n";
  const auto r = run_gui(dir, script);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const TfDocument start = load_preset(dir / "start.json").document;
  const TfDocument placed = load_preset(dir / "placed.json").document;
  ASSERT_EQ(placed.widgets.size(), start.widgets.size() + 5);
  const std::size_t first = start.widgets.size();
  for (std::size_t i = first; i < placed.widgets.size(); ++i)
    for (std::size_t j = i + 1; j < placed.widgets.size(); ++j)
      EXPECT_GT(rgb_distance(placed.widgets[i].style.color, placed.widgets[j].style.color), 0.15) << i << " " << j;
  // The last one stayed selected: classify here moved it onto the material, colour kept.
  const TfDocument moved = load_preset(dir / "moved.json").document;
  ASSERT_EQ(moved.widgets.size(), placed.widgets.size());
  EXPECT_TRUE(std::holds_alternative<Gaussian2D>(moved.widgets.back().shape));
  EXPECT_EQ(moved.widgets.back().style.color, placed.widgets.back().style.color);
}

TEST(GuiColorMaps, ColourMapActionsAreOneUndoableEditEach) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, R"(wait 2
save_preset start.json
color_map Viridis (matplotlib)
wait 1
save_preset mapped.json
undo
save_preset undone.json
create_widget gaussian 0.25 0.5
save_preset created.json
widget_color_map Inferno (matplotlib)
save_preset coloured.json
undo
save_preset widget_undone.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const TfDocument start = load_preset(dir / "start.json").document;
  const TfDocument mapped = load_preset(dir / "mapped.json").document;
  EXPECT_NE(start.channels.color, color_map_points("Viridis (matplotlib)"));
  EXPECT_EQ(mapped.channels.color, color_map_points("Viridis (matplotlib)"));
  EXPECT_EQ(mapped.widgets, start.widgets);
  EXPECT_EQ(load_preset(dir / "undone.json").document, start);

  const TfDocument created = load_preset(dir / "created.json").document;
  const TfDocument coloured = load_preset(dir / "coloured.json").document;
  ASSERT_EQ(coloured.widgets.size(), created.widgets.size());
  const Widget& w = coloured.widgets.back();
  EXPECT_EQ(w.style.color, color_map_color("Inferno (matplotlib)", std::get<Gaussian2D>(w.shape).center_s));
  EXPECT_FALSE(w.style.use_color_map);
  EXPECT_EQ(load_preset(dir / "widget_undone.json").document, created);
}

// The 1D editor's way: a right click on the colour strips, then a click on the third map listed.
TEST(GuiColorMaps, ARightClickOnTheColourStripsAppliesALibraryMap) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, R"(wait 2
save_preset start.json
move_to colour_strips_1d
press right
release right
wait 2
move_to colour_map_item_2
press
release
wait 1
save_preset picked.json
undo
save_preset undone.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_GE(color_map_names().size(), 3u);
  const TfDocument start = load_preset(dir / "start.json").document;
  EXPECT_NE(start.channels.color, color_map_points(color_map_names()[2]));
  EXPECT_EQ(load_preset(dir / "picked.json").document.channels.color, color_map_points(color_map_names()[2]));
  EXPECT_EQ(load_preset(dir / "undone.json").document, start);
}

TEST(GuiColorMaps, AnUnknownMapNameEndsTheScriptNamingItsLine) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, "wait 1\ncolor_map Viridian\nquit\n");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no colour map named 'Viridian'"), std::string::npos) << r.output;
  const auto none = run_gui(dir, "wait 1\nselect none\nwidget_color_map Turbo\nquit\n");
  EXPECT_NE(none.exit_code, 0);
  EXPECT_NE(none.output.find("select a widget first"), std::string::npos) << none.output;
}
