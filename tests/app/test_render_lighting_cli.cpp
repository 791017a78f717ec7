// `tfwb render --lighting ...`: lit images against their reference end to end, the options,
// a preset's lighting, and clear failures for bad lighting options.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "render/image/image_io.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

using test::render_cmd;

TEST(RenderLightingCli, LitImagesRenderCloseToTheirReference) {
  test::TempDir dir;
  // The 1D ramp (a ball inside the box) and the default 2D TF (indirect attenuation half the
  // opacity; it makes the whole box translucent, up to its faces, which a light buffer four
  // times the image's 32 texels resolves), post and preint.
  const std::pair<std::string, double> cases[] = {
      {"--tf ramp --lighting shadows --light-dir 1,0,0", 6e-4},
      {"--tf ramp --lighting shadows --light-dir 0,0,-1 --mode preint --shade", 6e-4},
      {"--tf ramp --lighting translucent --blur-angle 0 --light-dir 1,1,0 --shade", 6e-4},
      {"--tf ramp --lighting shadows --light-dir 0.5,0.5,1 --light-distance 80 --light-color 1,0.8,0.6", 6e-4},
      {"--lighting translucent --blur-angle 0 --light-dir 1,0,0 --mode preint --light-buffer-scale 4", 1.5e-3},
      {"--lighting shadows --light-dir 1,0,0 --light-buffer-scale 4", 1.5e-3}};
  for (const auto& [options, bound] : cases) {
    const auto r = test::run_command(render_cmd("--size 32x32 --frames 1 --error-vs-reference --reference-step 0.25 " +
                                                options + " -o " + (dir / "a.png").string()));
    ASSERT_EQ(r.exit_code, 0) << options << ": " << r.output;
    EXPECT_NE(r.output.find(options.find("translucent") != std::string::npos ? ", translucent" : ", shadows"),
              std::string::npos)
        << r.output;
    const auto rmse = test::number_after(r.output, "RMSE ");
    ASSERT_TRUE(rmse) << r.output;
    std::printf("  %s: RMSE %.3g\n", options.c_str(), *rmse);
    EXPECT_LT(*rmse, bound) << options;
    const RgbaImage image = read_png(dir / "a.png");
    EXPECT_GT(*std::max_element(image.pixels.begin(), image.pixels.end()), 0.1f) << options << ": not black";
  }
}

TEST(RenderLightingCli, ALightMapFileShapesTheLight) {
  test::TempDir dir;
  RgbaImage map(16, 16);  // dark on the left half of the light's view
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) std::fill_n(map.pixel(x, y), 4, x < 8 ? 0.f : 1.f);
  for (int x = 0; x < 16; ++x) map.pixel(x, 0)[3] = 1.f;
  write_png(dir / "map.png", map);
  const std::string base = "--size 32x32 --view -z --lighting shadows --light-dir 0,0,1 --float ";
  ASSERT_EQ(test::run_command(render_cmd(base + (dir / "lit.pfm").string() + " -o " + (dir / "lit.png").string())).exit_code, 0);
  const auto r = test::run_command(render_cmd(base + (dir / "map.pfm").string() + " --light-map " + (dir / "map.png").string() +
                                              " -o " + (dir / "map.png.out.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The light comes from the viewer: the light's view is the eye's, so the left half goes dark.
  const RgbaImage lit = read_pfm(dir / "lit.pfm"), masked = read_pfm(dir / "map.pfm");
  EXPECT_GT(lit.at(9, 16)[0], 0.05f);
  EXPECT_LT(masked.at(9, 16)[0], 0.02f * lit.at(9, 16)[0] + 1e-4);
  EXPECT_NEAR(masked.at(23, 16)[0], lit.at(23, 16)[0], 1e-3);
}

TEST(RenderLightingCli, APresetsLightingIsDrawnAndOptionsWin) {
  test::TempDir dir;
  std::ifstream in(std::string(TFWB_SOURCE_DIR) + "/presets/engine_block.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string json = text.str();
  const auto at = json.find("\"lighting\": \"none\"");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, 18, "\"lighting\": \"shadows\"");
  std::ofstream(dir / "lit.json") << json;
  const std::string common = render_cmd("--preset " + (dir / "lit.json").string() + " --size 32x32 --slices-per-voxel 1 -o " +
                                        (dir / "a.png").string());
  const auto preset = test::run_command(common);
  ASSERT_EQ(preset.exit_code, 0) << preset.output;
  EXPECT_NE(preset.output.find("preint shaded, shadows"), std::string::npos) << preset.output;
  const auto none = test::run_command(common + " --lighting none");
  ASSERT_EQ(none.exit_code, 0) << none.output;
  EXPECT_EQ(none.output.find("shadows"), std::string::npos) << none.output;
  // A preset asking for shadows in a mode that cannot draw them renders unlit and says so.
  const auto mip = test::run_command(common + " --mode mip");
  ASSERT_EQ(mip.exit_code, 0) << mip.output;
  EXPECT_NE(mip.output.find("unlit"), std::string::npos) << mip.output;
}

TEST(RenderLightingCli, BadLightingOptionsFailWithAReasonAndWriteNothing) {
  test::TempDir dir;
  const std::string out = " -o " + (dir / "a.png").string();
  const std::pair<std::string, std::string> cases[] = {
      {"--lighting sunny", "--lighting"},
      {"--lighting shadows --light-dir 0,0,0", "--light-dir"},
      {"--lighting shadows --light-dir 1,2", "--light-dir"},
      {"--lighting shadows --light-color -1,0,0", "--light-color"},
      {"--lighting translucent --blur-angle 100", "--blur-angle"},
      {"--lighting translucent --phase-g 1.5", "--phase-g"},
      {"--lighting shadows --light-buffer-scale 0", "--light-buffer-scale"},
      {"--lighting shadows --light-distance 5", "point light"},
      {"--light-map " + (dir / "m.png").string(), "--light-map"},
      {"--lighting shadows --light-map " + (dir / "missing.png").string(), "missing.png"},
      {"--lighting shadows --mode iso", "--lighting"},
  };
  for (const auto& [bad, named] : cases) {
    const auto r = test::run_command(render_cmd(bad + out));
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.output.find(named), std::string::npos) << bad << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "a.png")) << bad;
  }
}

}  // namespace
}  // namespace tfwb
