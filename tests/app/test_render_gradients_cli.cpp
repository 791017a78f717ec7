// tfwb render --gradients: texture, shader or auto; the summary says which was used, the two
// images agree to the shader's documented difference, and a wrong word is refused writing nothing.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "render/image/image.h"
#include "render/image/image_io.h"
#include "support/refusal.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

std::string shaded_render(const std::string& args) {
  return test::tfwb_exe() + " render synthetic:phantom:40 --mode post --shade --tf ramp --size 64x56 " + args + " 2>&1";
}

TEST(RenderGradientsCli, TheSourceIsChosenAndReported) {
  const test::TempDir dir;
  const auto automatic = test::run_command(shaded_render("-o " + test::quoted(dir / "a.png") + " --float " + test::quoted(dir / "a.pfm")));
  ASSERT_EQ(automatic.exit_code, 0) << automatic.output;
  EXPECT_NE(automatic.output.find("gradients from a texture"), std::string::npos) << automatic.output;  // 40^3: auto's texture
  const auto shader = test::run_command(
      shaded_render("--gradients shader -o " + test::quoted(dir / "b.png") + " --float " + test::quoted(dir / "b.pfm")));
  ASSERT_EQ(shader.exit_code, 0) << shader.output;
  EXPECT_NE(shader.output.find("gradients computed in the shader"), std::string::npos) << shader.output;
  const RgbaImage a = read_pfm(dir / "a.pfm"), b = read_pfm(dir / "b.pfm");
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  EXPECT_GT(*std::max_element(a.pixels.begin(), a.pixels.end()), 0.1f);
  const ImageError e = compare_images(a, b);
  EXPECT_GT(e.rmse, 0.0);
  EXPECT_LT(e.rmse, 8e-3);  // the phantom's sharp shells: measured 4.5e-3 over RGB, max 0.057
  EXPECT_LT(e.max_abs, 0.1);
  // Unshaded 1D frames read no gradients: nothing to report.
  const auto unshaded = test::run_command(test::tfwb_exe() + " render synthetic:phantom:40 --tf ramp --size 32x32 -o " +
                                          test::quoted(dir / "c.png") + " 2>&1");
  ASSERT_EQ(unshaded.exit_code, 0) << unshaded.output;
  EXPECT_EQ(unshaded.output.find("gradients"), std::string::npos) << unshaded.output;
}

TEST(RenderGradientsCli, TheReferenceFollowsTheSource) {
  const test::TempDir dir;
  const auto run = test::run_command(shaded_render("--gradients shader --error-vs-reference --reference-step 0.25 --frames 1 -o " +
                                                   test::quoted(dir / "a.png")));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto rmse = test::number_after(run.output, "RMSE");
  ASSERT_TRUE(rmse) << run.output;
  EXPECT_LT(*rmse, 2e-3) << run.output;
}

TEST(RenderGradientsCli, AWrongWordIsRefused) {
  const test::TempDir dir;
  test::expect_refused(shaded_render("--gradients sometimes -o " + test::quoted(dir / "a.png")),
                       "--gradients expects auto, texture, shader, got 'sometimes'", dir / "a.png");
  test::expect_refused(shaded_render("--gradients Shader -o " + test::quoted(dir / "b.png")), "got 'Shader'", dir / "b.png");
}

}  // namespace
}  // namespace tfwb
