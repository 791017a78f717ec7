// tfwb render VOLUME --y-volume FILE: a 2D TF whose y axis is a second volume draws where y puts
// the samples in the TF, not where g does, within the reference comparison's bound in post,
// preint and preclass; a y volume on another grid is refused naming it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "classify/io/nrrd_writer.h"
#include "classify/io/synthetic_volumes.h"
#include "render/image/image_io.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

// One soft box over every s at y (or g) in [0.6, 1]: samples whose y is low stay empty.
const char* kHighYPreset = R"({
  "format": "tfwb-preset", "version": 1, "name": "high y", "description": "a box at high y",
  "window": {"lo": 0.0, "hi": 1.0},
  "resolution": {"entries_1d": 64, "value_bins": 64, "gradient_bins": 32},
  "faux_shading": false,
  "render": {"mode": "post", "slices_per_voxel": 1.0, "shading": false, "surface_scalar": true,
             "light_direction": [0.0, 0.0, 1.0], "light_color": [1.0, 1.0, 1.0], "lighting": "none",
             "blur_angle_deg": 30.0, "phase_g": 0.0, "background": [0.0, 0.0, 0.0, 1.0], "iso_value": 0.5},
  "channels": {"color": [], "opacity": [], "indirect": [], "shading": []},
  "widgets": [{"id": 1,
               "shape": {"kind": "box", "s_lo": 0.05, "s_hi": 1.0, "g_lo": 0.6, "g_hi": 1.0, "softness": 0.2},
               "style": {"color": [1.0, 0.5, 0.2], "opacity": 0.4, "indirect": [0.1, 0.1, 0.1], "shading": 1.0,
                         "use_color_map": false}}],
  "paint": null
})";

struct Files {
  test::TempDir dir;
  std::string volume = (dir / "sphere.nrrd").string(), preset = (dir / "high_y.json").string();
  Files() {
    Volume sphere = make_synthetic("synthetic:sphere:24");
    write_nrrd(sphere, volume);
    test::write_text(preset, kHighYPreset);
  }
  // A u8 y volume on the sphere's grid over 0..200 (two corner voxels): everywhere else 150
  // (y = 0.75, inside the box) or 10 (y = 0.05, below it).
  std::string y_volume(const std::string& name, bool high, Dims dims = {24, 24, 24}) const {
    Volume y(dims, ScalarType::U8);
    auto v = y.mutable_voxels<std::uint8_t>();
    for (auto& x : v) x = high ? 150 : 10;
    v[0] = 0;
    v[1] = 200;
    const std::string path = (dir / name).string();
    write_nrrd(y, path);
    return path;
  }
  std::string render(const std::string& extra, const std::string& out) const {
    return tfwb_cmd() + " render " + volume + " --preset " + preset + " --size 40x40 -o " + (dir / (out + ".png")).string() +
           " --float " + (dir / (out + ".pfm")).string() + " " + extra + " 2>&1";
  }
  static std::string tfwb_cmd() { return test::tfwb_exe(); }
  RgbaImage image(const std::string& out) const { return read_pfm(dir / (out + ".pfm")); }
};

// The colour drawn over the preset's black background.
double colour_sum(const RgbaImage& image) {
  double sum = 0.0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    if (i % 4 != 3) sum += image.pixels[i];
  return sum;
}

}  // namespace

