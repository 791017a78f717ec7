// tfwb render --filter and --reference / --error-vs-reference analytic: the summary says the
// filter and where the gradients came from, the B-spline frame of Marschner-Lobb is nearer the
// analytic field's image than the trilinear one, a preset's filter is used unless --filter says
// otherwise, and wrong words (or an analytic field a file does not have) are refused writing nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/image/image.h"
#include "render/image/image_io.h"
#include "support/refusal.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

namespace tfwb {
namespace {

std::string ml_render(const std::string& args) {
  return test::tfwb_exe() + " render synthetic:marschner-lobb --mode post --tf ramp --size 40x40 --frames 1 " + args + " 2>&1";
}

TEST(RenderFilterCli, TheBSplineFrameIsNearerTheAnalyticField) {
  const test::TempDir dir;
  double error[2] = {0.0, 0.0};
  int i = 0;
  for (const char* filter : {"trilinear", "bspline"}) {
    const auto run = test::run_command(ml_render(std::string("--shade --slices-per-voxel 2 --filter ") + filter +
                                                 " --error-vs-reference analytic -o " + test::quoted(dir / "a.png")));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    const auto rmse = test::number_after(run.output, "RMSE");
    ASSERT_TRUE(rmse) << run.output;
    error[i++] = *rmse;
    if (std::string(filter) == "bspline") {
      EXPECT_NE(run.output.find("bspline filter"), std::string::npos) << run.output;
      EXPECT_NE(run.output.find("gradients from the filter's derivative"), std::string::npos) << run.output;
    }
  }
  std::printf("  shaded, vs the analytic field: trilinear %.3g, bspline %.3g\n", error[0], error[1]);
  EXPECT_LT(error[1], 0.6 * error[0]);  // measured 0.44 at 64x64
  // The analytic image and the voxels' reference are two images.
  const auto voxels = test::run_command(ml_render("--reference --float " + test::quoted(dir / "v.pfm") + " -o " + test::quoted(dir / "v.png")));
  const auto analytic = test::run_command(
      ml_render("--reference analytic --float " + test::quoted(dir / "t.pfm") + " -o " + test::quoted(dir / "t.png")));
  ASSERT_EQ(voxels.exit_code, 0) << voxels.output;
  ASSERT_EQ(analytic.exit_code, 0) << analytic.output;
  EXPECT_NE(analytic.output.find("analytic field"), std::string::npos) << analytic.output;
  EXPECT_GT(compare_images(read_pfm(dir / "v.pfm"), read_pfm(dir / "t.pfm")).rmse, 1e-3);
}

// A turntable of the analytic field's images: each frame integrates the field itself.
TEST(RenderFilterCli, ATurntableOfTheAnalyticField) {
  const test::TempDir dir;
  const auto run = test::run_command(test::tfwb_exe() + " render synthetic:sphere:16 --tf ramp --size 16x16 --reference analytic"
                                     " --turntable 2 -o " + test::quoted(dir / "t%d.png") + " 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "t0.png")) << run.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "t1.png")) << run.output;
}

TEST(RenderFilterCli, APresetsFilterIsUsedUnlessTheCommandLineSaysOtherwise) {
  const test::TempDir dir;
  Preset preset{"filter", "a preset asking for Catmull-Rom", TfDocument{}};
  preset.document.render.mode = RenderMode::Post;
  preset.document.render.filter = ReconstructionFilter::CatmullRom;
  save_preset(dir / "p.json", preset);
  const std::string base = test::tfwb_exe() + " render synthetic:marschner-lobb:20 --size 24x24 --preset " +
                           test::quoted(dir / "p.json") + " -o " + test::quoted(dir / "a.png");
  const auto from_preset = test::run_command(base + " 2>&1");
  ASSERT_EQ(from_preset.exit_code, 0) << from_preset.output;
  EXPECT_NE(from_preset.output.find("catmull-rom filter"), std::string::npos) << from_preset.output;
  const auto overridden = test::run_command(base + " --filter trilinear 2>&1");
  ASSERT_EQ(overridden.exit_code, 0) << overridden.output;
  EXPECT_EQ(overridden.output.find("filter"), std::string::npos) << overridden.output;
}

TEST(RenderFilterCli, WrongWordsAndMissingFieldsAreRefused) {
  const test::TempDir dir;
  test::expect_refused(ml_render("--filter sinc -o " + test::quoted(dir / "a.png")),
                       "--filter expects trilinear, bspline, catmull-rom, got 'sinc'", dir / "a.png");
  test::expect_refused(ml_render("--reference truth -o " + test::quoted(dir / "b.png")),
                       "--reference and --error-vs-reference take voxels or analytic, got 'truth'", dir / "b.png");
  // A file has no analytic field.
  const auto convert = test::run_command(test::tfwb_exe() + " convert synthetic:sphere:12 " + test::quoted(dir / "s.nrrd") + " 2>&1");
  ASSERT_EQ(convert.exit_code, 0) << convert.output;
  test::expect_refused(test::tfwb_exe() + " render " + test::quoted(dir / "s.nrrd") + " --tf ramp --size 16x16 --reference analytic -o " +
                           test::quoted(dir / "c.png") + " 2>&1",
                       "only synthetic volumes", dir / "c.png");
}

}  // namespace
}  // namespace tfwb
