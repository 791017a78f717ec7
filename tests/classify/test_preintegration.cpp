// Pre-integration tables (seed ch. 19): the single-value reduction, the hard cases against the
// adaptive reference, the invariants of every table, local updates, 2D tables and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stop_token>
#include <string>

#include "classify/error.h"
#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/optical_model.h"
#include "support/test_preintegration_support.h"

namespace tfwb {
namespace {

using test::expect_invariants;
using test::hard_cases;
using test::hard_lengths;
using test::max_difference;

constexpr PreintegrationMethod kMethods[] = {PreintegrationMethod::Exact, PreintegrationMethod::Approximate,
                                             PreintegrationMethod::Reference};

// Exact against the reference, max abs over every float of a table. The requirement is 1e-5;
// in double precision the two agree to ~1e-13 (test_preintegration_bins), so the float tables
// differ by rounding only and a tenth of the requirement leaves ample margin.
constexpr double kExactTolerance = 1e-6;

const char* name(PreintegrationMethod m) {
  switch (m) {
    case PreintegrationMethod::Exact: return "exact";
    case PreintegrationMethod::Approximate: return "approximate";
    case PreintegrationMethod::Reference: return "reference";
  }
  return "?";
}

TfTable1D runs_tf() {
  // Runs of equal nodes (lengths 1..5) with different values.
  TfTable1D tf;
  const float alphas[] = {0.0f, 0.3f, 1.0f, 0.05f, 0.9999f, 0.6f};
  for (int run = 0; run < 6; ++run) {
    for (int k = 0; k <= run % 5; ++k) {
      TfSample e;
      e.alpha = alphas[run];
      e.color = {0.1f * run, 1.0f - 0.1f * run, 0.5f};
      e.indirect = {0.5f * alphas[run], 0.2f, 0.0f};
      tf.entries.push_back(e);
    }
  }
  return tf;
}

TEST(Preintegration, EqualFrontAndBackGiveTheSingleValueResultBitwise) {
  const TfTable1D tf = test::random_tf(12);
  for (const PreintegrationMethod m : kMethods) {
    for (const double d : hard_lengths()) {
      const PreintegrationTable t = build_preintegration_table(tf, d, m);
      for (std::size_t i = 0; i < tf.size(); ++i) {
        const TfSample& e = tf.entries[i];
        const double alpha = alpha_from_extinction(extinction_from_alpha(e.alpha, tf.l0), d);  // 1 - exp(-tau D)
        const float* v = &t.rgba[4 * t.index(i, i)];
        EXPECT_EQ(v[3], static_cast<float>(alpha)) << name(m) << " D=" << d << " node " << i;
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(v[c], static_cast<float>(e.color[c] * alpha)) << name(m) << " node " << i;
          EXPECT_EQ(t.indirect[3 * t.index(i, i) + c], static_cast<float>(corrected_alpha(e.indirect[c], tf.l0, d)));
        }
      }
    }
  }
}

TEST(Preintegration, EqualNeighboursGiveTheSingleValueResult) {
  const TfTable1D tf = runs_tf();
  const std::size_t n = tf.size();
  for (const PreintegrationMethod m : kMethods) {
    for (const double d : {0.01, 1.0, 30.0}) {
      const PreintegrationTable t = build_preintegration_table(tf, d, m);
      std::size_t checked = 0;
      for (std::size_t lo = 0; lo < n; ++lo) {
        for (std::size_t hi = lo + 1; hi < n; ++hi) {
          bool equal = true;
          for (std::size_t i = lo; i <= hi; ++i)
            equal = equal && tf.entries[i].alpha == tf.entries[lo].alpha && tf.entries[i].color == tf.entries[lo].color;
          if (!equal) continue;
          const TfSample& e = tf.entries[lo];
          const double alpha = corrected_alpha(e.alpha, tf.l0, d);
          for (const auto& [f, b] : {std::pair{lo, hi}, std::pair{hi, lo}}) {
            const PreintegratedSample v = t.at(f, b);
            // One bin: the same arithmetic as the single value (bitwise) for Exact and
            // Approximate; longer runs and the quadrature agree to float rounding.
            const double tol = hi == lo + 1 && m != PreintegrationMethod::Reference ? 0.0 : 2e-7;
            EXPECT_NEAR(v.alpha, static_cast<float>(alpha), tol) << name(m) << " D=" << d << " run " << lo << ".." << hi;
            for (int c = 0; c < 3; ++c)
              EXPECT_NEAR(v.color[c], static_cast<float>(e.color[c] * alpha), tol) << name(m) << " run " << lo << ".." << hi;
          }
          ++checked;
        }
      }
      EXPECT_GE(checked, 10u);
    }
  }
}

TEST(Preintegration, ZeroLengthAndTransparentTfGiveZeroEverywhere) {
  for (const PreintegrationMethod m : kMethods) {
    const PreintegrationTable empty = build_preintegration_table(test::zero_tf(16), 5.0, m);
    const PreintegrationTable thin = build_preintegration_table(test::random_tf(16), 0.0, m);
    for (const float v : empty.rgba) EXPECT_EQ(v, 0.0f) << name(m);
    for (const float v : thin.rgba) EXPECT_EQ(v, 0.0f) << name(m);
    for (const float v : thin.indirect) EXPECT_EQ(v, 0.0f) << name(m);
  }
}

TEST(Preintegration, SegmentCrossingASpikeGetsItsOpacityWhenBothEndsMissIt) {
  const std::size_t n = 32, m = test::spike_node(n);
  const TfTable1D tf = test::spike_tf(n);
  for (const PreintegrationMethod method : kMethods) {
    const PreintegrationTable t = build_preintegration_table(tf, 1.0, method);
    // Post-classification at either end sees nothing.
    EXPECT_EQ(t.at(m - 1, m - 1).alpha, 0.0);
    EXPECT_EQ(t.at(m + 1, m + 1).alpha, 0.0);
    for (const auto& [lo, hi] : {std::pair{m - 1, m + 1}, std::pair{m - 3, m + 2}, std::pair{std::size_t{0}, n - 1}}) {
      const double scale = static_cast<double>(n - 1);
      const PreintegratedSample ref = preintegrate_segment_reference(tf, lo / scale, hi / scale, 1.0);
      // The two bins around the spike hold optical depth 2 * mean(-ln(1 - a)) over a in [0, 0.999].
      const double a = 0.999f;  // mean of -ln(1 - a w) over w in [0, 1] is 1 + (1 - a) ln(1 - a) / a
      const double depth = 2.0 * (1.0 + (1.0 - a) * std::log1p(-a) / a) / static_cast<double>(hi - lo);
      EXPECT_NEAR(ref.alpha, -std::expm1(-depth), 1e-12);
      for (const auto& [f, b] : {std::pair{lo, hi}, std::pair{hi, lo}}) {
        const PreintegratedSample v = t.at(f, b);
        EXPECT_GT(v.alpha, 0.05) << name(method);
        EXPECT_NEAR(v.alpha, ref.alpha, 1e-6) << name(method);
        EXPECT_GT(v.color[0], 0.0) << name(method) << ": the spike's red is seen";
      }
    }
  }
}

// The exact method against the reference on every hard case and length, and how far the
// approximate method is off (printed: docs/preintegration.md quotes this table).
TEST(Preintegration, ExactMatchesReferenceOnHardCases) {
  const std::size_t n = 24;
  std::printf("%-8s %8s %14s %14s\n", "case", "D", "exact-ref", "approx-ref");
  for (const auto& hc : hard_cases(n)) {
    for (const double d : hard_lengths()) {
      const PreintegrationTable ref = build_preintegration_table(hc.tf, d, PreintegrationMethod::Reference);
      const PreintegrationTable exact = build_preintegration_table(hc.tf, d, PreintegrationMethod::Exact);
      const PreintegrationTable approx = build_preintegration_table(hc.tf, d, PreintegrationMethod::Approximate);
      const double e = max_difference(exact, ref), a = max_difference(approx, ref);
      std::printf("%-8s %8g %14.3g %14.3g\n", hc.name.c_str(), d, e, a);
      EXPECT_LE(e, kExactTolerance) << hc.name << " D=" << d;
      expect_invariants(ref, hc.name + " reference");
    }
  }
}

TEST(Preintegration, ExactMatchesReferenceOnALargerTable) {
  for (const TfTable1D& tf : {test::random_tf(48), test::plateau_tf(48)}) {
    const PreintegrationTable ref = build_preintegration_table(tf, 1.0, PreintegrationMethod::Reference);
    EXPECT_LE(max_difference(build_preintegration_table(tf, 1.0, PreintegrationMethod::Exact), ref), kExactTolerance);
  }
}

TEST(Preintegration, ExactMatchesReferenceWithOtherReferenceLengths) {
  TfTable1D tf = test::random_tf(20, 3);
  for (const double l0 : {0.25, 3.0}) {
    tf.l0 = l0;
    for (const double d : {0.1 * l0, 2.5 * l0, 40.0 * l0}) {
      const PreintegrationTable ref = build_preintegration_table(tf, d, PreintegrationMethod::Reference);
      const PreintegrationTable exact = build_preintegration_table(tf, d, PreintegrationMethod::Exact);
      EXPECT_LE(max_difference(exact, ref), kExactTolerance) << "l0=" << l0 << " D=" << d;
    }
  }
}

// |C_approx - C_exact| <= alpha (max c - min c over the segment) (1 - Z / (e^Z - 1)), Z the
// segment's optical depth (docs/preintegration.md): both are alpha times a mean colour, and the
// approximate weights tau differ from the exact tau exp(-D Phi) by at most that total variation.
TEST(Preintegration, ApproximateStaysWithinItsErrorBound) {
  const std::size_t n = 48;
  double worst_ratio = 0.0, worst_error = 0.0;
  for (const auto& hc : hard_cases(n)) {
    for (const double d : hard_lengths()) {
      const PreintegrationTable exact = build_preintegration_table(hc.tf, d, PreintegrationMethod::Exact);
      const PreintegrationTable approx = build_preintegration_table(hc.tf, d, PreintegrationMethod::Approximate);
      for (std::size_t b = 0; b < n; ++b) {
        for (std::size_t f = 0; f < n; ++f) {
          const PreintegratedSample e = exact.at(f, b), a = approx.at(f, b);
          EXPECT_NEAR(a.alpha, e.alpha, 2e-7) << "the opacities are both exact";
          const double z = -std::log1p(-std::min(e.alpha, 1.0));
          const double spread = std::isfinite(z) && z > 0.0 ? 1.0 - z / std::expm1(z) : (z > 0.0 ? 1.0 : 0.0);
          for (int c = 0; c < 3; ++c) {
            float lo = 1.0f, hi = 0.0f;
            for (std::size_t i = std::min(f, b); i <= std::max(f, b); ++i) {
              lo = std::min(lo, hc.tf.entries[i].color[c]);
              hi = std::max(hi, hc.tf.entries[i].color[c]);
            }
            const double bound = e.alpha * (hi - lo) * spread;
            const double err = std::abs(a.color[c] - e.color[c]);
            EXPECT_LE(err, bound + 3e-7) << hc.name << " D=" << d << " (" << f << ", " << b << ")";
            worst_error = std::max(worst_error, err);
            if (bound > 1e-3) worst_ratio = std::max(worst_ratio, err / bound);
          }
        }
      }
    }
  }
  std::printf("approximate: worst colour error %.3g, worst error / bound %.3g\n", worst_error, worst_ratio);
  EXPECT_GT(worst_error, 0.3) << "at high opacity the approximation is far off, or the test measures nothing";
}

TEST(Preintegration, EveryTableKeepsTheInvariants) {
  const std::size_t n = 32;
  for (const auto& hc : hard_cases(n)) {
    for (const PreintegrationMethod m : {PreintegrationMethod::Exact, PreintegrationMethod::Approximate}) {
      PreintegrationTable previous;
      for (const double d : {0.0, 1e-3, 0.1, 1.0, 10.0, 1e3, 1e6}) {
        const PreintegrationTable t = build_preintegration_table(hc.tf, d, m);
        expect_invariants(t, hc.name + " " + name(m) + " D=" + std::to_string(d));
        if (!previous.rgba.empty()) {
          std::size_t decreasing = 0;
          for (std::size_t k = 0; k < n * n; ++k) {
            decreasing += t.rgba[4 * k + 3] < previous.rgba[4 * k + 3];
            for (int c = 0; c < 3; ++c) decreasing += t.indirect[3 * k + c] < previous.indirect[3 * k + c];
          }
          EXPECT_EQ(decreasing, 0u) << hc.name << " " << name(m) << ": opacity must not decrease with D=" << d;
        }
        previous = t;
      }
    }
  }
}

TEST(Preintegration, RgbaIsInterleavedWithTheFrontIndexFastest) {
  const TfTable1D tf = test::random_tf(9);
  const PreintegrationTable t = build_preintegration_table(tf, 2.0);
  const std::vector<float> ind = t.indirect_rgba();
  ASSERT_EQ(ind.size(), t.rgba.size());
  // Row b = back index; within a row the front index runs.
  const std::size_t f = 2, b = 7;
  const PreintegratedSample v = t.at(f, b);
  EXPECT_EQ(t.rgba[4 * (f + 9 * b) + 3], static_cast<float>(v.alpha));
  EXPECT_EQ(t.rgba[4 * (f + 9 * b) + 0], static_cast<float>(v.color[0]));
  EXPECT_EQ(ind[4 * (f + 9 * b) + 1], static_cast<float>(v.indirect[1]));
  EXPECT_EQ(ind[4 * (f + 9 * b) + 3], static_cast<float>(v.alpha));
  // Front and back differ for colour: from the front the front colour dominates.
  const PreintegrationTable thick = build_preintegration_table(test::stripes_tf(9), 20.0);
  EXPECT_GT(thick.at(1, 2).color[0], 0.9);  // node 1 is red
  EXPECT_LT(thick.at(2, 1).color[0], 0.1);  // node 2 is not
}

// --- local update (seed 19.1) ---

TfTable1D edited(TfTable1D tf, std::size_t from, std::size_t to, unsigned seed) {
  const TfTable1D noise = test::random_tf(tf.size(), seed);
  for (std::size_t i = from; i <= to; ++i) tf.entries[i] = noise.entries[i];
  return tf;
}

TEST(Preintegration, LocalUpdateEqualsAFullRebuild) {
  struct Edit {
    std::size_t from, to;
  };
  for (const PreintegrationMethod m : kMethods) {
    const std::size_t n = m == PreintegrationMethod::Reference ? 16 : 40;  // keeps the quadrature fast
    const TfTable1D before = test::plateau_tf(n);
    for (const Edit edit : {Edit{n / 2, n / 2}, Edit{0, 0}, Edit{n - 1, n - 1}, Edit{3, 9}, Edit{n - 8, n - 2}}) {
      const double d = 2.0;
      const TfTable1D after = edited(before, edit.from, edit.to, 11 + static_cast<unsigned>(edit.from));
      const std::optional<ScalarInterval> range = changed_value_range(before, after);
      ASSERT_TRUE(range.has_value());
      PreintegrationTable updated = build_preintegration_table(before, d, m);
      const PreintegrationTable old = updated;
      update_preintegration_table(updated, after, range->lo, range->hi);
      const PreintegrationTable rebuilt = build_preintegration_table(after, d, m);
      const std::string what = std::string(name(m)) + " edit " + std::to_string(edit.from) + ".." + std::to_string(edit.to);
      if (m == PreintegrationMethod::Approximate) {
        EXPECT_LE(max_difference(updated, rebuilt), 1e-7) << what;
      } else {
        EXPECT_EQ(updated.rgba, rebuilt.rgba) << what;
        EXPECT_EQ(updated.indirect, rebuilt.indirect) << what;
      }
      EXPECT_GT(max_difference(updated, old), 1e-3) << what << ": the edit must show";
      // Entries whose segment misses the edit were left alone (they were not recomputed).
      std::size_t untouched = 0;
      for (std::size_t b = 0; b < n; ++b) {
        for (std::size_t f = 0; f < n; ++f) {
          const std::size_t lo = std::min(f, b), hi = std::max(f, b);
          if (hi + 1 >= edit.from && lo <= edit.to + 1) continue;
          ++untouched;
          const std::size_t k = updated.index(f, b);
          for (int c = 0; c < 4; ++c) ASSERT_EQ(updated.rgba[4 * k + c], old.rgba[4 * k + c]) << what;
        }
      }
      EXPECT_GT(untouched, 0u);
    }
  }
}

TEST(Preintegration, LocalUpdateOverTheWholeRangeIsAFullRebuild) {
  PreintegrationTable t = build_preintegration_table(test::ramp_tf(30), 3.0);
  const TfTable1D other = test::random_tf(30);
  update_preintegration_table(t, other, 0.0, 1.0);
  EXPECT_EQ(t.rgba, build_preintegration_table(other, 3.0).rgba);
}

TEST(Preintegration, ChangedValueRangeCoversTheBinsAroundTheEditedNodes) {
  const TfTable1D a = test::ramp_tf(11);
  EXPECT_FALSE(changed_value_range(a, a).has_value());
  TfTable1D b = a;
  b.entries[4].color[1] = 0.0f;
  const auto r = changed_value_range(a, b);
  ASSERT_TRUE(r.has_value());
  EXPECT_DOUBLE_EQ(r->lo, 0.3);
  EXPECT_DOUBLE_EQ(r->hi, 0.5);
  b.entries[10].alpha = 0.0f;
  EXPECT_DOUBLE_EQ(changed_value_range(a, b)->hi, 1.0);
  const auto whole = changed_value_range(a, test::ramp_tf(12));
  ASSERT_TRUE(whole.has_value());
  EXPECT_EQ(whole->lo, 0.0);
  EXPECT_EQ(whole->hi, 1.0);
}

// --- 2D TFs ---

TfTable2D two_d_tf(std::size_t value_bins, std::size_t gradient_bins) {
  TfTable2D tf;
  tf.value_bins = value_bins;
  tf.gradient_bins = gradient_bins;
  tf.entries.resize(value_bins * gradient_bins);
  const TfTable1D noise = test::random_tf(value_bins * gradient_bins, 5);
  for (std::size_t j = 0; j < gradient_bins; ++j)
    for (std::size_t i = 0; i < value_bins; ++i) tf.at(i, j) = noise.entries[i + value_bins * j];
  return tf;
}

TEST(Preintegration2D, SlicesEqualThe1DTableOfTheSameTfSlice) {
  const TfTable2D tf = two_d_tf(16, 5);
  for (const std::size_t g : {std::size_t{5}, std::size_t{3}, std::size_t{8}}) {
    const PreintegrationTable3D t = build_preintegration_table_2d(tf, 1.5, g);
    ASSERT_EQ(t.gradient_bins(), g);
    const std::vector<float> rgba = t.rgba();
    ASSERT_EQ(rgba.size(), 4 * 16 * 16 * g);
    for (std::size_t j = 0; j < g; ++j) {
      const TfTable1D slice = gradient_slice(tf, static_cast<double>(j) / static_cast<double>(g - 1));
      const PreintegrationTable one = build_preintegration_table(slice, 1.5);
      EXPECT_EQ(t.slices[j].rgba, one.rgba) << "slice " << j << " of " << g;
      EXPECT_EQ(t.slices[j].indirect, one.indirect);
      EXPECT_TRUE(std::equal(one.rgba.begin(), one.rgba.end(), rgba.begin() + static_cast<std::ptrdiff_t>(4 * 16 * 16 * j)));
    }
  }
  // On a row the slice is the row itself.
  const TfTable1D row = gradient_slice(tf, 0.75);
  for (std::size_t i = 0; i < 16; ++i) {
    EXPECT_EQ(row.entries[i].alpha, tf.at(i, 3).alpha);
    EXPECT_EQ(row.entries[i].color, tf.at(i, 3).color);
  }
  // Between rows it is the linear blend.
  const TfTable1D between = gradient_slice(tf, 0.125);
  EXPECT_NEAR(between.entries[7].alpha, 0.5f * (tf.at(7, 0).alpha + tf.at(7, 1).alpha), 1e-6);
}

// The GL layout filled into memory a texture no longer needs (scene/document_scene.cpp recycles
// the last one): the same floats whatever the buffer held or how large it was.
TEST(Preintegration2D, TheLayoutFilledIntoRecycledMemoryIsTheSame) {
  const PreintegrationTable3D table = build_preintegration_table_2d(two_d_tf(16, 5), 1.5, 5);
  for (const std::size_t held : {std::size_t{0}, table.rgba().size(), 3 * table.rgba().size()}) {
    std::vector<float> rgba(held, std::nanf("")), indirect(held / 2, -1.f);
    table.rgba(rgba);
    table.indirect_rgba(indirect);
    EXPECT_EQ(rgba, table.rgba()) << held;
    EXPECT_EQ(indirect, table.indirect_rgba()) << held;
  }
}

TEST(Preintegration2D, AStopTokenEndsTheBuildAndANeverStoppedOneGivesTheSameTable) {
  const TfTable2D tf = two_d_tf(16, 5);
  std::stop_source stopped;
  stopped.request_stop();
  EXPECT_FALSE(build_preintegration_table_2d(tf, 1.5, 5, stopped.get_token()).has_value());
  const std::stop_source running;
  const auto table = build_preintegration_table_2d(tf, 1.5, 5, running.get_token());
  ASSERT_TRUE(table.has_value());
  EXPECT_EQ(table->rgba(), build_preintegration_table_2d(tf, 1.5, 5).rgba());
  EXPECT_EQ(table->indirect_rgba(), build_preintegration_table_2d(tf, 1.5, 5).indirect_rgba());
}

// --- bad input ---

TEST(Preintegration, MalformedInputIsAClearError) {
  TfTable1D tf = test::ramp_tf(8);
  const auto expect_error = [](auto&& f, const std::string& words) {
    try {
      f();
      ADD_FAILURE() << "no error; expected one about " << words;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    }
  };
  TfTable1D bad = tf;
  bad.entries[3].alpha = 1.5f;
  expect_error([&] { build_preintegration_table(bad, 1.0); }, "entry 3");
  bad = tf;
  bad.entries[5].color[1] = std::numeric_limits<float>::quiet_NaN();
  expect_error([&] { build_preintegration_table(bad, 1.0); }, "colour is nan");
  bad = tf;
  bad.entries[2].indirect[0] = -0.1f;
  expect_error([&] { build_preintegration_table(bad, 1.0); }, "indirect attenuation");
  bad.entries.resize(1);
  expect_error([&] { build_preintegration_table(bad, 1.0); }, "at least 2");
  bad = tf;
  bad.l0 = 0.0;
  expect_error([&] { build_preintegration_table(bad, 1.0); }, "reference length");
  expect_error([&] { build_preintegration_table(tf, -1.0); }, "slab length");
  expect_error([&] { build_preintegration_table(tf, std::nan("")); }, "slab length");
  expect_error([&] { build_preintegration_table(tf, 1e7); }, "slab length");
  PreintegrationTable t = build_preintegration_table(tf, 1.0);
  expect_error([&] { update_preintegration_table(t, test::ramp_tf(9), 0.0, 1.0); }, "rebuild");
  expect_error([&] { update_preintegration_table(t, tf, 0.6, 0.2); }, "empty");
  TfTable2D tf2 = two_d_tf(8, 4);
  expect_error([&] { build_preintegration_table_2d(tf2, 1.0, 1); }, "gradient");
  tf2.entries.pop_back();
  expect_error([&] { build_preintegration_table_2d(tf2, 1.0, 4); }, "entries");
}

}  // namespace
}  // namespace tfwb
