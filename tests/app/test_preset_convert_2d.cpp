// `tfwb preset convert --to paraview` with a 2D TF: beside the colour-map JSON (the 1D part) it
// writes OUT.pvsm, a ParaView 5.11 state holding the array's colour map, opacity and
// TransferFunction2D. pvpython loads it (tests/support/paraview_state_check.py) and has, for the
// array, the boxes and 2D range that `tfwb export paraview` draws for the same preset and volume
// (measured against tfwb's reference in test_export_paraview.cpp) and the JSON's 1D functions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>
#include <pugixml.hpp>

#include "support/test_support.h"

using namespace tfwb;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kPhantomPreset = std::string(TFWB_SOURCE_DIR) + "/presets/phantom_head.json";

test::CommandResult convert(const std::string& args) {
  return test::run_command(test::tfwb_exe() + " preset convert " + args + " 2>&1");
}

// The state's Boxes property as ParaView would read it.
std::size_t box_values(const fs::path& state) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file(state.c_str())) << state;
  const pugi::xpath_node boxes = doc.select_node("//Proxy[@type='TransferFunction2D']/Property[@name='Boxes']");
  return boxes ? boxes.node().attribute("number_of_elements").as_ullong() : 0;
}

}  // namespace

TEST(PresetConvert2d, WritesTheStateBesideTheJsonWithAVolumeAndSaysWhyNotWithout) {
  test::TempDir dir;
  const auto with = convert(test::quoted(kPhantomPreset) + " " + test::quoted(dir / "ph.json") +
                            " --to paraview --volume synthetic:phantom:64");
  ASSERT_EQ(with.exit_code, 0) << with.output;
  EXPECT_NE(with.output.find("wrote ParaView state"), std::string::npos) << with.output;
  ASSERT_TRUE(fs::exists(dir / "ph.pvsm"));
  const std::size_t n = box_values(dir / "ph.pvsm");
  EXPECT_GT(n, 0u);
  EXPECT_EQ(n % 8, 0u);

  const auto without = convert(test::quoted(kPhantomPreset) + " " + test::quoted(dir / "nv.json") + " --to paraview");
  ASSERT_EQ(without.exit_code, 0) << without.output;
  EXPECT_NE(without.output.find("the 2D part needs --volume"), std::string::npos) << without.output;
  EXPECT_TRUE(fs::exists(dir / "nv.json"));
  EXPECT_FALSE(fs::exists(dir / "nv.pvsm"));

  // A 1D preset has no 2D part: no state.
  const auto one_d = convert(test::quoted(std::string(TFWB_SOURCE_DIR) + "/presets/phantom_head_1d.json") + " " +
                             test::quoted(dir / "d1.json") + " --to paraview --volume synthetic:phantom:64");
  ASSERT_EQ(one_d.exit_code, 0) << one_d.output;
  EXPECT_FALSE(fs::exists(dir / "d1.pvsm"));
}

TEST(PresetConvert2d, WritesBothOrNeither) {
  test::TempDir dir;
  fs::create_directory(dir / "taken.pvsm");  // the state cannot be written: neither is
  const auto r = convert(test::quoted(kPhantomPreset) + " " + test::quoted(dir / "taken.json") +
                         " --to paraview --volume synthetic:phantom:64");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("taken.pvsm"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "taken.json"));
  const auto named = convert(test::quoted(kPhantomPreset) + " " + test::quoted(dir / "x.pvsm") +
                             " --to paraview --volume synthetic:phantom:64");
  EXPECT_NE(named.exit_code, 0) << named.output;
  EXPECT_NE(named.output.find("name it .json"), std::string::npos) << named.output;
  EXPECT_FALSE(fs::exists(dir / "x.pvsm"));
}

TEST(PresetConvert2d, ParaViewLoadsTheStateWithTheBoxesTheExportDraws) {
  if (test::run_command("command -v pvpython >/dev/null 2>&1").exit_code != 0)
    GTEST_SKIP() << "pvpython (Debian paraview, python3-paraview) is needed";
  test::TempDir dir;
  // The phantom's spacing is 1 mm, ParaView's unit distance 1 mm: the boxes' opacities are the
  // export's (which sets the unit distance to l0) unconverted.
  const auto c = convert(test::quoted(kPhantomPreset) + " " + test::quoted(dir / "ph.json") +
                         " --to paraview --volume synthetic:phantom --array scalars");
  ASSERT_EQ(c.exit_code, 0) << c.output;
  const auto e = test::run_command(test::tfwb_exe() + " export paraview synthetic:phantom --preset " +
                                   test::quoted(kPhantomPreset) + " -o " + test::quoted(dir / "export") + " 2>&1");
  ASSERT_EQ(e.exit_code, 0) << e.output;
  const auto check = test::run_command("pvpython " + test::quoted(std::string(TFWB_SOURCE_DIR) + "/tests/support/paraview_state_check.py") +
                                       " " + test::quoted(dir / "ph.pvsm") + " scalars " + test::quoted(dir / "export") +
                                       " 2>/dev/null");
  ASSERT_EQ(check.exit_code, 0) << check.output;
  const json j = json::parse(check.output.substr(check.output.find('{')));
  EXPECT_TRUE(j["lut_uses_this_2d"].get<bool>()) << "the colour map does not point at the loaded 2D function";
  EXPECT_EQ(j["use_2d"], 1);
  EXPECT_EQ(j["output_dimensions"], json::array({256, 128}));
  const json preset = json::parse(test::read_text(dir / "ph.json"))[0];
  EXPECT_EQ(j["rgb_points"], preset["RGBPoints"]);
  EXPECT_EQ(j["opacity_points"], preset["Points"]);
  ASSERT_EQ(j["boxes"].size(), j["export_boxes"].size());
  ASSERT_GT(j["boxes"].size(), 0u);
  double worst = 0.0;  // render.py prints 9 significant digits, the state 17
  for (std::size_t i = 0; i < j["boxes"].size(); ++i) {
    const double a = j["boxes"][i], b = j["export_boxes"][i];
    worst = std::max(worst, std::abs(a - b) / std::max(std::abs(b), 1e-30));
  }
  EXPECT_LE(worst, 1e-8);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(j["range"][k].get<double>(), j["export_range"][k].get<double>(), 1e-9) << k;
}
