// Boundaries from derivatives (Kindlmann and Durkin 1998): on a blurred sphere of known sigma the
// position function crosses 0 at the step's midpoint and sigma is estimated within 10 %; on the
// phantom the zero crossings include its air / soft tissue and soft tissue / bone boundaries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "classify/analysis/boundary_tf.h"
#include "classify/analysis/derivative_analysis.h"
#include "classify/io/synthetic_volumes.h"
#include "support/blurred_sphere.h"
#include "support/expect_error.h"

using namespace tfwb;

namespace {

double nearest(const std::vector<double>& values, double target) {
  double best = std::numeric_limits<double>::infinity();
  for (double v : values)
    if (std::fabs(v - target) < std::fabs(best - target)) best = v;
  return best;
}

BoundaryProfile profile_of(const Volume& volume) {
  VolumeAnalysis analysis(volume);
  DerivativeAnalysis derivatives(analysis);
  return boundary_profile(derivatives.histogram_volume(), volume.source());
}

std::string listed(const std::vector<double>& values) {
  std::string out;
  for (double v : values) out += std::to_string(v) + " ";
  return out;
}

}  // namespace

TEST(BoundaryTf, BlurredSphereCrossesZeroAtTheMidpointAndGivesSigma) {
  const test::BlurredSphere sphere;
  const Volume volume = sphere.make();
  const BoundaryProfile p = profile_of(volume);
  const ValueRange range = volume.range();
  const double span = range.max - range.min;
  ASSERT_FALSE(p.boundary_values.empty());
  EXPECT_NEAR(nearest(p.boundary_values, sphere.midpoint()), sphere.midpoint(), 0.02 * span) << listed(p.boundary_values);
  EXPECT_NEAR(p.sigma_mm, sphere.sigma_mm, 0.1 * sphere.sigma_mm);
  std::printf("sphere: sigma %.4f mm (true %.4f), boundaries %s\n", p.sigma_mm, sphere.sigma_mm, listed(p.boundary_values).c_str());
}

TEST(BoundaryTf, BlurredSphereWithNonUnitSpacingGivesSigmaInMm) {
  test::BlurredSphere sphere;
  sphere.dims = {64, 48, 32};
  sphere.spacing_mm = {0.75, 1.0, 2.0};
  sphere.radius_mm = 20.0;
  sphere.sigma_mm = 3.0;
  const Volume volume = sphere.make();
  const BoundaryProfile p = profile_of(volume);
  const ValueRange range = volume.range();
  ASSERT_FALSE(p.boundary_values.empty());
  EXPECT_NEAR(nearest(p.boundary_values, sphere.midpoint()), sphere.midpoint(), 0.02 * (range.max - range.min))
      << listed(p.boundary_values);
  EXPECT_NEAR(p.sigma_mm, sphere.sigma_mm, 0.1 * sphere.sigma_mm);
  std::printf("anisotropic sphere: sigma %.4f mm (true %.4f), boundaries %s\n", p.sigma_mm, sphere.sigma_mm, listed(p.boundary_values).c_str());
}

TEST(BoundaryTf, PhantomZeroCrossingsIncludeItsBoundaries) {
  const Volume volume = make_synthetic("synthetic:phantom:128");
  const BoundaryProfile p = profile_of(volume);
  const ValueRange range = volume.range();
  const double tolerance = 0.02 * (range.max - range.min);
  using M = PhantomMaterials;
  const double air_tissue = 0.5 * (M::air + M::soft_tissue), tissue_bone = 0.5 * (M::soft_tissue + M::bone);
  EXPECT_NEAR(nearest(p.boundary_values, air_tissue), air_tissue, tolerance) << listed(p.boundary_values);
  EXPECT_NEAR(nearest(p.boundary_values, tissue_bone), tissue_bone, tolerance) << listed(p.boundary_values);
  std::printf("phantom: sigma %.4f mm (blur %.2f voxels), boundaries %s\n", p.sigma_mm, kPhantomBlurVoxels, listed(p.boundary_values).c_str());
}

TEST(BoundaryTf, PhantomZeroCrossingsOverValueAndGradientIncludeAllThreeBoundaries) {
  // The tissue/vessel boundary (170) lies inside the tissue/bone transition (40 .. 1000): p(v)
  // sees the larger step there, p(v, g) keeps the two apart by their gradients.
  const Volume volume = make_synthetic("synthetic:phantom:128");
  VolumeAnalysis analysis(volume);
  DerivativeAnalysis derivatives(analysis);
  const HistogramVolume& histogram = derivatives.histogram_volume();
  const BoundaryProfile p = boundary_profile(histogram, volume.source());
  const std::vector<BoundaryCrossing> crossings = boundary_crossings_2d(boundary_positions_2d(histogram, p), p);
  const ValueRange range = volume.range();
  const double tolerance = 0.02 * (range.max - range.min);
  using M = PhantomMaterials;
  std::string text;
  for (const BoundaryCrossing& c : crossings) {
    text += std::to_string(c.value) + " (" + std::to_string(c.voxels) + ") ";
  }
  // The three crossings with the most voxels are the three boundaries; the rest are noise of a
  // few bins (at most a tenth of the weakest boundary's voxels here).
  std::vector<BoundaryCrossing> by_support = crossings;
  std::sort(by_support.begin(), by_support.end(), [](const auto& a, const auto& b) { return a.voxels > b.voxels; });
  ASSERT_GE(by_support.size(), 3u) << text;
  std::vector<double> strongest{by_support[0].value, by_support[1].value, by_support[2].value};
  for (const double boundary : {0.5 * (M::air + M::soft_tissue), 0.5 * (M::soft_tissue + M::vessel), 0.5 * (M::soft_tissue + M::bone)})
    EXPECT_NEAR(nearest(strongest, boundary), boundary, tolerance) << text;
  if (by_support.size() > 3) {
    EXPECT_LT(by_support[3].voxels, 0.5 * by_support[2].voxels) << text;
  }
  std::printf("phantom, p(v, g) crossings (value, voxels): %s\n", text.c_str());
}

