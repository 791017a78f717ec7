// The workbench in the volume's world space: the script's `view anterior` ... `view inferior`
// (the view's A P L R S I buttons) and the patient directions labelled at the view's edges
// (dump_state's camera.edge_labels), and the refusals of views a volume cannot have. Skips
// without xvfb-run.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "classify/io/nifti_writer.h"
#include "support/oriented_volumes.h"
#include "support/gui_script.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

using tfwb::test::quoted;

test::CommandResult run_gui(const test::TempDir& dir, const std::string& volume, const std::string& script) {
  return test::run_gui_script(dir, volume, script);
}

nlohmann::json camera_of(const test::TempDir& dir, const std::string& name) {
  return nlohmann::json::parse(test::read_text(dir / name))["camera"];
}

void expect_labels(const nlohmann::json& camera, const char* left, const char* right, const char* top, const char* bottom) {
  const nlohmann::json& l = camera["edge_labels"];
  EXPECT_EQ(l["left"], left) << camera.dump();
  EXPECT_EQ(l["right"], right) << camera.dump();
  EXPECT_EQ(l["top"], top) << camera.dump();
  EXPECT_EQ(l["bottom"], bottom) << camera.dump();
}

}  // namespace

TEST(GuiOrientation, AnatomicalViewsAndTheLabelsOfTheViewsEdges) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  write_nifti(test::oriented_volume(test::Layout::Identity, "RAS"), (dir / "ras.nii").string());
  const auto r = run_gui(dir, quoted(dir / "ras.nii"),
                         "wait 2\nview anterior\nwait 1\ndump_state anterior.json\nview superior\nwait 1\n"
                         "dump_state superior.json\nview 0 0\nwait 1\ndump_state side.json\nview inferior\nwait 1\n"
                         "dump_state inferior.json\nview anterior\nwait 1\ndrag 300 400 350 400\nwait 1\ndump_state dragged.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Anterior: the patient's right on the image's left, superior up.
  const nlohmann::json anterior = camera_of(dir, "anterior.json");
  EXPECT_TRUE(anterior["axis_view"].get<bool>());
  expect_labels(anterior, "R", "L", "S", "I");
  // Superior: looking down, anterior up, the patient's right on the image's right.
  expect_labels(camera_of(dir, "superior.json"), "L", "R", "A", "P");
  // Azimuth 0: the eye on world +x (the patient's right in RAS), anterior to the image's right.
  const nlohmann::json side = camera_of(dir, "side.json");
  EXPECT_FALSE(side["axis_view"].get<bool>());
  expect_labels(side, "P", "A", "S", "I");
  // Inferior: looking up, anterior up, the patient's right on the image's left.
  expect_labels(camera_of(dir, "inferior.json"), "R", "L", "A", "P");
  // Dragging the anterior view orbits from it: the eye at azimuth 90 and elevation 0 (world +y,
  // anterior in RAS; the camera held 30 / 20 before), turned by the 50 pixels at 0.4 degrees each
  // less the few that ImGui's drag threshold takes (measured 45 pixels: 72 degrees).
  const nlohmann::json dragged = camera_of(dir, "dragged.json");
  EXPECT_FALSE(dragged["axis_view"].get<bool>());
  EXPECT_GE(dragged["azimuth_deg"].get<double>(), 70.0) << dragged.dump();
  EXPECT_LE(dragged["azimuth_deg"].get<double>(), 74.0) << dragged.dump();
  EXPECT_NEAR(dragged["elevation_deg"].get<double>(), 0.0, 1e-6) << dragged.dump();
  expect_labels(dragged, "R", "L", "S", "I");
}

TEST(GuiOrientation, AnAnatomicalViewOfAVolumeWithoutOrientationFailsTheScript) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, "synthetic:phantom:32", "wait 1\nview anterior\nquit\n");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("view anterior needs a volume with an anatomical orientation (LPS or RAS space)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("script.txt"), std::string::npos) << r.output;
}

TEST(GuiOrientation, AViewThatIsNeitherAnglesNorAnatomicalIsRefusedBeforeTheWindowOpens) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, "synthetic:phantom:32", "view sideways\nquit\n");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("view takes AZ EL [ZOOM] or an anatomical view (anterior posterior left right superior "
                          "inferior), got 'sideways'"),
            std::string::npos)
      << r.output;
}
