// tfwb render --crop / --clip-plane: the options become the frame's clip region (a crop of the
// whole volume draws the unclipped image; a crop through the phantom draws less of it), and
// malformed values, empty or outside boxes, a zero normal and --export-scene are refused naming
// the option, writing nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/image/image.h"
#include "render/image/image_io.h"
#include "support/refusal.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

std::string render(const std::string& args, const std::filesystem::path& out) {
  return test::tfwb_exe() + " render synthetic:phantom:40 --preset " + std::string(TFWB_SOURCE_DIR) + "/presets/phantom_head_1d.json --size 48x48 --skipping off " + args + " -o " +
         test::quoted(out.string() + ".png") + " --float " + test::quoted(out.string() + ".pfm") + " 2>&1";
}

// The PFM holds premultiplied RGB over black: the light the image carries.
double light_sum(const RgbaImage& image) {
  double sum = 0.0;
  for (std::size_t i = 0; i < image.pixels.size(); i += 4) sum += image.pixels[i] + image.pixels[i + 1] + image.pixels[i + 2];
  return sum;
}

TEST(RenderClipCli, CropAndPlaneReachTheFrame) {
  const test::TempDir dir;
  for (const auto& [name, args] : {std::pair{"whole", ""}, std::pair{"all", "--crop 0:40,0:40,0:40"},
                                   std::pair{"half", "--crop 0:40,0:40,20:40"}, std::pair{"plane", "--clip-plane 0,0,2,0"}}) {
    const auto r = test::run_command(render(args, dir / name));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const RgbaImage whole = read_pfm(dir / "whole.pfm");
  EXPECT_EQ(compare_images(read_pfm(dir / "all.pfm"), whole).max_abs, 0.0);  // the crop is the whole box
  const double half = light_sum(read_pfm(dir / "half.pfm")), plane = light_sum(read_pfm(dir / "plane.pfm"));
  EXPECT_LT(half, 0.9 * light_sum(whole));
  EXPECT_GT(half, 0.1 * light_sum(whole));
  // z <= 0 mm from the centre: the other half of the phantom, nearly its mirror image about z = 0.
  EXPECT_NEAR(plane, half, 0.05 * half);
}

TEST(RenderClipCli, BadValuesAreRefusedNamingTheOption) {
  const test::TempDir dir;
  const auto out = dir / "x";
  const auto png = dir / "x.png";
  test::expect_refused(render("--crop 0:40,0:40", out), "--crop", png);
  test::expect_refused(render("--crop 0:40,0:40,a:40", out), "--crop", png);
  test::expect_refused(render("--crop 0:40,0:40,20:20", out), "at least one voxel", png);
  test::expect_refused(render("--crop 0:41,0:40,0:40", out), "within the volume's 40x40x40 voxels", png);
  test::expect_refused(render("--clip-plane 0,0,0,1", out), "--clip-plane", png);
  test::expect_refused(render("--clip-plane 1,0,nan,1", out), "--clip-plane", png);
  test::expect_refused(render("--clip-plane 1,0,1", out), "--clip-plane", png);
  test::expect_refused(render("--crop 0:40,0:40,20:40 --export-scene " + test::quoted(dir / "scene"), out),
                       "leave out --crop and --clip-plane", png);
}

}  // namespace
}  // namespace tfwb