TEST(RenderYVolumeCli, ModesMatchTheReferenceAndTheImageFollowsY) {
  const Files f;
  const std::string high = f.y_volume("high.nrrd", true), low = f.y_volume("low.nrrd", false);
  for (const std::string mode : {"post", "preint", "preclass"}) {
    for (const std::string shading : {"", " --shade"}) {
      const auto r = test::run_command(f.render("--y-volume " + high + " --mode " + mode + shading +
                                                " --frames 1 --error-vs-reference", mode));
      ASSERT_EQ(r.exit_code, 0) << r.output;
      const auto rmse = test::number_after(r.output, "RMSE ");
      ASSERT_TRUE(rmse) << r.output;
      // Preclass interpolates classified voxels: its own floor against the true integral (seed
      // 6.2; measured 2.3e-2 unshaded, 1.6e-2 shaded, post and preint 0.8e-3 to 1.5e-3).
      EXPECT_LT(*rmse, mode == "preclass" ? 4e-2 : 5e-3) << mode << shading << ": " << r.output;
    }
  }
  ASSERT_EQ(test::run_command(f.render("--y-volume " + high, "high")).exit_code, 0);
  ASSERT_EQ(test::run_command(f.render("--y-volume " + low, "low")).exit_code, 0);
  ASSERT_EQ(test::run_command(f.render("", "over_g")).exit_code, 0);
  const double lit = colour_sum(f.image("high")), dark = colour_sum(f.image("low")), over_g = colour_sum(f.image("over_g"));
  EXPECT_GT(lit, 20.0);
  EXPECT_LT(dark, 0.02 * lit);  // y low everywhere (but a corner voxel): the box is never reached
  EXPECT_GT(compare_images(f.image("high"), f.image("over_g")).rmse, 1e-2);  // g puts the samples elsewhere
  std::printf("  colour sums: y high %.1f, y low %.2f, over g %.1f\n", lit, dark, over_g);
}

// A preset whose y_axis names a volume: refused without --y-volume (naming the preset, /y_axis
// and the volume), drawn over the preset's range with one.
TEST(RenderYVolumeCli, APresetOverAYVolumeNeedsOneAndBringsItsRange) {
  const Files f;
  const std::string high = f.y_volume("high.nrrd", true);
  const auto with_axis = [&](const std::string& name, double lo, double hi) {
    std::string text = kHighYPreset;
    text.insert(text.rfind('}'), R"(, "y_axis": {"volume": "high.nrrd", "range": [)" + std::to_string(lo) + ", " +
                                     std::to_string(hi) + "]}");
    const std::string path = (f.dir / name).string();
    test::write_text(path, text);
    return path;
  };
  const std::string same = with_axis("same.json", 0.0, 200.0), wide = with_axis("wide.json", 0.0, 1000.0);
  const auto refused = test::run_command(test::tfwb_exe() + " render " + f.volume + " --preset " + same + " -o " +
                                         (f.dir / "r.png").string() + " 2>&1");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find(same), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("/y_axis"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("high.nrrd over [0, 200]"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--y-volume"), std::string::npos) << refused.output;
  EXPECT_FALSE(std::filesystem::exists(f.dir / "r.png"));
  // [0, 200] is the y volume's own min..max: the image of the preset without the field.
  ASSERT_EQ(test::run_command(f.render("--y-volume " + high, "default_range")).exit_code, 0);
  const std::string base = test::tfwb_exe() + " render " + f.volume + " --y-volume " + high + " --size 40x40 -o " +
                           (f.dir / "x.png").string() + " --preset ";
  ASSERT_EQ(test::run_command(base + same + " --float " + (f.dir / "same.pfm").string()).exit_code, 0);
  EXPECT_EQ(compare_images(read_pfm(f.dir / "same.pfm"), f.image("default_range")).max_abs, 0.0);
  // Over [0, 1000] the y volume's 150 is y = 0.15, below the box: nothing is drawn.
  const auto r = test::run_command(base + wide + " --float " + (f.dir / "wide.pfm").string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LT(colour_sum(read_pfm(f.dir / "wide.pfm")), 0.02 * colour_sum(f.image("default_range")));
}

TEST(RenderYVolumeCli, AYVolumeOnAnotherGridIsRefusedNamingIt) {
  const Files f;
  const std::string other = f.y_volume("other.nrrd", true, {24, 24, 23});
  const auto r = test::run_command(f.render("--y-volume " + other, "x"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find(other), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("24 x 24 x 23"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(f.dir / "x.png"));
}

}  // namespace tfwb
