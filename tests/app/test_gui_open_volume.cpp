// Opening another volume in the workbench under Xvfb (File > Open volume..., Recent volumes, a drop
// on the window; the script's open_volume and drop go through the functions those call): the new
// volume's dims and histogram replace the old ones (the histogram voxel for voxel as tfwb's
// analysis of that volume computes it), the view draws again, the TF document and its undo history
// stay (a value window that was the old volume's default follows the new one, a chosen one is
// kept), the recent volumes list it first, and a volume that cannot be read fails the script naming
// the file and the line. Skips without xvfb-run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "classify/analysis/histogram.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/io/volume_io.h"
#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

nlohmann::json read_json(const std::filesystem::path& path) { return nlohmann::json::parse(test::read_text(path)); }

// The 1D histogram the editor shows for `spec` (256 bins over the volume's min..max).
std::vector<double> expected_counts(const std::string& spec) {
  VolumeAnalysis analysis(load_volume(spec));
  return analysis.histogram_1d({.bins = kDefaultHistogramBins, .window = analysis.default_window()}).counts;
}

}  // namespace

TEST(GuiOpenVolume, OpenVolumeReplacesTheVolumeAndKeepsTheTf) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:phantom:24", R"(wait 2
create_widget gaussian 0.4 0.3
wait 2
save_preset before.json
dump_state before.json.state
open_volume synthetic:phantom:32
wait 2
save_preset after.json
dump_state after.json.state
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json before = read_json(dir / "before.json.state");
  const nlohmann::json after = read_json(dir / "after.json.state");
  EXPECT_EQ(before["volume"]["dims"], nlohmann::json({24, 24, 24}));
  EXPECT_EQ(after["volume"]["dims"], nlohmann::json({32, 32, 32}));
  EXPECT_EQ(after["volume"]["spec"], "synthetic:phantom:32");
  EXPECT_EQ(after["volume"]["error"], "");
  EXPECT_FALSE(after["volume"]["loading"].get<bool>());
  EXPECT_EQ(after["volume"]["histogram_1d"]["total"].get<std::size_t>(), 32u * 32u * 32u);
  EXPECT_EQ(after["volume"]["histogram_1d"]["counts"].get<std::vector<double>>(), expected_counts("synthetic:phantom:32"));
  EXPECT_EQ(before["volume"]["histogram_1d"]["counts"].get<std::vector<double>>(), expected_counts("synthetic:phantom:24"));
  EXPECT_EQ(after["volume"]["recent"], nlohmann::json({"synthetic:phantom:32", "synthetic:phantom:24"}));
  EXPECT_GT(after["render"]["renders"].get<int>(), before["render"]["renders"].get<int>()) << "the view drew the new volume";
  EXPECT_EQ(after["render"]["error"], "");
  EXPECT_EQ(after["probe"], nullptr);
  // The TF and its undo history stay.
  EXPECT_EQ(load_preset(dir / "after.json").document, load_preset(dir / "before.json").document);
  EXPECT_EQ(after["undo_steps"], before["undo_steps"]);
  EXPECT_GE(after["undo_steps"].get<int>(), 1);
}

TEST(GuiOpenVolume, ADroppedFileOpensThroughTheSamePathAndGoesFirstInTheRecentVolumes) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  TFWB_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const std::string nucleon = (test::shared_data_dir() / "nucleon" / "nucleon.nrrd").string();
  const auto r = test::run_gui_script(dir, "synthetic:phantom:24", "wait 2\nopen_volume synthetic:phantom:16\ndrop " + nucleon +
                                                                      "\nwait 2\ndump_state state.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json state = read_json(dir / "state.json");
  EXPECT_EQ(state["volume"]["dims"], nlohmann::json({41, 41, 41}));  // MANIFEST.md: nucleon is 41^3 u8
  EXPECT_EQ(state["volume"]["spec"], nucleon);
  EXPECT_EQ(state["volume"]["histogram_1d"]["counts"].get<std::vector<double>>(), expected_counts(nucleon));
  EXPECT_EQ(state["volume"]["recent"], nlohmann::json({nucleon, "synthetic:phantom:16", "synthetic:phantom:24"}));
  EXPECT_EQ(state["render"]["error"], "");
}

