// The workbench's boundaries panel under Xvfb: Apply puts the boundary TF into the 2D editor's
// paint layer (the same cells `tfwb boundaries` writes) or, with 1D ticked, the opacity channel,
// each one undoable edit. Skips without xvfb-run.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/boundary_edit.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

using tfwb::test::quoted;

}  // namespace

TEST(GuiBoundaries, ApplyPaintsTheBoundaryTfOrSetsTheOpacityChannelAndUndoes) {
  if (test::run_command("command -v xvfb-run >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  test::write_text(dir / "script.txt", R"(wait 2
move_to boundaries
press
release
wait 2
move_to boundary_apply
press
release
wait 1
save_preset applied_2d.json
undo
save_preset undone_2d.json
move_to boundary_1d
press
release
wait 1
move_to boundary_apply
press
release
wait 1
save_preset applied_1d.json
undo
save_preset undone_1d.json
quit
)");
  const auto r = test::run_command("cd " + quoted(dir.path()) + " && XDG_STATE_HOME=" + quoted(dir / "state") +
                                   " " + test::under_xvfb() + " " + test::tfwb_exe() +
                                   " gui synthetic:phantom --script script.txt 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto cli = test::run_command(test::tfwb_exe() + " boundaries synthetic:phantom -o " + quoted(dir / "cli.json"));
  ASSERT_EQ(cli.exit_code, 0) << cli.output;

  const TfDocument start = default_document();
  const Preset applied_2d = load_preset(dir / "applied_2d.json");
  EXPECT_EQ(applied_2d.document.paint, load_preset(dir / "cli.json").document.paint);
  EXPECT_EQ(applied_2d.document.widgets, start.widgets);  // only the paint layer changed
  EXPECT_TRUE(load_preset(dir / "undone_2d.json").document.paint.empty());

  const Preset applied_1d = load_preset(dir / "applied_1d.json");
  EXPECT_TRUE(applied_1d.document.paint.empty());
  EXPECT_GT(applied_1d.document.channels.opacity.size(), 2u);
  EXPECT_EQ(load_preset(dir / "undone_1d.json").document.channels.opacity, start.channels.opacity);
}
