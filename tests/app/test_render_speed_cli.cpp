// tfwb render's speed options: --skipping, --early-termination and --samples-per-slab change
// how a frame is drawn, say so in the report, and leave the image as their contracts say.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "render/image/image_io.h"
#include "support/refusal.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

// synthetic:phantom with the phantom's 2D preset: most bricks hold no feature.
std::string phantom_render(const std::string& args) {
  const std::string preset = (std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / "phantom_head.json").string();
  return test::tfwb_exe() + " render synthetic:phantom:64 --preset " + preset + " --size 64x56 " + args + " 2>&1";
}

// The largest value of the PFM at `a` and the largest difference between it and the one at `b`.
struct PfmComparison {
  double peak = 0.0, max_difference = 0.0;
};
PfmComparison compare_pfms(const std::filesystem::path& a_path, const std::filesystem::path& b_path) {
  const RgbaImage a = read_pfm(a_path), b = read_pfm(b_path);
  EXPECT_EQ(a.pixels.size(), b.pixels.size());
  PfmComparison c;
  for (std::size_t i = 0; i < std::min(a.pixels.size(), b.pixels.size()); ++i) {
    c.peak = std::max(c.peak, double(a.pixels[i]));
    c.max_difference = std::max(c.max_difference, double(std::abs(a.pixels[i] - b.pixels[i])));
  }
  return c;
}

TEST(RenderSpeedCli, SkippingIsReportedAndLeavesTheImageAlone) {
  const test::TempDir dir;
  const auto off = test::run_command(phantom_render("--skipping off -o " + (dir / "off.png").string() + " --float " +
                                                    (dir / "off.pfm").string()));
  ASSERT_EQ(off.exit_code, 0) << off.output;
  EXPECT_EQ(off.output.find("empty space skipped"), std::string::npos) << off.output;
  const auto on = test::run_command(phantom_render("--skipping on -o " + (dir / "on.png").string() + " --float " +
                                                   (dir / "on.pfm").string()));
  ASSERT_EQ(on.exit_code, 0) << on.output;
  EXPECT_NE(on.output.find("empty space skipped"), std::string::npos) << on.output;
  const auto visible = test::number_after(on.output, "visible bricks");
  ASSERT_TRUE(visible) << on.output;
  EXPECT_GT(*visible, 0.0);
  EXPECT_LT(*visible, 90.0);
  const PfmComparison c = compare_pfms(dir / "off.pfm", dir / "on.pfm");
  EXPECT_GT(c.peak, 0.1);
  EXPECT_LT(c.max_difference, 2e-5);
}

TEST(RenderSpeedCli, EarlyTerminationIsReportedAndStaysWithinItsBound) {
  const test::TempDir dir;
  const auto plain = test::run_command(phantom_render("-o " + (dir / "a.png").string() + " --float " + (dir / "a.pfm").string()));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  const auto early = test::run_command(phantom_render("--early-termination -o " + (dir / "b.png").string() + " --float " +
                                                      (dir / "b.pfm").string()));
  ASSERT_EQ(early.exit_code, 0) << early.output;
  EXPECT_NE(early.output.find("early ray termination"), std::string::npos) << early.output;
  EXPECT_LE(compare_pfms(dir / "a.pfm", dir / "b.pfm").max_difference, 0.01 + 1e-5);
}

// Interior post slabs of a 1D TF read their opacity from a corrected table: at 1 slice per
// voxel (D = l0) its nearest entry, on a grid finer than the preset's 256 entries; at 4 per
// voxel, where the nearest read's tolerance has fallen 64-fold, interpolated on a coarser one;
// not for a 2D TF.
TEST(RenderSpeedCli, TheCorrectedTfTableIsReported) {
  const test::TempDir dir;
  const std::string one_d = (std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / "phantom_head_1d.json").string();
  const auto render = [&](const std::string& preset, double rate) {
    const auto r = test::run_command(test::tfwb_exe() + " render synthetic:phantom:64 --preset " + preset +
                                     " --mode post --no-shade --skipping on --size 64x56 --slices-per-voxel " + std::to_string(rate) +
                                     " -o " + (dir / "a.png").string() + " 2>&1");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return r.output;
  };
  const std::string unit = render(one_d, 1.0);
  const auto nearest = test::number_after(unit, "corrected TF table of");
  ASSERT_TRUE(nearest) << unit;
  EXPECT_GT(*nearest, 256.0);
  EXPECT_NE(unit.find("entries (nearest)"), std::string::npos) << unit;
  const std::string thin = render(one_d, 4.0);
  const auto interpolated = test::number_after(thin, "corrected TF table of");
  ASSERT_TRUE(interpolated) << thin;
  EXPECT_LT(*interpolated, *nearest);
  EXPECT_NE(thin.find("entries (interpolated)"), std::string::npos) << thin;
  const std::string two_d = (std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / "phantom_head.json").string();
  EXPECT_FALSE(test::number_after(render(two_d, 2.0), "corrected TF table of"));
}

