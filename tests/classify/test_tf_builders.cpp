// Whole-table TF operations: opacity correction, the default TF of Fig. 17.7, faux shading.
#include <gtest/gtest.h>

#include <cmath>

#include "classify/tf/optical_model.h"
#include "classify/tf/tf_builders.h"

using namespace tfwb;

namespace {

TfTable1D ramp_table(std::size_t n, double l0) {
  TfTable1D t;
  t.l0 = l0;
  t.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float a = static_cast<float>(i) / static_cast<float>(n - 1);  // 0 .. 1 inclusive
    t.entries[i].alpha = a;
    t.entries[i].color = {a, 0.5f, 1.f - a};
    t.entries[i].indirect = {0.5f * a, a, 0.f};
  }
  return t;
}

}  // namespace

TEST(OpacityCorrection, StepEqualToReferenceLengthIsTheIdentity) {
  const TfTable1D t = ramp_table(65, 0.7);
  const TfTable1D c = opacity_corrected(t, 0.7);
  EXPECT_DOUBLE_EQ(c.l0, 0.7);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {  // alpha = 1 is clamped, see below
    EXPECT_NEAR(c.entries[i].alpha, t.entries[i].alpha, 1e-6) << i;
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(c.entries[i].indirect[k], t.entries[i].indirect[k], 1e-6);
      EXPECT_EQ(c.entries[i].color[k], t.entries[i].color[k]);  // colour is never corrected
    }
  }
  EXPECT_NEAR(c.entries.back().alpha, kMaxOpacity, 1e-6);
}

TEST(OpacityCorrection, IsStableAtZeroAndOne) {
  TfTable1D t = ramp_table(2, 1.0);  // alpha 0 and 1
  for (double step : {1e-6, 0.01, 0.5, 1.0, 3.0, 1e3}) {
    const TfTable1D c = opacity_corrected(t, step);
    EXPECT_EQ(c.entries[0].alpha, 0.f) << step;
    const float a1 = c.entries[1].alpha;
    EXPECT_TRUE(std::isfinite(a1)) << step;
    EXPECT_GT(a1, 0.f) << step;
    EXPECT_LE(a1, 1.f) << step;
  }
  // Opaque stays (nearly) opaque for any step >= l0.
  EXPECT_GT(opacity_corrected(t, 1.0).entries[1].alpha, 1.f - 2e-6f);
  EXPECT_GT(opacity_corrected(t, 2.0).entries[1].alpha, 1.f - 1e-6f);
}

TEST(OpacityCorrection, NStepsOfDOverNComposeToOneStepOfD) {
  const TfTable1D t = ramp_table(33, 1.0);
  for (int n : {2, 3, 7, 16}) {
    const double d = 1.7;
    const TfTable1D whole = opacity_corrected(t, d);
    const TfTable1D part = opacity_corrected(t, d / n);
    for (std::size_t i = 0; i < t.size(); ++i) {
      // Front-to-back compositing of n identical slabs: 1 - (1 - a)^n.
      const double composed = 1.0 - std::pow(1.0 - part.entries[i].alpha, n);
      EXPECT_NEAR(composed, whole.entries[i].alpha, 2e-6) << "n=" << n << " i=" << i;
      const double ind = 1.0 - std::pow(1.0 - part.entries[i].indirect[1], n);
      EXPECT_NEAR(ind, whole.entries[i].indirect[1], 2e-6);
    }
  }
}

TEST(OpacityCorrection, ShorterStepsAreMoreTransparentAndChainingIsConsistent) {
  const TfTable1D t = ramp_table(17, 2.0);
  const TfTable1D half = opacity_corrected(t, 1.0);
  const TfTable1D back = opacity_corrected(half, 2.0);  // l0 is now 1.0: correcting back restores
  for (std::size_t i = 1; i + 1 < t.size(); ++i) {
    EXPECT_LT(half.entries[i].alpha, t.entries[i].alpha);
    EXPECT_NEAR(back.entries[i].alpha, t.entries[i].alpha, 1e-5);
  }
}

TEST(OpacityCorrection, CanLeaveIndirectAloneAndCorrects2DTables) {
  const TfTable1D t = ramp_table(9, 1.0);
  const TfTable1D c = opacity_corrected(t, 0.25, false);
  EXPECT_EQ(c.entries[4].indirect, t.entries[4].indirect);
  EXPECT_LT(c.entries[4].alpha, t.entries[4].alpha);

  TfTable2D t2 = make_default_tf_2d(8, 4);
  const TfTable2D c2 = opacity_corrected(t2, 0.5);
  EXPECT_DOUBLE_EQ(c2.l0, 0.5);
  for (std::size_t k = 0; k < t2.entries.size(); ++k)
    EXPECT_NEAR(c2.entries[k].alpha, corrected_alpha(t2.entries[k].alpha, 1.0, 0.5), 1e-7);
  EXPECT_THROW(opacity_corrected(t, 0.0), std::invalid_argument);
  EXPECT_THROW(opacity_corrected(t, -1.0), std::invalid_argument);
  EXPECT_THROW(opacity_corrected(t, NAN), std::invalid_argument);
}

