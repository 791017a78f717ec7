// Pre-integration from integral functions (classify/preintegration/preintegration_integrals.h): the slab it
// gives against the exact and the reference slab, its exact cases, the hard TFs, the update
// after an edit, and what it refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "classify/error.h"
#include "classify/preintegration/detail/preintegration_methods.h"
#include "classify/preintegration/preintegration_integrals.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/optical_model.h"
#include "support/test_preintegration_support.h"

namespace tfwb {
namespace {

double max_channel_difference(const PreintegratedSample& a, const PreintegratedSample& b) {
  double d = std::abs(a.alpha - b.alpha);
  for (int c = 0; c < 3; ++c) {
    d = std::max(d, std::abs(a.color[c] - b.color[c]));
    d = std::max(d, std::abs(a.indirect[c] - b.indirect[c]));
  }
  return d;
}

TfTable2D rows_of(const std::vector<TfTable1D>& rows) {
  TfTable2D tf;
  tf.value_bins = rows.front().size();
  tf.gradient_bins = rows.size();
  tf.l0 = rows.front().l0;
  for (const TfTable1D& r : rows) tf.entries.insert(tf.entries.end(), r.entries.begin(), r.entries.end());
  return tf;
}

TEST(PreintegrationIntegrals, LayoutAndTheIntegralsOfAConstantTf) {
  TfTable1D tf = test::zero_tf(5);
  for (TfSample& e : tf.entries) {
    e.alpha = 0.5f;
    e.color = {0.25f, 0.5f, 1.0f};
    e.indirect = {0.5f, 0.0f, 0.5f};
  }
  const PreintegrationIntegrals t = build_preintegration_integrals(tf, true, 2);
  ASSERT_EQ(t.size, 9u);  // (5 - 1) * 2 + 1
  ASSERT_EQ(t.rows, 1u);
  ASSERT_EQ(t.rgba.size(), 4u * 9u);
  ASSERT_EQ(t.indirect.size(), 4u * 9u);
  const double rate = -std::log(0.5);  // psi' = -ln(1 - alpha)
  for (std::size_t i = 0; i < t.size; ++i) {
    const double s = double(i) / 8.0;
    EXPECT_NEAR(t.rgba[4 * i], rate * s, 1e-6) << i;           // T(s)
    EXPECT_NEAR(t.rgba[4 * i + 1], 0.25 * rate * s, 1e-6) << i;  // K_r(s) = c T(s)
    EXPECT_NEAR(t.rgba[4 * i + 3], 1.0 * rate * s, 1e-6) << i;
    EXPECT_NEAR(t.indirect[4 * i], rate * s, 1e-6) << i;
    EXPECT_EQ(t.indirect[4 * i + 1], 0.0f) << i;
  }
  // Any slab of a constant TF is the single-value slab: alpha = 1 - (1 - alpha_l0)^(D / l0).
  for (double length : {0.01, 0.5, 1.0, 3.0}) {
    for (auto [sf, sb] : {std::pair{0.0, 1.0}, {0.3, 0.3}, {0.9, 0.1}, {0.5, 0.51}}) {
      const PreintegratedSample v = integral_slab(t, sf, sb, 0.0, length);
      const double alpha = 1.0 - std::pow(0.5, length);
      EXPECT_NEAR(v.alpha, alpha, 2e-6) << sf << " " << sb << " D " << length;
      EXPECT_NEAR(v.color[0], 0.25 * alpha, 2e-6);
      EXPECT_NEAR(v.color[2], alpha, 2e-6);
      EXPECT_NEAR(v.indirect[0], alpha, 2e-6);
      EXPECT_EQ(v.indirect[1], 0.0);
    }
  }
}

// Where the slab's values are one (s_f = s_b) the slab is the TF's mean over a window of one
// node spacing h: linear between nodes, T takes each bin's mean extinction, so the window's mean
// exceeds the point's by about (h^2 / 6) r'' (r = -ln(1 - alpha), the extinction times l0),
// and the colour's by a term of the same order: both fall as h^2.
TEST(PreintegrationIntegrals, ASingleValueSlabIsTheTfToSecondOrderInTheNodeSpacing) {
  const std::size_t n = 33;
  const TfTable1D tf = test::ramp_tf(n);  // alpha = s: r'' = 1 / (1 - s)^2; colour linear
  for (double s : {0.1, 0.2, 0.37, 0.5, 0.8}) {
    double coarse = 0.0;
    for (std::size_t k : {1u, 2u, 4u}) {
      const PreintegrationIntegrals t = build_preintegration_integrals(tf, false, k);
      const double h = t.node_spacing();
      const PreintegratedSample v = integral_slab(t, s, s, 0.0, 1.0);
      const PreintegratedSample single = preint::single_value(tf.lookup(s), tf.l0, 1.0);
      double err = std::abs(v.alpha - single.alpha);
      for (int c = 0; c < 3; ++c) err = std::max(err, std::abs(v.color[c] - single.color[c]));
      // The colour's mean is weighted by r, whose relative slope r' / r ~ 1 / s adds its own term.
      const double curvature = std::max(1.0 / ((1.0 - s - h) * (1.0 - s - h)), 1.0 / (s * (1.0 - s)));
      EXPECT_LT(err, 0.25 * h * h * curvature) << "s " << s << " k " << k;
      if (k == 1) coarse = err;
      if (k == 4) {
        EXPECT_LT(err, 0.1 * coarse + 1e-7) << "s " << s;  // 1/16 for second order
      }
    }
  }
}

// A slab whose s spans less than a node spacing, at a kink of the TF (a tent peak on one node):
// the integrals alone give the TF's mean over a whole node spacing, off by about the slope times
// h / 4; the slab as drawn (preintegrated_slab) takes the TF at its mean s. A wider slab is the
// integrals' either way, and a 2D TF's indirect channels follow the same rule.
TEST(PreintegrationIntegrals, ANarrowSlabTakesTheTfAtItsMeanS) {
  TfTable1D tf;
  tf.l0 = 1.0;
  tf.entries.resize(33);
  tf.entries[16] = {.color = {0.9f, 0.4f, 0.1f}, .alpha = 0.8f, .indirect = {0.2f, 0.4f, 0.6f}};
  const PreintegrationIntegrals t = build_preintegration_integrals(tf, false);
  const double h = t.node_spacing();
  const double lo = 0.5 - 0.25 * h, hi = 0.5 + 0.25 * h;
  PreintegratedSample at_mean = preint::single_value(tf.lookup(0.5), tf.l0, 0.7);
  at_mean.indirect = {0.0, 0.0, 0.0};  // integrals built without the indirect channels
  EXPECT_LT(max_channel_difference(preintegrated_slab(t, tf, lo, hi, 0.7), at_mean), 1e-12);
  EXPECT_GT(max_channel_difference(integral_slab(t, lo, hi, 0.0, 0.7), at_mean), 2e-3);  // the window's mean
  for (const auto& [a, b] : {std::pair{0.45, 0.55}, std::pair{0.5, 0.5 + 1.5 * h}, std::pair{0.9, 0.2}})
    EXPECT_EQ(max_channel_difference(preintegrated_slab(t, tf, a, b, 0.7), integral_slab(t, a, b, 0.0, 0.7)), 0.0);
  const TfTable2D tf_2d = rows_of({tf, tf});
  const PreintegrationIntegrals t2 = build_preintegration_integrals(tf_2d, true);
  const PreintegratedSample v = preintegrated_slab(t2, tf_2d, lo, hi, 0.3, 0.7);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(v.indirect[c], 1.0 - std::exp(-extinction_from_alpha(tf.entries[16].indirect[c], 1.0) * 0.7), 1e-6);
  EXPECT_LT(std::abs(v.alpha - at_mean.alpha), 1e-6);
}

// Against the exact slab (attenuation inside kept): the colour ignores the attenuation inside
// the slab, so its error is bounded by alpha^2 times the colour's range over the segment
// (docs/preintegration.md); the opacity is exact up to float rounding, for segments between
// nodes, and both agree with the Approximate table method entry by entry.
TEST(PreintegrationIntegrals, MatchTheApproximateTableAndStayWithinTheBoundOfTheExactSlab) {
  const std::size_t n = 17;
  for (const test::HardCase& hc : test::hard_cases(n)) {
    const PreintegrationIntegrals t = build_preintegration_integrals(hc.tf, true, 1);
    for (double length : {0.1, 1.0, 4.0}) {
      const PreintegrationTable approx = build_preintegration_table(hc.tf, length, PreintegrationMethod::Approximate);
      double worst_alpha = 0.0, worst_bound_excess = -1.0, worst_approx = 0.0;
      for (std::size_t f = 0; f < n; ++f)
        for (std::size_t b = 0; b < n; ++b) {
          if (f == b) continue;  // a single value: the window's mean (test above)
          const double sf = double(f) / (n - 1), sb = double(b) / (n - 1);
          const PreintegratedSample v = integral_slab(t, sf, sb, 0.0, length);
          const PreintegratedSample exact = preint::reference_segment(hc.tf, double(f), double(b), length);
          worst_alpha = std::max(worst_alpha, std::abs(v.alpha - exact.alpha));
          double c_lo = 1.0, c_hi = 0.0;
          for (std::size_t i = std::min(f, b); i <= std::max(f, b); ++i)
            for (int c = 0; c < 3; ++c) {
              c_lo = std::min(c_lo, double(hc.tf.entries[i].color[c]));
              c_hi = std::max(c_hi, double(hc.tf.entries[i].color[c]));
            }
          for (int c = 0; c < 3; ++c)
            worst_bound_excess = std::max(worst_bound_excess, std::abs(v.color[c] - exact.color[c]) -
                                                                  exact.alpha * exact.alpha * (c_hi - c_lo) - 1e-5);
          const float* e = &approx.rgba[4 * approx.index(f, b)];
          PreintegratedSample a{.color = {e[0], e[1], e[2]}, .alpha = e[3]};
          for (int c = 0; c < 3; ++c) a.indirect[c] = approx.indirect[3 * approx.index(f, b) + c];
          worst_approx = std::max(worst_approx, max_channel_difference(v, a));
        }
      EXPECT_LT(worst_alpha, 2e-5) << hc.name << " D " << length;
      EXPECT_LT(worst_bound_excess, 0.0) << hc.name << " D " << length;
      EXPECT_LT(worst_approx, 2e-5) << hc.name << " D " << length;
    }
  }
}

TEST(PreintegrationIntegrals, HardCasesStayFiniteBoundedAndExactlyTransparentWhereTheTfIs) {
  const std::size_t n = 65;
  for (const test::HardCase& hc : test::hard_cases(n)) {
    const PreintegrationIntegrals t = build_preintegration_integrals(hc.tf, true, 2);
    for (float v : t.rgba) ASSERT_TRUE(std::isfinite(v)) << hc.name;
    for (double length : test::hard_lengths())
      for (double sf = 0.0; sf <= 1.0; sf += 0.0625)
        for (double sb = 0.0; sb <= 1.0; sb += 0.0390625) {
          const PreintegratedSample v = integral_slab(t, sf, sb, 0.0, length);
          ASSERT_TRUE(std::isfinite(v.alpha)) << hc.name;
          ASSERT_GE(v.alpha, 0.0);
          ASSERT_LE(v.alpha, 1.0);
          for (int c = 0; c < 3; ++c) {
            ASSERT_GE(v.color[c], 0.0) << hc.name;
            ASSERT_LE(v.color[c], v.alpha + 1e-12) << hc.name;
            ASSERT_GE(v.indirect[c], 0.0);
            ASSERT_LE(v.indirect[c], 1.0);
          }
        }
  }
  // Transparent stretches behind an opaque one: their integrals are equal floats, so their
  // slabs are exactly transparent (no cancellation noise), right up to the window's reach.
  TfTable1D tf = test::zero_tf(n);
  for (std::size_t i = 0; i < 10; ++i) tf.entries[i].alpha = 1.0f;  // opaque s < 9 / 64
  const PreintegrationIntegrals t = build_preintegration_integrals(tf, false, 2);
  for (double s = 10.5 / 64.0; s <= 1.0; s += 0.01)
    for (double w : {0.0, 0.001, 0.3}) EXPECT_EQ(integral_slab(t, s, std::min(1.0, s + w), 0.0, 1e3).alpha, 0.0) << s;
  EXPECT_GT(integral_slab(t, 0.05, 0.05, 0.0, 1.0).alpha, 0.99);
}

// Rows are gradient nodes, linear in between: the slab at a row's g is that row's 1D slab, and
// between rows the linear blend of the rows' integrals.
TEST(PreintegrationIntegrals, RowsAreGradientNodes) {
  const std::size_t n = 33;
  const TfTable2D tf = rows_of({test::ramp_tf(n), test::spike_tf(n), test::random_tf(n)});
  const PreintegrationIntegrals t = build_preintegration_integrals(tf, true);
  ASSERT_EQ(t.rows, 3u);
  ASSERT_EQ(t.size, (n - 1) * integral_subdivision(n) + 1);
  const std::vector<TfTable1D> rows = {test::ramp_tf(n), test::spike_tf(n), test::random_tf(n)};
  for (std::size_t j = 0; j < 3; ++j) {
    const PreintegrationIntegrals one = build_preintegration_integrals(rows[j], true, integral_subdivision(n));
    for (auto [sf, sb] : {std::pair{0.1, 0.7}, {0.45, 0.55}, {0.9, 0.2}}) {
      const PreintegratedSample a = integral_slab(t, sf, sb, 0.5 * double(j), 0.7);
      const PreintegratedSample b = integral_slab(one, sf, sb, 0.0, 0.7);
      EXPECT_LT(max_channel_difference(a, b), 1e-12) << "row " << j;
    }
  }
  // Half way between rows 0 and 1, T is the mean of theirs: the optical depth too.
  const auto depth = [](const PreintegratedSample& v) { return -std::log1p(-v.alpha); };
  const double mid = depth(integral_slab(t, 0.2, 0.8, 0.25, 1.0));
  const double d0 = depth(integral_slab(t, 0.2, 0.8, 0.0, 1.0)), d1 = depth(integral_slab(t, 0.2, 0.8, 0.5, 1.0));
  EXPECT_NEAR(mid, 0.5 * (d0 + d1), 1e-6 * (d0 + d1));
}

TEST(PreintegrationIntegrals, AnEditRecomputesOnlyItsRowsAndEqualsAFullBuild) {
  TfTable2D before = rows_of({test::ramp_tf(65), test::plateau_tf(65), test::random_tf(65), test::comb_tf(65)});
  PreintegrationIntegrals t = build_preintegration_integrals(before, true);
  TfTable2D after = before;
  after.at(20, 2).alpha = 0.125f;
  after.at(40, 2).color[1] = 0.75f;
  after.at(3, 0).shading = 0.0f;  // not pre-integrated: no row to recompute for it
  after.at(0, 3).alpha = 0.5f;     // the first and the last node: the bins at the row's ends
  after.at(64, 3).color[2] = 0.25f;
  EXPECT_EQ(update_preintegration_integrals(t, before, after, true), 2u);
  const PreintegrationIntegrals full = build_preintegration_integrals(after, true);
  EXPECT_EQ(t.rgba, full.rgba);
  EXPECT_EQ(t.indirect, full.indirect);
  // The indirect channels asked for now, or dropped: every row, as a full build.
  EXPECT_EQ(update_preintegration_integrals(t, after, after, false), 4u);
  EXPECT_TRUE(t.indirect.empty());
  EXPECT_EQ(t.rgba, full.rgba);
  // An edit of the indirect attenuation only changes rows when the indirect channels are kept.
  TfTable2D tinted = after;
  tinted.at(10, 1).indirect[0] = 0.5f;
  EXPECT_EQ(update_preintegration_integrals(t, after, tinted, false), 0u);
}

TEST(PreintegrationIntegrals, RefusesWhatItCannotIntegrate) {
  EXPECT_THROW(build_preintegration_integrals(test::zero_tf(1), false), Error);
  EXPECT_EQ(build_preintegration_integrals(test::ramp_tf(8), false, kAutomaticIntegralSubdivision).subdivision,
            integral_subdivision(8));  // 0 is automatic: ceil(510 / 7) = 73, at most 64
  EXPECT_EQ(integral_subdivision(8), 64u);
  EXPECT_EQ(integral_subdivision(256), 2u);
  EXPECT_EQ(integral_subdivision(4096), 1u);
  EXPECT_THROW(build_preintegration_integrals(test::ramp_tf(8), false, 65), Error);
  TfTable1D bad = test::ramp_tf(8);
  bad.entries[3].alpha = 1.5f;
  EXPECT_THROW(build_preintegration_integrals(bad, false), Error);
  bad = test::ramp_tf(8);
  bad.l0 = 0.0;
  EXPECT_THROW(build_preintegration_integrals(bad, false), Error);
  TfTable2D short_table = rows_of({test::ramp_tf(8), test::ramp_tf(8)});
  short_table.entries.pop_back();
  EXPECT_THROW(build_preintegration_integrals(short_table, false), Error);
  TfTable2D one_row = rows_of({test::ramp_tf(8)});
  EXPECT_THROW(build_preintegration_integrals(one_row, false), Error);
  // An update to a malformed TF throws too and names the TF.
  const TfTable2D good = rows_of({test::ramp_tf(8), test::ramp_tf(8)});
  PreintegrationIntegrals t = build_preintegration_integrals(good, false);
  TfTable2D nan = good;
  nan.at(2, 1).color[0] = std::nanf("");
  try {
    update_preintegration_integrals(t, good, nan, false);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("transfer function"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tfwb

namespace tfwb {
namespace {

// Sharp: some node's extinction jumps by more than ln 10 from its neighbour's.
TEST(PreintegrationIntegrals, SharpOneDimensionalTfsAreThoseWithAnExtinctionStepOfMoreThanLn10) {
  EXPECT_TRUE(is_sharp_for_a_table(test::spike_tf(256)));
  EXPECT_TRUE(is_sharp_for_a_table(test::plateau_tf(64)));
  EXPECT_TRUE(is_sharp_for_a_table(test::ramp_tf(256)));  // alpha = s reaches 1: the clamp's step at the end
  TfTable1D step;
  step.entries.resize(256);
  for (std::size_t i = 0; i < 256; ++i) step.entries[i].alpha = 0.99f * static_cast<float>(i) / 255.0f;
  EXPECT_FALSE(is_sharp_for_a_table(step));  // a smooth ramp to 0.99
  step.entries.assign(8, TfSample{});
  for (std::size_t i = 4; i < 8; ++i) step.entries[i].alpha = 0.89f;  // psi' steps by ln(1 / 0.11) = 2.21 < ln 10
  EXPECT_FALSE(is_sharp_for_a_table(step));
  for (std::size_t i = 4; i < 8; ++i) step.entries[i].alpha = 0.91f;  // 2.41 > ln 10
  EXPECT_TRUE(is_sharp_for_a_table(step));
}

TEST(PreintegrationIntegrals, SharpSubdivisionFillsARowOfAtMost16384Texels) {
  EXPECT_EQ(sharp_integral_subdivision(256), 64u);   // 16321 nodes
  EXPECT_EQ(sharp_integral_subdivision(1024), 16u);  // 16369
  EXPECT_EQ(sharp_integral_subdivision(2), 64u);     // the most the integrals take
  EXPECT_EQ(sharp_integral_subdivision(20000), 1u);  // finer TFs keep their own nodes
  // Automatic: a sharp 1D TF's integrals take it, a smooth one's the default.
  EXPECT_EQ(build_preintegration_integrals(test::spike_tf(256), false).subdivision, 64u);
  TfTable1D smooth = test::ramp_tf(256);
  for (TfSample& e : smooth.entries) e.alpha *= 0.9f;
  EXPECT_EQ(build_preintegration_integrals(smooth, false).subdivision, integral_subdivision(256));
  for (std::size_t n : {64u, 256u, 300u, 1024u, 4096u})
    EXPECT_LE((n - 1) * sharp_integral_subdivision(n) + 1, kMaxSharpIntegralNodes) << n;
}

}  // namespace
}  // namespace tfwb