// --preint-source: a 2D TF's slabs from its integrals by default, from a table when asked, the
// same image to the methods' difference; a wrong word is refused and writes nothing.
TEST(RenderSpeedCli, ThePreintSourceIsChosenAndReported) {
  const test::TempDir dir;
  const auto integrals = test::run_command(phantom_render("-o " + (dir / "a.png").string() + " --float " + (dir / "a.pfm").string()));
  ASSERT_EQ(integrals.exit_code, 0) << integrals.output;
  EXPECT_NE(integrals.output.find("slabs from the TF's integrals"), std::string::npos) << integrals.output;
  const auto table = test::run_command(phantom_render("--preint-source table -o " + (dir / "b.png").string() + " --float " +
                                                      (dir / "b.pfm").string()));
  ASSERT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("slabs from a table"), std::string::npos) << table.output;
  const PfmComparison c = compare_pfms(dir / "a.pfm", dir / "b.pfm");
  EXPECT_GT(c.peak, 0.1);
  EXPECT_LT(c.max_difference, 0.02);
  test::expect_refused(phantom_render("--preint-source sometimes -o " + (dir / "c.png").string()), "--preint-source",
                       dir / "c.png");
}

// --samples-per-slab M (the preset's preint shaded): the samples of --slices-per-voxel four to a
// slice give the image of one slice per sample (to float rounding) from a quarter of the slices,
// and say so; auto chooses a count (the phantom's 64^3 at 2 per voxel: 8).
TEST(RenderSpeedCli, SamplesPerSlabAreReportedAndSampleAsTheFinerSlicesWould) {
  const test::TempDir dir;
  const auto fine = test::run_command(phantom_render("--slices-per-voxel 2 --samples-per-slab 1 -o " +
                                                     (dir / "a.png").string() + " --float " + (dir / "a.pfm").string()));
  ASSERT_EQ(fine.exit_code, 0) << fine.output;
  EXPECT_EQ(fine.output.find("samples"), std::string::npos) << fine.output;
  const auto grouped = test::run_command(phantom_render("--slices-per-voxel 2 --samples-per-slab 4 -o " +
                                                        (dir / "b.png").string() + " --float " + (dir / "b.pfm").string()));
  ASSERT_EQ(grouped.exit_code, 0) << grouped.output;
  EXPECT_NE(grouped.output.find("slices of 4 samples"), std::string::npos) << grouped.output;
  // The preset's TF is 2D: its slabs come from the TF's integrals (scene/document_scene.h).
  const char* source = "slabs from the TF's integrals,";
  const auto slices_fine = test::number_after(fine.output, source), slices_grouped = test::number_after(grouped.output, source);
  ASSERT_TRUE(slices_fine && slices_grouped) << fine.output << grouped.output;
  EXPECT_NEAR(*slices_grouped, *slices_fine / 4, 1.0);
  const PfmComparison c = compare_pfms(dir / "a.pfm", dir / "b.pfm");
  EXPECT_GT(c.peak, 0.1);
  EXPECT_LT(c.max_difference, 1e-4);
  const auto automatic = test::run_command(phantom_render("--slices-per-voxel 2 -o " + (dir / "c.png").string()));
  ASSERT_EQ(automatic.exit_code, 0) << automatic.output;
  EXPECT_NE(automatic.output.find("slices of 8 samples"), std::string::npos) << automatic.output;
  for (const char* bad : {"9", "0", "four", "2x"})
    test::expect_refused(phantom_render(std::string("--samples-per-slab ") + bad + " -o " + (dir / "d.png").string()),
                         "--samples-per-slab expects auto or 1 to 8", dir / "d.png");
}

TEST(RenderSpeedCli, ABadSkippingValueIsRefused) {
  const test::TempDir dir;
  test::expect_refused(phantom_render("--skipping sometimes -o " + (dir / "a.png").string()), "--skipping", dir / "a.png");
}

}  // namespace
}  // namespace tfwb
