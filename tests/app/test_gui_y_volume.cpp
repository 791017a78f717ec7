// tfwb gui VOLUME --y-volume FILE at 1000x700 under Xvfb: the 2D editor's second axis is the y
// volume (the state dump names it and its range, the axis labels are its data values over that
// range), probing reports y along the ray and classify-here places its widget at (s, y), a preset saved from it records the axis, a y volume on another grid is refused naming
// it, and a preset over a y volume is refused without one, before any window opens.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "classify/io/nrrd_writer.h"
#include "classify/io/synthetic_volumes.h"
#include "support/gui_script.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) { return nlohmann::json::parse(test::read_text(path)); }

// The sphere and a u8 y volume on its grid with values 0..200.
void write_pair(const test::TempDir& dir) {
  const Volume sphere = make_synthetic("synthetic:sphere:24");
  write_nrrd(sphere, (dir / "sphere.nrrd").string());
  Volume y(sphere.dims(), ScalarType::U8);
  auto v = y.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint8_t>((i % 24) * 200 / 23);
  write_nrrd(y, (dir / "flair.nrrd").string());
}

}  // namespace

TEST(GuiYVolume, TheEditorsSecondAxisIsTheYVolume) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  write_pair(dir);
  const auto r = test::run_gui_script(dir, "sphere.nrrd --y-volume flair.nrrd --width 1000 --height 700",
                                      "wait 3\ndump_state y.json\nsave_preset saved.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json state = read_json(dir / "y.json");
  EXPECT_EQ(state["y_axis"]["volume"], "flair.nrrd");
  EXPECT_EQ(state["y_axis"]["range"], nlohmann::json::array({0.0, 200.0}));
  const auto labels = state["axes"]["editor_2d.gradient"].get<std::vector<nlohmann::json>>();
  ASSERT_GE(labels.size(), 3u);
  for (const auto& l : labels) {
    const double v = l["value"].get<double>();
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 200.0);  // y's data values, not |grad f| per mm
  }
  EXPECT_GT(labels.back()["value"].get<double>(), 100.0);
  const nlohmann::json saved = read_json(dir / "saved.json");
  EXPECT_EQ(saved["y_axis"]["volume"], "flair.nrrd");
  EXPECT_EQ(saved["y_axis"]["range"], nlohmann::json::array({0.0, 200.0}));

  // Probing reports y along the ray (the y volume through its range: [0, 1]).
  const auto& view = state["panels"]["render_view"];
  const int cx = static_cast<int>((view[0].get<double>() + view[2].get<double>()) / 2.0);
  const int cy = static_cast<int>((view[1].get<double>() + view[3].get<double>()) / 2.0);
  const auto p = test::run_gui_script(dir, "sphere.nrrd --y-volume flair.nrrd --width 1000 --height 700",
                                      "wait 3\nprobe " + std::to_string(cx) + " " + std::to_string(cy) +
                                          "\nclassify_here first\ndump_state p.json\nquit\n");
  ASSERT_EQ(p.exit_code, 0) << p.output;
  const nlohmann::json probe = read_json(dir / "p.json")["probe"];
  ASSERT_TRUE(probe.contains("y")) << probe.dump();
  EXPECT_EQ(probe["y"].size(), probe["samples"].get<std::size_t>());
  for (const auto& y : probe["y"]) {
    EXPECT_GE(y.get<double>(), 0.0);
    EXPECT_LE(y.get<double>(), 1.0);
  }
  // Classify here places the widget at the feature's (s, y): y inside its second-axis support.
  ASSERT_FALSE(probe["first_feature_y"].is_null()) << probe.dump();
  const double feature_y = probe["first_feature_y"].get<double>();
  const nlohmann::json shape = read_json(dir / "p.json")["document"]["widgets"].back()["shape"];
  ASSERT_TRUE(shape.contains("g_lo") && shape.contains("g_hi")) << shape.dump();
  EXPECT_LE(shape["g_lo"].get<double>(), feature_y) << shape.dump();
  EXPECT_GE(shape["g_hi"].get<double>(), feature_y) << shape.dump();

  // Without a y volume the axis is the gradient magnitude, and the saved preset has no y_axis.
  const auto g = test::run_gui_script(dir, "sphere.nrrd --width 1000 --height 700",
                                      "wait 3\ndump_state g.json\nsave_preset over_g.json\nquit\n");
  ASSERT_EQ(g.exit_code, 0) << g.output;
  EXPECT_EQ(read_json(dir / "g.json")["y_axis"], "gradient_magnitude");
  EXPECT_FALSE(read_json(dir / "over_g.json").contains("y_axis"));

  // A y volume on another grid: no window, the error names the file and its dims.
  Volume other({24, 24, 20}, ScalarType::U8);
  write_nrrd(other, (dir / "other.nrrd").string());
  const auto o = test::run_gui_script(dir, "sphere.nrrd --y-volume other.nrrd", "quit\n");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.output.find("other.nrrd"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("24 x 24 x 20"), std::string::npos) << o.output;
}

// Another volume opened from the workbench drops the y volume (it lay on the old grid), and the
// document says so: a preset saved then has no y_axis, and the state dump reads g again.
TEST(GuiYVolume, OpeningAnotherVolumeDropsTheYAxisFromTheDocument) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  write_pair(dir);
  const auto r = test::run_gui_script(dir, "sphere.nrrd --y-volume flair.nrrd",
                                      "wait 2\nopen_volume synthetic:sphere:24\nwait 2\ndump_state opened.json\n"
                                      "save_preset opened_preset.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_json(dir / "opened.json")["y_axis"], "gradient_magnitude");
  EXPECT_FALSE(read_json(dir / "opened_preset.json").contains("y_axis")) << test::read_text(dir / "opened_preset.json");
}

TEST(GuiYVolume, APresetOverAYVolumeIsRefusedWithoutOneBeforeAnyWindow) {
  test::TempDir dir;
  write_pair(dir);
  const std::string text = R"({"format": "tfwb-preset", "version": 1, "name": "y", "description": "",
    "window": null, "resolution": {"entries_1d": 64, "value_bins": 64, "gradient_bins": 32}, "faux_shading": false,
    "render": {"mode": "post", "slices_per_voxel": 1.0, "shading": false, "surface_scalar": true,
               "light_direction": [0.0, 0.0, 1.0], "light_color": [1.0, 1.0, 1.0], "lighting": "none",
               "blur_angle_deg": 30.0, "phase_g": 0.0, "background": [0.0, 0.0, 0.0, 1.0], "iso_value": 0.5},
    "channels": {"color": [], "opacity": [], "indirect": [], "shading": []}, "widgets": [], "paint": null,
    "y_axis": {"volume": "flair.nrrd", "range": [0, 200]}})";
  test::write_text(dir / "y.json", text);
  const std::string gui = "cd " + test::quoted(dir.path()) + " && DISPLAY= WAYLAND_DISPLAY= " + test::tfwb_exe() + " gui ";
  const auto r = test::run_command(gui + "sphere.nrrd --preset y.json 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("y.json"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("/y_axis"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--y-volume"), std::string::npos) << r.output;
}

}  // namespace tfwb
