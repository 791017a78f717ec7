// The one-bin slab the Exact method composes, in double precision (the tables store floats, so
// this is where the maths itself is checked): the closed-form mean extinction, and the slab's
// opacity and colour weights against the adaptive reference over thin, thick and clamped bins.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "classify/preintegration/preintegration_bins.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/optical_model.h"

namespace tfwb::preint {
namespace {

// mean of -ln(1 - a) over [aa, ab] by composite 10-point Gauss-Legendre in long double, panels
// graded geometrically toward the end nearer to a = 1 (where -ln(1 - a) is steep).
long double mean_neg_log1m_numeric(long double aa, long double ab) {
  if (aa == ab) return -std::log1p(-aa);
  const long double lo = std::min(aa, ab), hi = std::max(aa, ab);
  static const long double x[5] = {0.1488743389816312108848260L, 0.4333953941292471907992659L,
                                   0.6794095682990244062343274L, 0.8650633666889845107320967L,
                                   0.9739065285171717200779640L};
  static const long double w[5] = {0.2955242247147528701738930L, 0.2692667193099963550912269L,
                                   0.2190863625159820439955349L, 0.1494513491505805931457763L,
                                   0.0666713443086881375935688L};
  std::vector<long double> cuts = {lo};
  for (long double d = (hi - lo) / 2; d > (1 - hi) / 4 && cuts.size() < 80; d /= 2) cuts.push_back(hi - d);
  cuts.push_back(hi);
  long double sum = 0;
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    for (int q = 0; q < 4; ++q) {  // each panel in 4 sub-panels, for margin
      const long double a = cuts[k] + (cuts[k + 1] - cuts[k]) * q / 4, b = cuts[k] + (cuts[k + 1] - cuts[k]) * (q + 1) / 4;
      const long double mid = (a + b) / 2, half = (b - a) / 2;
      for (int g = 0; g < 5; ++g) sum += w[g] * half * (-std::log1p(-(mid - half * x[g])) - std::log1p(-(mid + half * x[g])));
    }
  }
  return sum / (hi - lo);
}

TEST(PreintegrationBins, MeanExtinctionMatchesQuadratureToRoundoff) {
  const double amax = kMaxOpacity;
  const std::pair<double, double> cases[] = {
      {0.0, 1e-10},  {1e-8, 2e-8},   {0.3, 0.31},      {0.3, 0.3000001}, {0.0, 0.5},          {0.2, 0.9},
      {0.9, amax},   {0.0, amax},    {1 - 2e-6, amax}, {amax, 0.5},      {0.999, 0.99900001}, {0.05, 0.0}};
  for (const auto& [aa, ab] : cases) {
    const double got = mean_neg_log1m(aa, ab);
    const long double want = mean_neg_log1m_numeric(aa, ab);
    EXPECT_NEAR(got / static_cast<double>(want), 1.0, 2e-13) << aa << " .. " << ab;
  }
  for (const double a : {0.0, 1e-30, 0.25, 0.999, amax}) EXPECT_EQ(mean_neg_log1m(a, a), -std::log1p(-a));
}

TEST(PreintegrationBins, RampDepthIsAdditiveAndHonoursTheClamp) {
  const OpacityRamp ramp(0.2, 1.0);  // reaches the clamp at w = (1 - 1e-6 - 0.2) / 0.8
  const double wc = (kMaxOpacity - 0.2) / 0.8;
  EXPECT_NEAR(ramp.unclamped_hi(), wc, 1e-15);
  for (const double w : {0.1, 0.5, wc, 0.9999995})
    EXPECT_NEAR(ramp.depth(0.0, w) + ramp.depth(w, 1.0), ramp.total(), 1e-14 * ramp.total()) << w;
  EXPECT_NEAR(ramp.depth(wc, 1.0), (1.0 - wc) * -std::log1p(-kMaxOpacity), 1e-18);
  EXPECT_TRUE(OpacityRamp(1.0, 0.9999995).constant());
  EXPECT_EQ(OpacityRamp(0.4, 0.4).total(), -std::log1p(-0.4));
}

// A two-node TF is one bin: its reference segments (0 -> 1 and 1 -> 0) are the slab itself.
TfTable1D one_bin(float a0, float a1) {
  TfTable1D tf;
  tf.entries.resize(2);
  tf.entries[0].alpha = a0;
  tf.entries[1].alpha = a1;
  tf.entries[0].color = {1.0f, 0.0f, 0.25f};
  tf.entries[1].color = {0.0f, 1.0f, 0.75f};
  return tf;
}

TEST(PreintegrationBins, SlabMatchesReferenceInDoublePrecision) {
  const float alphas[] = {0.0f, 1e-7f, 0.01f, 0.3f, 0.9f, 0.999f, 0.9999995f, 1.0f};
  const double lengths[] = {1e-4, 0.05, 1.0, 1.9, 2.1, 5.0, 12.0, 30.0, 100.0, 1e3, 1e4, 1e5};
  double worst = 0.0;
  for (const float a0 : alphas) {
    for (const float a1 : alphas) {
      const TfTable1D tf = one_bin(a0, a1);
      // The rule is built for the longest slab (as on diagonal 1) and used for all shorter ones.
      const BinSlab bin = make_bin_slab(tf.entries[0], tf.entries[1], tf.l0, 1e5);
      for (const double length : lengths) {
        const SlabWeights s = slab_weights(bin, length);
        const PreintegratedSample fwd = preintegrate_segment_reference(tf, 0.0, 1.0, length);
        const PreintegratedSample bwd = preintegrate_segment_reference(tf, 1.0, 0.0, length);
        EXPECT_NEAR(s.alpha, fwd.alpha, 1e-13) << a0 << " " << a1 << " L=" << length;
        EXPECT_NEAR(s.alpha, bwd.alpha, 1e-13);
        EXPECT_NEAR(s.transmittance, 1.0 - fwd.alpha, 1e-13);
        // Colour 0 is (1 -> 0): C = A - R_f forward, R_b backward; colour 1 the mirror image.
        const double cf[2] = {s.alpha - s.r_forward, s.r_forward};
        const double cb[2] = {s.r_backward, s.alpha - s.r_backward};
        for (int c = 0; c < 2; ++c) {
          EXPECT_NEAR(cf[c], fwd.color[c], 1e-11) << a0 << " " << a1 << " L=" << length << " colour " << c;
          EXPECT_NEAR(cb[c], bwd.color[c], 1e-11) << a0 << " " << a1 << " L=" << length << " colour " << c;
          worst = std::max({worst, std::abs(cf[c] - fwd.color[c]), std::abs(cb[c] - bwd.color[c])});
        }
      }
    }
  }
  std::printf("one-bin slab, worst colour error against the reference: %.3g\n", worst);
}

TEST(PreintegrationBins, SeriesAndQuadratureAgreeWhereTheyMeet) {
  const TfSample front{{0.0f, 0.0f, 0.0f}, 0.05f, {0.0f, 0.0f, 0.0f}, 1.0f};
  const TfSample back{{0.0f, 0.0f, 0.0f}, 0.97f, {0.0f, 0.0f, 0.0f}, 1.0f};
  const BinSlab bin = make_bin_slab(front, back, 1.0, 100.0);
  ASSERT_FALSE(bin.thick.empty());
  const double l_edge = kThinDepth / bin.tau;  // z = kThinDepth exactly there
  const SlabWeights below = slab_weights(bin, l_edge * (1 - 1e-12)), above = slab_weights(bin, l_edge * (1 + 1e-12));
  EXPECT_NEAR(below.r_forward, above.r_forward, 1e-11);
  EXPECT_NEAR(below.r_backward, above.r_backward, 1e-11);
}

}  // namespace
}  // namespace tfwb::preint
