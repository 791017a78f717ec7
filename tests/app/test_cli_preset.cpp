// `tfwb preset validate | convert | bake` end to end: exit codes, messages with their positions,
// output files written only on success, and the baked tables matching the rasterizer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "support/test_support.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

using namespace tfwb;
using nlohmann::json;

namespace {

using test::read_text;
using test::write_text;

// The path in single quotes for the shell (appended piecewise: GCC 12 warns falsely about
// "'" + std::string&& under -Wrestrict).
std::string q(const std::filesystem::path& p) {
  std::string quoted(1, '\'');
  quoted += p.string();
  quoted += '\'';
  return quoted;
}

test::CommandResult run_tfwb(const std::string& args) { return test::run_command(test::tfwb_exe() + " " + args); }

std::filesystem::path shipped(const char* name) {
  return std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / name;
}

const char* kTwoParaViewPresets = R"([
  {"Name": "First", "ColorSpace": "RGB", "RGBPoints": [0, 0, 0, 0, 100, 1, 1, 1],
   "Points": [0, 0, 0.5, 0, 100, 0.5, 0.5, 0]},
  {"Name": "Second", "ColorSpace": "Lab", "RGBPoints": [0, 0, 0, 1, 50, 1, 0, 0],
   "Points": [0, 0, 0.5, 0, 50, 1, 0.5, 0]}
])";

}  // namespace

