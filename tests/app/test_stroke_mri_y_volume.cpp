// The multivariate pair of ../shared/data/stroke_mri (T1 as s, FLAIR as y, co-registered): both
// load on one grid, their joint histogram is not separable (high FLAIR is twice as common at mid
// T1, the injury and white-matter hyperintensities, as at the white matter's high T1), and the
// docs' preset picking high FLAIR at mid T1 draws it within the reference bound. Skips without the
// shared data.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "classify/analysis/volume_analysis.h"
#include "classify/analysis/y_axis.h"
#include "classify/io/volume_io.h"
#include "render/image/image_io.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

struct StrokePair {
  std::filesystem::path t1, flair;
  bool found() const { return std::filesystem::exists(t1) && std::filesystem::exists(flair); }
};

StrokePair stroke_pair() {
  const std::filesystem::path dir = test::shared_data_dir() / "stroke_mri";
  return {dir / "T1.nii.gz", dir / "FLAIR.nii.gz"};
}

}  // namespace

TEST(StrokeMriYVolume, TheJointHistogramIsNotSeparable) {
  TFWB_REQUIRE_SHARED_DATA();
  const StrokePair files = stroke_pair();
  if (!files.found()) GTEST_SKIP() << files.t1 << " or " << files.flair << " not found";
  VolumeAnalysis analysis(load_volume(files.t1.string()));
  auto flair = std::make_shared<const Volume>(load_volume(files.flair.string()));
  EXPECT_EQ(flair->dims(), (Dims{124, 160, 140}));
  EXPECT_EQ(flair->dims(), analysis.volume().dims());
  EXPECT_NO_THROW(check_y_volume_grid(analysis.volume(), *flair, files.flair.string()));
  analysis.set_y_volume(flair);
  const Histogram2D& h = analysis.joint_histogram({.value_bins = 64, .gradient_bins = 64});
  EXPECT_EQ(h.total(), analysis.volume().voxel_count());
  // Brain voxels (not the background bin) by T1 range: mid T1 [60, 130), high T1 >= 160; high
  // FLAIR: y bins from 150 up (FLAIR's range is 0..255).
  double mid = 0.0, mid_high_flair = 0.0, high = 0.0, high_high_flair = 0.0;
  const double t1_width = (h.window.hi - h.window.lo) / 64.0, y_width = (h.y_range->hi - h.y_range->lo) / 64.0;
  for (std::size_t j = 0; j < 64; ++j)
    for (std::size_t i = 0; i < 64; ++i) {
      if (i == 0 && j == 0) continue;
      const double t1 = h.window.lo + (static_cast<double>(i) + 0.5) * t1_width;
      const double y = h.y_range->lo + (static_cast<double>(j) + 0.5) * y_width;
      const double n = h.count(i, j);
      if (t1 >= 60.0 && t1 < 130.0) (y >= 150.0 ? mid_high_flair : mid) += n;
      if (t1 >= 160.0) (y >= 150.0 ? high_high_flair : high) += n;
    }
  mid += mid_high_flair;
  high += high_high_flair;
  std::printf("  high FLAIR: %.0f of %.0f mid-T1 voxels, %.0f of %.0f high-T1 voxels\n", mid_high_flair, mid,
              high_high_flair, high);
  EXPECT_GT(mid_high_flair, 20000.0);  // the lesion region has counts (measured 40338)
  // Separable (independent) values would give both T1 ranges the same share of high FLAIR;
  // measured 9.3 % and 4.4 %.
  EXPECT_GT(mid_high_flair / mid, 1.5 * (high_high_flair / high));
}

TEST(StrokeMriYVolume, TheLesionPresetDrawsHighFlairAndConvergesToTheReference) {
  TFWB_REQUIRE_SHARED_DATA();
  const StrokePair files = stroke_pair();
  if (!files.found()) GTEST_SKIP() << files.t1 << " or " << files.flair << " not found";
  test::TempDir dir;
  const std::string preset = std::string(TFWB_SOURCE_DIR) + "/docs/images/multivariate/stroke_lesion.json";
  const std::string base = test::tfwb_exe() + " render " + files.t1.string() + " --preset " + preset +
                           " --size 48x48 --elevation 90 --frames 1";
  // The red lesion box's excess of red over blue (the grey context box has none).
  const auto red_excess = [&](const std::string& y, const std::string& extra, double* rmse) {
    const auto r = test::run_command(base + " --y-volume " + y + " " + extra + " -o " + (dir / "y.png").string() +
                                     " --float " + (dir / "y.pfm").string() + " 2>&1");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    if (rmse) {
      const auto e = test::number_after(r.output, "RMSE ");
      EXPECT_TRUE(e) << r.output;
      *rmse = e.value_or(1.0);
    }
    const RgbaImage image = read_pfm(dir / "y.pfm");
    double excess = 0.0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) excess += image.pixels[i] - image.pixels[i + 2];
    return excess;
  };
  double rmse1 = 0.0, rmse2 = 0.0;
  const double flair = red_excess(files.flair.string(), "--error-vs-reference", &rmse1);
  red_excess(files.flair.string(), "--error-vs-reference --slices-per-voxel 2", &rmse2);
  std::printf("  RMSE against the reference: %.3g at 1 slice per voxel, %.3g at 2\n", rmse1, rmse2);
  // Noisy real data at its voxel spacing: measured 1.6e-2 and 5.7e-3.
  EXPECT_LT(rmse2, 1e-2);
  EXPECT_LT(rmse2, 0.5 * rmse1);
  // T1 as its own y puts no voxel at mid s and high y: the lesion box stays empty.
  const double t1_as_y = red_excess(files.t1.string(), "", nullptr);
  std::printf("  red over blue: %.1f with FLAIR as y, %.1f with T1 as y\n", flair, t1_as_y);
  EXPECT_GT(flair, 20.0);
  EXPECT_GT(flair, 5.0 * t1_as_y);
  const auto refused = test::run_command(base + " -o " + (dir / "n.png").string() + " 2>&1");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("FLAIR.nii.gz over [0, 255]"), std::string::npos) << refused.output;
}

}  // namespace tfwb