TEST(GuiOpenVolume, AVolumeThatCannotBeReadFailsTheScriptNamingTheFileAndLine) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  test::write_text(dir / "broken.nrrd", "NRRD0004\ntype: float\ndimension: 3\nsizes: 4 4\n\n");
  const auto r = test::run_gui_script(dir, "synthetic:phantom:24", "wait 2\nopen_volume missing_volume.nii\nquit\n");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("script.txt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("open_volume"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("missing_volume.nii"), std::string::npos) << r.output;

  const auto d = test::run_gui_script(dir, "synthetic:phantom:24", "wait 2\ndrop broken.nrrd\nquit\n");
  EXPECT_EQ(d.exit_code, 1) << d.output;
  EXPECT_NE(d.output.find("line 2"), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("broken.nrrd"), std::string::npos) << d.output;
  EXPECT_NE(d.output.find("sizes"), std::string::npos) << "the field that is wrong: " << d.output;
}

TEST(GuiOpenVolume, TheScriptActionsNeedTheirArguments) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:phantom:24", "wait 1\nopen_volume\n");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("open_volume"), std::string::npos) << r.output;
}

TEST(GuiOpenVolume, AWindowThatWasTheOldVolumesDefaultFollowsTheNewVolumeAndAChosenOneIsKept) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const ValueWindow old_default = VolumeAnalysis(load_volume("synthetic:phantom:24")).default_window();
  const ValueWindow new_default = VolumeAnalysis(load_volume("synthetic:sphere:16")).default_window();
  ASSERT_FALSE(old_default.lo == new_default.lo && old_default.hi == new_default.hi) << "the two volumes' windows must differ";
  const ValueWindow chosen{old_default.lo + 0.25 * (old_default.hi - old_default.lo), old_default.hi};
  const auto run = [&](const std::string& name, const ValueWindow& window) {
    Preset preset{name, "", default_document()};
    preset.document.window = window;
    save_preset(dir / (name + ".json"), preset);
    return test::run_gui_script(dir, "synthetic:phantom:24 --preset " + name + ".json",
                                "wait 2\nopen_volume synthetic:sphere:16\nwait 1\nsave_preset " + name +
                                    "_after.json\ndump_state " + name + "_state.json\nundo\nsave_preset " + name +
                                    "_undone.json\nquit\n");
  };
  const auto d = run("default", old_default);
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const nlohmann::json followed = read_json(dir / "default_state.json");
  EXPECT_EQ(followed["value_window"], nlohmann::json({new_default.lo, new_default.hi}));
  EXPECT_FALSE(load_preset(dir / "default_after.json").document.window.has_value());
  EXPECT_EQ(followed["undo_steps"], 1) << "one undoable edit takes the window off";
  const auto undone = load_preset(dir / "default_undone.json").document.window;
  ASSERT_TRUE(undone.has_value());
  EXPECT_EQ(undone->lo, old_default.lo);
  EXPECT_EQ(undone->hi, old_default.hi);

  const auto c = run("chosen", chosen);
  EXPECT_NE(c.exit_code, 0) << "nothing to undo: the chosen window was kept without an edit\n" << c.output;
  EXPECT_NE(c.output.find("nothing to undo"), std::string::npos) << c.output;
  const nlohmann::json kept = read_json(dir / "chosen_state.json");
  EXPECT_EQ(kept["value_window"], nlohmann::json({chosen.lo, chosen.hi}));
  EXPECT_EQ(kept["undo_steps"], 0);
}

TEST(GuiOpenVolume, TheDialogOpensAVolumeAndAFailedOpenKeepsTheOldOneAndNamesTheFile) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = test::run_gui_script(dir, "synthetic:phantom:24", R"(wait 2
key ctrl+shift+o
wait 2
key ctrl+a
type synthetic:phantom:32
key enter
wait 1
dump_state opened.json
key ctrl+shift+o
wait 2
key ctrl+a
type no_such_volume.nrrd
key enter
wait 1
dump_state failed.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json opened = read_json(dir / "opened.json");
  EXPECT_EQ(opened["volume"]["dims"], nlohmann::json({32, 32, 32}));
  EXPECT_EQ(opened["volume"]["spec"], "synthetic:phantom:32");
  const nlohmann::json failed = read_json(dir / "failed.json");
  EXPECT_EQ(failed["volume"]["dims"], nlohmann::json({32, 32, 32})) << "the old volume is kept";
  EXPECT_EQ(failed["volume"]["spec"], "synthetic:phantom:32");
  EXPECT_NE(failed["volume"]["error"].get<std::string>().find("no_such_volume.nrrd"), std::string::npos) << failed["volume"];
  EXPECT_NE(failed["status"].get<std::string>().find("no_such_volume.nrrd"), std::string::npos) << failed["status"];
  EXPECT_EQ(failed["volume"]["recent"], nlohmann::json({"synthetic:phantom:32", "synthetic:phantom:24"}));
  EXPECT_EQ(failed["render"]["error"], "");
}