TEST(PerceptualColor, IsViridisAndLightnessRises) {
  const auto c0 = perceptual_color(0.0), c1 = perceptual_color(1.0);
  EXPECT_NEAR(c0[0], 0.267, 1e-3);
  EXPECT_NEAR(c1[1], 0.906, 1e-3);
  // Luma increases monotonically: a sequential map.
  double last = -1.0;
  for (int i = 0; i <= 64; ++i) {
    const auto c = perceptual_color(i / 64.0);
    const double luma = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GT(luma, last) << i;
    last = luma;
  }
  EXPECT_EQ(perceptual_color(-3.0), c0);
  EXPECT_EQ(perceptual_color(7.0), c1);
}

TEST(DefaultTf, OpacityRisesWithGradientAndColourVariesWithValue) {
  const TfTable2D t = make_default_tf_2d();
  ASSERT_EQ(t.value_bins, 256u);
  ASSERT_EQ(t.gradient_bins, 128u);
  float max_alpha = 0.f;
  for (std::size_t i = 0; i < t.value_bins; ++i) {
    EXPECT_EQ(t.at(i, 0).alpha, 0.f);  // homogeneous regions are transparent
    for (std::size_t j = 1; j < t.gradient_bins; ++j) EXPECT_GE(t.at(i, j).alpha, t.at(i, j - 1).alpha);
    // Opacity depends on g only.
    EXPECT_EQ(t.at(i, 100).alpha, t.at(0, 100).alpha);
    max_alpha = std::max(max_alpha, t.at(i, t.gradient_bins - 1).alpha);
  }
  EXPECT_NEAR(max_alpha, 0.3f, 1e-6);  // low overall: inner structure stays visible
  EXPECT_GT(t.at(0, 127).alpha, t.at(0, 64).alpha);
  // Colour depends on s only, and differs between low and high values.
  EXPECT_EQ(t.at(40, 3).color, t.at(40, 120).color);
  const auto lo = t.at(10, 64).color, hi = t.at(240, 64).color;
  EXPECT_GT(std::abs(lo[0] - hi[0]) + std::abs(lo[1] - hi[1]) + std::abs(lo[2] - hi[2]), 0.5f);
  for (const TfSample& e : t.entries) {
    EXPECT_LE(e.indirect[0], e.alpha);  // seed 16.5: indirect attenuation <= direct
    EXPECT_TRUE(std::isfinite(e.alpha) && std::isfinite(e.color[0]));
  }
  EXPECT_THROW(make_default_tf_2d(1, 8), std::invalid_argument);
}

TEST(FauxShading, ColourRampsToBlackAsAlphaRampsToZero) {
  TfTable1D t = ramp_table(11, 1.0);
  for (TfSample& e : t.entries) e.color = {0.8f, 0.6f, 0.4f};
  apply_faux_shading(t);  // reference: the max alpha (1)
  EXPECT_EQ(t.entries[0].color, (std::array<float, 3>{0.f, 0.f, 0.f}));
  EXPECT_NEAR(t.entries[5].color[0], 0.4f, 1e-6);
  EXPECT_NEAR(t.entries[10].color[0], 0.8f, 1e-6);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GT(t.entries[i].color[1], t.entries[i - 1].color[1]);

  TfTable1D u = ramp_table(11, 1.0);
  for (TfSample& e : u.entries) e.color = {1.f, 1.f, 1.f};
  apply_faux_shading(u, 0.5f);  // full colour from alpha 0.5 on
  EXPECT_NEAR(u.entries[2].color[0], 0.4f, 1e-6);
  EXPECT_EQ(u.entries[7].color[0], 1.f);

  TfTable1D empty = ramp_table(3, 1.0);
  for (TfSample& e : empty.entries) e.alpha = 0.f;
  const auto before = empty.entries[1].color;
  apply_faux_shading(empty);
  EXPECT_EQ(empty.entries[1].color, before);  // no opacity anywhere: nothing to shade by

  TfTable2D d = make_default_tf_2d(16, 16);
  apply_faux_shading(d);
  EXPECT_EQ(d.at(8, 0).color[1], 0.f);
  EXPECT_GT(d.at(8, 15).color[1], 0.3f);
}

namespace tfwb {
namespace {

TEST(SampledTf, NodesSitAtIOverNMinusOneAndKeepL0) {
  const TfTable1D tf = sampled_tf(5, 0.7, [](double s) {
    TfSample e;
    e.alpha = static_cast<float>(s * s);
    e.color = {static_cast<float>(s), 0.f, 1.f};
    return e;
  });
  ASSERT_EQ(tf.size(), 5u);
  EXPECT_DOUBLE_EQ(tf.l0, 0.7);
  for (std::size_t i = 0; i < 5; ++i) {
    const float s = static_cast<float>(i) / 4.f;
    EXPECT_FLOAT_EQ(tf.entries[i].alpha, s * s);
    EXPECT_FLOAT_EQ(tf.entries[i].color[0], s);
  }
  EXPECT_FLOAT_EQ(tf.lookup(0.375).alpha, 0.5f * (0.25f * 0.25f + 0.5f * 0.5f));  // linear between nodes 1 and 2
}

}  // namespace
}  // namespace tfwb
