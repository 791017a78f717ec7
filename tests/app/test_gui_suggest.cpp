// The workbench's Suggest button (its own tab) and the script action `suggest` under
// Xvfb: the materials and boundaries land in the 2D editor as the widgets `tfwb suggest` writes,
// one undoable edit that undo reverts to the previous TF exactly; a bad count is refused.
// Skips without xvfb-run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <variant>

#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

using tfwb::test::quoted;

test::CommandResult run_gui(const test::TempDir& dir, const std::string& script) {
  return test::run_gui_script(dir, "synthetic:phantom", script);
}

std::size_t count_triangles(const TfDocument& doc) {
  std::size_t n = 0;
  for (const Widget& w : doc.widgets) n += std::holds_alternative<Triangle2D>(w.shape);
  return n;
}

}  // namespace

TEST(GuiSuggest, ButtonAndScriptActionPutTheSuggestionInTheEditorAndUndoRestoresTheTf) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, R"(wait 2
save_preset start.json
move_to suggest
press
release
wait 2
move_to suggest_apply
press
release
wait 1
save_preset clicked.json
undo
save_preset undone.json
suggest 2
save_preset scripted.json
undo
save_preset undone_scripted.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto cli = test::run_command(test::tfwb_exe() + " suggest synthetic:phantom -o " + quoted(dir / "cli.json"));
  ASSERT_EQ(cli.exit_code, 0) << cli.output;

  const TfDocument start = load_preset(dir / "start.json").document;
  const TfDocument clicked = load_preset(dir / "clicked.json").document;
  EXPECT_EQ(clicked.widgets, load_preset(dir / "cli.json").document.widgets);  // the command's widgets
  EXPECT_EQ(clicked.widgets.size(), 7u);  // the phantom's 4 materials and 3 boundaries
  EXPECT_TRUE(clicked.channels.opacity.empty());
  EXPECT_EQ(clicked.render, start.render);
  EXPECT_EQ(load_preset(dir / "undone.json").document, start);

  const TfDocument scripted = load_preset(dir / "scripted.json").document;
  EXPECT_EQ(scripted.widgets.size(), 3u);  // air and soft tissue, and the skin between them
  EXPECT_EQ(count_triangles(scripted), 1u);
  EXPECT_EQ(load_preset(dir / "undone_scripted.json").document, start);
}

TEST(GuiSuggest, ScriptRefusesACountOutsideTheRange) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto too_many = run_gui(dir, "wait 1\nsuggest 40\nquit\n");
  EXPECT_NE(too_many.exit_code, 0) << too_many.output;
  EXPECT_NE(too_many.output.find("the number of materials must be in [1, 32], got 40"), std::string::npos)
      << too_many.output;
  const auto not_a_number = run_gui(dir, "wait 1\nsuggest many\nquit\n");
  EXPECT_NE(not_a_number.exit_code, 0) << not_a_number.output;
  EXPECT_NE(not_a_number.output.find("the number of materials must be a whole number"), std::string::npos)
      << not_a_number.output;
}
