// `tfwb suggest` end to end: the phantom's materials and boundaries on the printed lines (s and
// Hounsfield-like units), the preset it writes (a Gaussian per material, a triangle per boundary)
// read back by `tfwb render --preset`, and clear refusals that leave existing files alone.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <string>
#include <variant>

#include "classify/io/synthetic_volumes.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

std::string q(const std::filesystem::path& p) { return tfwb::test::quoted(p); }

test::CommandResult run_tfwb(const std::string& args) { return test::run_command(test::tfwb_exe() + " " + args + " 2>&1"); }

// The value after "value" on the line that starts with `name` + ":".
std::optional<double> value_on_line(const std::string& output, const std::string& name) {
  const auto at = output.find("  " + name + ":");
  if (at == std::string::npos) return std::nullopt;
  const std::string line = output.substr(at, output.find('\n', at) - at);
  return test::number_after(line, "value");
}

}  // namespace

TEST(CliSuggest, PhantomMaterialsAndBoundariesArePrintedAndTheirPresetRenders) {
  test::TempDir dir;
  const auto preset = dir / "suggested.json";
  const auto r = run_tfwb("suggest synthetic:phantom:128 -o " + q(preset));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("4 materials:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("3 boundaries:"), std::string::npos) << r.output;
  using M = PhantomMaterials;
  const double tolerance = 0.02 * (M::bone - M::air);  // 0.02 in s
  const struct {
    const char* name;
    double value;
  } expected[] = {
      {"material 1 (s 0.00)", M::air},
      {"material 2 (s 0.52)", M::soft_tissue},
      {"material 3 (s 0.65)", M::vessel},
      {"material 4 (s 1.00)", M::bone},
      {"boundary between material 1 (s 0.00) and material 2 (s 0.52)", 0.5 * (M::air + M::soft_tissue)},
      {"boundary between material 2 (s 0.52) and material 3 (s 0.65)", 0.5 * (M::soft_tissue + M::vessel)},
      {"boundary between material 2 (s 0.52) and material 4 (s 1.00)", 0.5 * (M::soft_tissue + M::bone)},
  };
  for (const auto& e : expected) {
    const auto v = value_on_line(r.output, e.name);
    ASSERT_TRUE(v.has_value()) << e.name << "\n" << r.output;
    EXPECT_NEAR(*v, e.value, tolerance) << e.name;
  }
  EXPECT_NE(r.output.find("(background: opacity 0)"), std::string::npos) << r.output;

  const Preset p = load_preset(preset);
  std::size_t gaussians = 0, triangles = 0;
  for (const Widget& w : p.document.widgets) {
    gaussians += std::holds_alternative<Gaussian2D>(w.shape);
    triangles += std::holds_alternative<Triangle2D>(w.shape);
  }
  EXPECT_EQ(gaussians, 4u);
  EXPECT_EQ(triangles, 3u);
  EXPECT_EQ(p.document.widgets.front().style.opacity, 0.0);  // air
  EXPECT_NE(p.description.find("boundary between material 2 (s 0.52) and material 3 (s 0.65)"), std::string::npos);
  ASSERT_TRUE(p.document.window.has_value());
  EXPECT_EQ(p.document.window->lo, M::air);

  const auto png = dir / "render.png";
  const auto render = run_tfwb("render synthetic:phantom:64 --preset " + q(preset) + " --size 96x96 -o " + q(png));
  ASSERT_EQ(render.exit_code, 0) << render.output;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(image.empty());
  EXPECT_GT(cv::countNonZero(image), 100) << "the suggestion should show";
}

TEST(CliSuggest, MaxMaterialsKeepsTheMostProminentAndPrintsWithoutOutput) {
  const auto r = run_tfwb("suggest synthetic:phantom:128 --max-materials 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("2 materials:"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("wrote"), std::string::npos) << r.output;
  // Air and soft tissue: the two most prominent peaks, and the skin between them. (At 64^3 the
  // tissue outside the bone shell is under three voxels thick, so blurred that air meets bone.)
  EXPECT_NE(r.output.find("material 1 (s 0.00)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("material 2 (s 0.52)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 boundaries:"), std::string::npos) << r.output;
}

TEST(CliSuggest, BadOptionsAndUnreadableVolumesAreRefusedAndWriteNothing) {
  test::TempDir dir;
  const auto preset = dir / "kept.json";
  test::write_text(preset, "old");
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases{
      {"synthetic:phantom:32 --max-materials 0", "--max-materials expects a whole number in [1, 32], got 0"},
      {"synthetic:phantom:32 --max-materials 33", "--max-materials expects a whole number in [1, 32], got 33"},
      {"synthetic:phantom:32 --max-materials two", "--max-materials"},
      {q(dir / "no_such_volume.nrrd"), "no_such_volume.nrrd"},
      {"synthetic:phantom:32 --bogus", "--bogus"},
  };
  for (const Case& c : cases) {
    const auto r = run_tfwb("suggest " + c.args + " -o " + q(preset));
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << ": " << r.output;
    EXPECT_EQ(test::read_text(preset), "old") << c.args;
  }
  const auto no_folder = run_tfwb("suggest synthetic:phantom:32 -o " + q(dir / "missing" / "p.json"));
  EXPECT_NE(no_folder.exit_code, 0);
  EXPECT_NE(no_folder.output.find("missing"), std::string::npos) << no_folder.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
}
