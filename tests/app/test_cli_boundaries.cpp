// `tfwb boundaries` end to end: the preset it writes is one `tfwb render --preset` reads (2D paint
// layer or 1D opacity), the printed sigma and boundary values of the phantom, the CSV of g, h and
// p, and clear refusals of bad options that leave existing files alone.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "classify/io/synthetic_volumes.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

std::string q(const std::filesystem::path& p) { return tfwb::test::quoted(p); }

test::CommandResult run_tfwb(const std::string& args) { return test::run_command(test::tfwb_exe() + " " + args + " 2>&1"); }

// The numbers after "boundary values (p crosses 0):" on that line.
std::vector<double> boundary_values(const std::string& output) {
  const std::string label = "boundary values (p crosses 0):";
  const auto at = output.find(label);
  if (at == std::string::npos) return {};
  std::istringstream line(output.substr(at + label.size(), output.find('\n', at) - at - label.size()));
  std::vector<double> values;
  for (double v; line >> v;) values.push_back(v);
  return values;
}

bool has_near(const std::vector<double>& values, double target, double tolerance) {
  for (double v : values)
    if (std::fabs(v - target) <= tolerance) return true;
  return false;
}

// A render of the phantom with the preset: exit 0 and some pixels lit.
void expect_renders(const std::filesystem::path& preset, const std::filesystem::path& png) {
  const auto r = run_tfwb("render synthetic:phantom:64 --preset " + q(preset) + " --size 96x96 -o " + q(png));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(image.empty());
  EXPECT_GT(cv::countNonZero(image), 100) << "the boundaries should show";
}

}  // namespace

TEST(CliBoundaries, PhantomPresetRendersAndNamesItsBoundaries) {
  test::TempDir dir;
  const auto preset = dir / "boundaries.json", csv = dir / "p.csv";
  const auto r = run_tfwb("boundaries synthetic:phantom:128 -o " + q(preset) + " --csv " + q(csv));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  using M = PhantomMaterials;
  const double tolerance = 0.02 * (M::bone - M::air);
  const std::vector<double> values = boundary_values(r.output);
  EXPECT_TRUE(has_near(values, 0.5 * (M::air + M::soft_tissue), tolerance)) << r.output;
  EXPECT_TRUE(has_near(values, 0.5 * (M::soft_tissue + M::bone), tolerance)) << r.output;
  const auto sigma = test::number_after(r.output, "sigma");
  ASSERT_TRUE(sigma.has_value()) << r.output;
  EXPECT_NEAR(*sigma, kPhantomBlurVoxels, 0.25 * kPhantomBlurVoxels) << r.output;  // the ellipsoids' blur is wider along their long axes

  const Preset p = load_preset(preset);
  EXPECT_EQ(p.document.paint.width, p.document.resolution.value_bins);
  EXPECT_TRUE(p.document.channels.opacity.empty());
  expect_renders(preset, dir / "render.png");

  // The CSV: one row per value bin, p defined where the gradient is, the phantom's air empty.
  std::istringstream in(test::read_text(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "value,g,h,p");
  int rows = 0, defined = 0;
  while (std::getline(in, line)) {
    ++rows;
    const auto last = line.rfind(',');
    if (last + 1 < line.size()) ++defined;
  }
  EXPECT_EQ(rows, 256);
  EXPECT_GT(defined, 100);
  EXPECT_LT(defined, 256);
}

TEST(CliBoundaries, OneDimensionalPresetHasAnOpacityChannelAndRenders) {
  test::TempDir dir;
  const auto preset = dir / "b1.json";
  const auto r = run_tfwb("boundaries synthetic:phantom:64 --1d --width 3 --height 0.2 --offset 0.5 -o " + q(preset));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("width 3 mm, height 0.2, offset 0.5 mm"), std::string::npos) << r.output;
  const Preset p = load_preset(preset);
  EXPECT_TRUE(p.document.paint.empty());
  EXPECT_GT(p.document.channels.opacity.size(), 2u);
  expect_renders(preset, dir / "render.png");
}

TEST(CliBoundaries, BadOptionsAreRefusedAndWriteNothing) {
  test::TempDir dir;
  const auto preset = dir / "kept.json";
  test::write_text(preset, "old");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases{
      {"--width -1", "--width expects the emphasis width in mm"},
      {"--width 0", "--width expects the emphasis width in mm"},
      {"--height 1.5", "--height expects the emphasis opacity"},
      {"--height 0", "--height expects the emphasis opacity"},
      {"--offset nan", "--offset"},
      {"--width abc", "--width"},
  };
  for (const Case& c : cases) {
    const auto r = run_tfwb("boundaries synthetic:phantom:32 " + c.args + " -o " + q(preset));
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
    EXPECT_EQ(test::read_text(preset), "old") << c.args;
  }
  const auto no_folder = run_tfwb("boundaries synthetic:phantom:32 -o " + q(dir / "missing" / "p.json"));
  EXPECT_NE(no_folder.exit_code, 0);
  EXPECT_NE(no_folder.output.find("missing"), std::string::npos) << no_folder.output;
  const auto no_output = run_tfwb("boundaries synthetic:phantom:32");
  EXPECT_NE(no_output.exit_code, 0);
  EXPECT_NE(no_output.output.find("--output"), std::string::npos) << no_output.output;
}

TEST(CliBoundaries, VolumeWithoutBoundariesIsRefusedNamingIt) {
  test::TempDir dir;
  const auto preset = dir / "p.json", raw = dir / "constant.raw";
  test::write_text(raw, std::string(8 * 8 * 8, 'A'));  // one value everywhere: no gradient
  const auto r = run_tfwb("boundaries " + q(raw) + " --dims 8,8,8 --type u8 -o " + q(preset));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("constant.raw"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no boundary"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(preset));
}
