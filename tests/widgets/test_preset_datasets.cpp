// The shipped presets against their datasets: each one's opacity sits where that dataset's 2D
// histogram has the structures it is meant to show (and is zero where it is meant to be clear).
// Needs ../shared/data; skips without it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "classify/analysis/volume_analysis.h"
#include "classify/io/volume_io.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

using namespace tfwb;

namespace {

// In the s range, among the gradient bins in [g_lo, g_hi): the most populated cell of the 2D
// histogram, and the preset's opacity there.
struct Check {
  const char* what;
  double s_lo, s_hi, g_lo, g_hi;
  double alpha_min, alpha_max;
};

struct Case {
  const char* preset;
  const char* volume;  // under the shared data folder, or a synthetic volume
  std::vector<Check> checks;
};

constexpr double kLowG = 0.1;  // material interiors: g below this

void check_case(const Case& c) {
  SCOPED_TRACE(c.preset);
  const Preset p = load_preset(std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / c.preset);
  const std::string volume = c.volume;
  VolumeAnalysis analysis(
      load_volume(volume.starts_with("synthetic:") ? volume : (test::shared_data_dir() / volume).string()));
  Histogram2DParams params;
  params.value_bins = 256;
  params.gradient_bins = 128;
  params.window = p.document.window;
  const Histogram2D& h = analysis.histogram_2d(params);
  const TfTable2D table = rasterize_2d(p.document, 256, 128);
  for (const Check& k : c.checks) {
    double best = -1.0, best_s = 0.0, best_g = 0.0;
    for (std::size_t j = 0; j < h.gradient_bins; ++j)
      for (std::size_t i = 0; i < h.value_bins; ++i) {
        const double s = (i + 0.5) / h.value_bins, g = (j + 0.5) / h.gradient_bins;
        if (s < k.s_lo || s > k.s_hi || g < k.g_lo || g >= k.g_hi) continue;
        if (h.count(i, j) > best) best = h.count(i, j), best_s = s, best_g = g;
      }
    ASSERT_GT(best, 0.0) << k.what << ": no voxels there";
    const double alpha = table.lookup(best_s, best_g).alpha;
    EXPECT_GE(alpha, k.alpha_min) << k.what << " at s = " << best_s << ", g = " << best_g << " (" << best << " voxels)";
    EXPECT_LE(alpha, k.alpha_max) << k.what << " at s = " << best_s << ", g = " << best_g << " (" << best << " voxels)";
  }
}

}  // namespace

TEST(ShippedPresetsOnTheirData, CtHeadBoneAndSkin) {
  TFWB_REQUIRE_SHARED_DATA();
  check_case({"ct_head_bone_skin.json",
              "ct_pitch_head/CT_pitch.nii.gz",
              {{"air", 0.0, 0.02, 0.0, kLowG, 0.0, 0.0},
               {"soft-tissue interior", 0.55, 0.7, 0.0, kLowG, 0.0, 0.02},
               {"bone interior", 0.85, 1.0, 0.0, kLowG, 0.5, 1.0},
               {"air/tissue boundary (skin)", 0.22, 0.42, 0.2, 1.0, 0.2, 0.5}}});
}

TEST(ShippedPresetsOnTheirData, PhantomHead) {
  check_case({"phantom_head.json",
              "synthetic:phantom",
              {{"air", 0.0, 0.02, 0.0, kLowG, 0.0, 0.0},
               {"soft-tissue interior", 0.5, 0.54, 0.0, kLowG, 0.0, 0.01},
               {"vessel interior", 0.63, 0.67, 0.0, kLowG, 0.4, 0.7},
               {"bone interior", 0.97, 1.0, 0.0, kLowG, 0.0, 0.01},
               {"air/tissue boundary (skin)", 0.2, 0.35, 0.2, 1.0, 0.05, 0.12},
               {"tissue/bone boundary (skull)", 0.7, 0.82, 0.2, 1.0, 0.15, 0.35}}});
}

TEST(ShippedPresetsOnTheirData, EngineBlock) {
  TFWB_REQUIRE_SHARED_DATA();
  check_case({"engine_block.json",
              "engine/engine.nii.gz",
              {{"air", 0.0, 0.02, 0.0, kLowG, 0.0, 0.0},
               {"casting interior", 0.45, 0.65, 0.0, kLowG, 0.01, 0.1},
               {"dense parts", 0.85, 1.0, 0.0, kLowG, 0.7, 1.0}}});
}

TEST(ShippedPresetsOnTheirData, NucleonBoundaries) {
  TFWB_REQUIRE_SHARED_DATA();
  check_case({"nucleon_boundaries.json",
              "nucleon/nucleon.nrrd",
              {{"zero background", 0.0, 0.02, 0.0, 1.0, 0.0, 0.0},
               {"flat plateau at the maxima", 0.73, 0.8, 0.0, 0.04, 0.0, 0.0},
               {"outer shell", 0.13, 0.17, 0.15, 1.0, 0.05, 0.25},
               {"middle shell", 0.43, 0.47, 0.15, 1.0, 0.05, 0.3},
               {"inner shell", 0.7, 0.74, 0.15, 1.0, 0.1, 0.6}}});
}

TEST(ShippedPresetsOnTheirData, MriWhiteMatter) {
  TFWB_REQUIRE_SHARED_DATA();
  check_case({"mri_brain_t1.json",
              "avg152T1/avg152T1_RL_nifti.nii.gz",
              {{"background", 0.0, 0.06, 0.0, 1.0, 0.0, 0.0},
               {"burned-in markers", 0.98, 1.0, 0.0, 1.0, 0.0, 0.0},
               {"white matter", 0.62, 0.8, 0.0, kLowG, 0.15, 0.35}}});
}

TEST(ShippedPresetsOnTheirData, FuelJet) {
  TFWB_REQUIRE_SHARED_DATA();
  check_case({"fuel_injection.json",
              "fuel/fuel.nii.gz",
              {{"outside the jet", 0.0, 0.02, 0.0, 1.0, 0.0, 0.0},
               {"dense core", 0.5, 1.0, 0.0, 1.0, 0.2, 0.6}}});
}