TEST(BoundaryTf, EmphasisIsATentOfTheGivenWidthHeightAndOffset) {
  const BoundaryEmphasis e{.width_mm = 4.0, .height = 0.5, .offset_mm = 1.0};
  EXPECT_DOUBLE_EQ(boundary_emphasis(e, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(boundary_emphasis(e, 2.0), 0.25);
  EXPECT_DOUBLE_EQ(boundary_emphasis(e, 0.0), 0.25);
  EXPECT_DOUBLE_EQ(boundary_emphasis(e, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(boundary_emphasis(e, -5.0), 0.0);
  EXPECT_DOUBLE_EQ(boundary_emphasis(e, std::nan("")), 0.0);
  EXPECT_EQ(emphasis_problem(e), "");
  EXPECT_NE(emphasis_problem({.width_mm = 0.0}).find("width"), std::string::npos);
  EXPECT_NE(emphasis_problem({.width_mm = 1.0, .height = 1.5}).find("height"), std::string::npos);
  EXPECT_NE(emphasis_problem({.width_mm = 1.0, .height = 0.5, .offset_mm = INFINITY}).find("offset"), std::string::npos);
  const BoundaryProfile p = profile_of(test::BlurredSphere{}.make());
  EXPECT_THROW(boundary_opacity_1d(p, {.width_mm = -1.0}, 256), std::invalid_argument);
  EXPECT_THROW(boundary_opacity_1d(p, e, 1), std::invalid_argument);
}

TEST(BoundaryTf, OpacityPeaksAtTheBoundaryAndMovesWithTheOffset) {
  const test::BlurredSphere sphere;
  const Volume volume = sphere.make();
  VolumeAnalysis analysis(volume);
  DerivativeAnalysis derivatives(analysis);
  const HistogramVolume& h = derivatives.histogram_volume();
  const BoundaryProfile p = boundary_profile(h, volume.source());
  const ValueWindow w = p.window;
  auto value_of_peak = [&](const std::vector<float>& alpha) {
    const auto top = std::max_element(alpha.begin(), alpha.end()) - alpha.begin();
    return w.lo + (w.hi - w.lo) * static_cast<double>(top) / static_cast<double>(alpha.size() - 1);
  };
  const BoundaryEmphasis centred{.width_mm = 2.0 * p.sigma_mm, .height = 0.6, .offset_mm = 0.0};
  const std::vector<float> a1 = boundary_opacity_1d(p, centred, 256);
  EXPECT_NEAR(value_of_peak(a1), sphere.midpoint(), 0.02 * (w.hi - w.lo));
  EXPECT_LE(*std::max_element(a1.begin(), a1.end()), 0.6f);
  EXPECT_EQ(a1.front(), 0.0f);  // the homogeneous outside: no boundary
  EXPECT_EQ(a1.back(), 0.0f);
  // Toward the inside (higher values) by one sigma: the peak moves to f(x = sigma) = 100 + 400 Phi(1).
  BoundaryEmphasis inside = centred;
  inside.offset_mm = p.sigma_mm;
  const double at_sigma = sphere.outside + (sphere.inside - sphere.outside) * 0.5 * std::erfc(-1.0 / std::sqrt(2.0));
  EXPECT_NEAR(value_of_peak(boundary_opacity_1d(p, inside, 256)), at_sigma, 0.04 * (w.hi - w.lo));

  // 2D: opaque where the arch of the boundary is (its top at the midpoint and the largest g),
  // clear below the gradient threshold.
  const BoundaryPositions2D p2 = boundary_positions_2d(h, p);
  const std::vector<float> a2 = boundary_opacity_2d(p2, centred, 256, 128);
  const auto top = std::max_element(a2.begin(), a2.end()) - a2.begin();
  const double s_top = static_cast<double>(top % 256) / 255.0;
  EXPECT_NEAR(w.lo + s_top * (w.hi - w.lo), sphere.midpoint(), 0.03 * (w.hi - w.lo));
  for (std::size_t i = 0; i < 256; ++i) EXPECT_EQ(a2[i], 0.0f) << "g = 0, s node " << i;
}

TEST(BoundaryTf, AVolumeWithoutBoundariesIsRefusedNamingIt) {
  Volume ramp({16, 16, 16}, ScalarType::F32, {1.0, 1.0, 1.0}, {0.0, 0.0, 0.0}, "ramp.nrrd");
  auto voxels = ramp.mutable_voxels<float>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<float>(i % 16);
  test::expect_error([&] { profile_of(ramp); }, "ramp.nrrd", "no boundary");
}