TEST(CliPreset, HelpForEverySubcommand) {
  for (const char* sub : {"", " validate", " convert", " bake"}) {
    const auto r = run_tfwb(std::string("preset") + sub + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub << r.output;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << sub;
  }
  EXPECT_NE(run_tfwb("preset convert --help").output.find("--rescale"), std::string::npos);
  EXPECT_NE(run_tfwb("preset bake --help").output.find("--csv"), std::string::npos);
  EXPECT_NE(run_tfwb("preset").exit_code, 0);  // a subcommand is required
}

TEST(CliPreset, ValidateSummarizesAValidPreset) {
  const auto r = run_tfwb("preset validate " + q(shipped("nucleon_boundaries.json")));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("valid tfwb preset"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3 triangle"), std::string::npos) << r.output;
}

TEST(CliPreset, ValidateNamesTheFaultAndFails) {
  test::TempDir dir;
  json j = json::parse(read_text(shipped("nucleon_boundaries.json")));
  j["widgets"][1]["style"]["opacity"] = 2;
  write_text(dir / "bad.json", j.dump());
  auto r = run_tfwb("preset validate " + q(dir / "bad.json"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("/widgets/1/style/opacity"), std::string::npos) << r.output;
  write_text(dir / "broken.json", "{\n  \"format\": \"tfwb-preset\",\n  \"version\": 1,\n}\n");
  r = run_tfwb("preset validate " + q(dir / "broken.json"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("line 4, column 1"), std::string::npos) << r.output;
  r = run_tfwb("preset validate " + q(dir / "missing.json"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("missing.json"), std::string::npos) << r.output;
}

TEST(CliPreset, ValidateAParaViewFileListsItsPresets) {
  test::TempDir dir;
  write_text(dir / "pv.json", kTwoParaViewPresets);
  const auto r = run_tfwb("preset validate " + q(dir / "pv.json"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 presets"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("'Second'"), std::string::npos) << r.output;
}

TEST(CliPreset, ConvertToParaViewSaysWhatIsLost) {
  test::TempDir dir;
  const auto out = dir / "pv.json";
  const auto r = run_tfwb("preset convert " + q(shipped("mri_brain_t1.json")) + " " + q(out));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("not carried over"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2D widget"), std::string::npos) << r.output;
  const json j = json::parse(read_text(out));
  ASSERT_TRUE(j.is_array());
  EXPECT_EQ(j[0]["ColorSpace"], "RGB");
  EXPECT_TRUE(j[0].contains("Comment"));
  EXPECT_EQ(j[0]["RGBPoints"].size() % 4, 0u);
}

TEST(CliPreset, ConvertFromParaViewByNameAndSaysWhich) {
  test::TempDir dir;
  write_text(dir / "pv.json", kTwoParaViewPresets);
  const auto out = dir / "second.json";
  const auto r = run_tfwb("preset convert " + q(dir / "pv.json") + " " + q(out) + " --name Second");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("'Second' (2 of 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("Lab colour interpolation"), std::string::npos) << r.output;
  const Preset p = load_preset(out);
  EXPECT_EQ(p.name, "Second");
  EXPECT_EQ(p.document.window->hi, 50.0);
  // Without --name: the first.
  const auto r2 = run_tfwb("preset convert " + q(dir / "pv.json") + " " + q(dir / "first.json"));
  EXPECT_EQ(r2.exit_code, 0) << r2.output;
  EXPECT_NE(r2.output.find("'First' (1 of 2"), std::string::npos) << r2.output;
}

TEST(CliPreset, ConvertWithAWindowRescaleAndVolume) {
  test::TempDir dir;
  write_text(dir / "pv.json", kTwoParaViewPresets);
  const auto r = run_tfwb("preset convert " + q(dir / "pv.json") + " " + q(dir / "w.json") +
                      " --window=-1000,3000 --rescale --volume synthetic:phantom:16");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const Preset p = load_preset(dir / "w.json");
  EXPECT_EQ(p.document.window->lo, -1000.0);
  EXPECT_EQ(p.document.channels.color.back().s, 1.0);  // stretched over the whole window
  EXPECT_NE(run_tfwb("preset convert " + q(dir / "pv.json") + " " + q(dir / "x.json") + " --window 5,1").exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.json"));
}

TEST(CliPreset, AFailedConvertWritesNothing) {
  test::TempDir dir;
  write_text(dir / "pv.json", kTwoParaViewPresets);
  write_text(dir / "out.json", "old contents");
  auto r = run_tfwb("preset convert " + q(dir / "pv.json") + " " + q(dir / "out.json") + " --name Third");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("'First', 'Second'"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "out.json"), "old contents");
  write_text(dir / "cat.json", R"([{"Name": "Cat", "IndexedColors": [1, 0, 0]}])");
  r = run_tfwb("preset convert " + q(dir / "cat.json") + " " + q(dir / "out.json"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("categorical"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "out.json"), "old contents");
  write_text(dir / "other.json", R"({"hello": "world"})");
  r = run_tfwb("preset convert " + q(dir / "other.json") + " " + q(dir / "out.json"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("neither a tfwb preset"), std::string::npos) << r.output;
  EXPECT_EQ(read_text(dir / "out.json"), "old contents");
}

TEST(CliPreset, ConvertRoundTripThroughParaViewKeepsThe1DTable) {
  test::TempDir dir;
  const auto src = shipped("engine_block.json");
  ASSERT_EQ(run_tfwb("preset convert " + q(src) + " " + q(dir / "pv.json")).exit_code, 0);
  ASSERT_EQ(run_tfwb("preset convert " + q(dir / "pv.json") + " " + q(dir / "back.json")).exit_code, 0);
  const TfTable1D a = rasterize_1d(load_preset(src).document), b = rasterize_1d(load_preset(dir / "back.json").document);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_NEAR(a.entries[i].alpha, b.entries[i].alpha, 1e-6) << i;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(a.entries[i].color[c], b.entries[i].color[c], 1e-6) << i;
  }
}

TEST(CliPreset, BakeWritesTheTablesAsImageAndCsv) {
  test::TempDir dir;
  const auto src = shipped("ct_head_bone_skin.json");
  const auto r = run_tfwb("preset bake " + q(src) + " -o " + q(dir / "t.png") + " --csv " + q(dir / "t.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat image = cv::imread((dir / "t.png").string());
  ASSERT_FALSE(image.empty());
  // 256 x 128 2D table at 2 pixels per entry, twice side by side with an 8 pixel gap; the 1D
  // strip (48 pixels) below after another gap.
  EXPECT_EQ(image.cols, 2 * 512 + 8);
  EXPECT_EQ(image.rows, 256 + 8 + 48);
  std::istringstream csv(read_text(dir / "t.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("table,i,j,s,value,g,red", 0), 0u);
  const Preset p = load_preset(src);
  const TfTable1D t1 = rasterize_1d(p.document);
  std::size_t rows_1d = 0, rows_2d = 0;
  while (std::getline(csv, line)) {
    if (line.rfind("1d,", 0) == 0) {
      // 1d,i,,s,value,,r,g,b,alpha,...
      std::vector<std::string> f;
      std::stringstream ls(line);
      for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
      ASSERT_GE(f.size(), 10u);
      const std::size_t i = std::stoul(f[1]);
      EXPECT_NEAR(std::stod(f[4]), 255.0 * double(i) / 255.0, 1e-6);  // data value through the window
      EXPECT_NEAR(std::stod(f[9]), t1.entries[i].alpha, 1e-7);
      ++rows_1d;
    } else if (line.rfind("2d,", 0) == 0) {
      ++rows_2d;
    }
  }
  EXPECT_EQ(rows_1d, 256u);
  EXPECT_EQ(rows_2d, 256u * 128u);
}

TEST(CliPreset, BakeFailsWithoutWritingAnything) {
  test::TempDir dir;
  auto r = run_tfwb("preset bake " + q(shipped("engine_block.json")) + " -o " + q(dir / "t.jpg"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "t.jpg"));
  write_text(dir / "bad.json", "[1, 2");
  r = run_tfwb("preset bake " + q(dir / "bad.json") + " -o " + q(dir / "t.png") + " --csv " + q(dir / "t.csv"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir / "t.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "t.csv"));
  r = run_tfwb("preset bake " + q(shipped("engine_block.json")));  // -o is required
  EXPECT_NE(r.exit_code, 0);
}

TEST(CliPreset, ShippedPresetsLoadWithTheirDatasets) {
  TFWB_REQUIRE_SHARED_DATA();
  const auto data = test::shared_data_dir();
  const std::pair<const char*, std::filesystem::path> pairs[] = {
      {"ct_head_bone_skin.json", data / "ct_pitch_head" / "CT_pitch.nii.gz"},
      {"engine_block.json", data / "engine" / "engine.nii.gz"},
      {"nucleon_boundaries.json", data / "nucleon" / "nucleon.nrrd"},
      {"mri_brain_t1.json", data / "avg152T1" / "avg152T1_RL_nifti.nii.gz"},
      {"fuel_injection.json", data / "fuel" / "fuel.nii.gz"},
  };
  test::TempDir dir;
  for (const auto& [preset, volume] : pairs) {
    const auto r = run_tfwb("preset bake " + q(shipped(preset)) + " --volume " + q(volume) + " -o " + q(dir / "t.png"));
    EXPECT_EQ(r.exit_code, 0) << preset << ": " << r.output;
  }
}
