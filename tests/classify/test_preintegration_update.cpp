// Incremental pre-integration (classify/preintegration/preintegration_update.h): after a TF edit the table
// equals a full build bit for bit, only the entries the edit can change are recomputed, and
// a change of size, l0, slab length, method or gradient nodes rebuilds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>

#include "classify/error.h"
#include "classify/preintegration/preintegration_update.h"
#include "support/test_preintegration_support.h"

namespace tfwb {
namespace {

constexpr double kLength = 1.5;  // slab length in units of l0

using NodeSpan = std::pair<std::size_t, std::size_t>;  // first and last edited node

// `tf` with nodes from..to replaced by random values.
TfTable1D edited(TfTable1D tf, std::size_t from, std::size_t to, unsigned seed) {
  const TfTable1D noise = test::random_tf(tf.size(), seed);
  for (std::size_t i = from; i <= to; ++i) tf.entries[i] = noise.entries[i];
  return tf;
}

void expect_bitwise_equal(const PreintegrationTable& a, const PreintegrationTable& b, const std::string& what) {
  ASSERT_EQ(a.size, b.size) << what;
  EXPECT_EQ(a.rgba, b.rgba) << what;
  EXPECT_EQ(a.indirect, b.indirect) << what;
}

// Can entry (f, b) change when nodes first..last change? (The rule of preintegration_update.h.)
bool can_change(std::size_t f, std::size_t b, std::size_t first, std::size_t last) {
  if (f == b) return first <= f && f <= last;
  return std::min(f, b) <= last && std::max(f, b) >= first;
}

// Random local edits, one after another through the cache, against a full build each time.
TEST(PreintegrationUpdate, RandomLocalEditsEqualAFullRebuild) {
  for (const PreintegrationMethod method : {PreintegrationMethod::Exact, PreintegrationMethod::Reference}) {
    const std::size_t n = method == PreintegrationMethod::Reference ? 12 : 64;  // the reference is O(N^3)
    const int edits = method == PreintegrationMethod::Reference ? 6 : 40;
    std::mt19937 rng(3);
    TfTable1D tf = test::plateau_tf(n);
    PreintegrationCache cache;
    cache.table(tf, kLength, method);
    for (int e = 0; e < edits; ++e) {
      std::uniform_int_distribution<std::size_t> node(0, n - 1), width(0, n / 6);
      const std::size_t from = node(rng), to = std::min(n - 1, from + width(rng));
      tf = edited(tf, from, to, 100 + static_cast<unsigned>(e));
      const PreintegrationTable& t = cache.table(tf, kLength, method);
      EXPECT_FALSE(cache.last_update().rebuilt);
      EXPECT_EQ(cache.last_update().tables_updated, 1u);
      expect_bitwise_equal(t, build_preintegration_table(tf, kLength, method),
                           "edit " + std::to_string(e) + ": nodes " + std::to_string(from) + ".." + std::to_string(to));
    }
  }
}

// Edits at s = 0 and s = 1, over the whole range, of two neighbours, and a hard TF.
TEST(PreintegrationUpdate, EditsAtTheEndsAndOverTheWholeRangeEqualAFullRebuild) {
  constexpr std::size_t n = 40;
  for (const TfTable1D& before : {test::plateau_tf(n), test::comb_tf(n), test::spike_tf(n)}) {
    const NodeSpan spans[] = {{0, 0}, {n - 1, n - 1}, {0, n - 1}, {0, 1}, {n - 2, n - 1}, {17, 18}};
    for (const auto& [from, to] : spans) {
      const TfTable1D after = edited(before, from, to, 7 + static_cast<unsigned>(from + to));
      PreintegrationTable t = build_preintegration_table(before, kLength);
      const PreintegrationUpdate u = update_preintegration(t, before, after);
      EXPECT_FALSE(u.rebuilt);
      expect_bitwise_equal(t, build_preintegration_table(after, kLength), std::to_string(from) + ".." + std::to_string(to));
    }
  }
}

// A TF without indirect channels leaves them out of the compositions (preint::EntrySelection);
// edits that give some nodes indirect attenuation and take it away again must still give the
// full build's table, zeros included, with the kept slabs and without.
TEST(PreintegrationUpdate, IndirectChannelsAddedAndRemovedEqualAFullRebuild) {
  constexpr std::size_t n = 48;
  const TfTable1D without = test::comb_tf(n);  // no indirect attenuation anywhere
  TfTable1D with = without;
  for (std::size_t i = 20; i <= 23; ++i) with.entries[i].indirect = {0.6f, 0.0f, 0.25f};
  TfTable1D elsewhere = without;
  elsewhere.entries[40].alpha = 0.3f;  // an edit away from the nodes that had indirect
  const TfTable1D steps[] = {without, with, without, with, elsewhere, without};
  PreintegrationCache cache;
  PreintegrationTable uncached = build_preintegration_table(steps[0], kLength);
  cache.table(steps[0], kLength);
  for (std::size_t e = 1; e < std::size(steps); ++e) {
    const PreintegrationTable full = build_preintegration_table(steps[e], kLength);
    const PreintegrationTable& t = cache.table(steps[e], kLength);
    EXPECT_FALSE(cache.last_update().rebuilt);
    expect_bitwise_equal(t, full, "kept slabs, step " + std::to_string(e));
    update_preintegration(uncached, steps[e - 1], steps[e]);
    expect_bitwise_equal(uncached, full, "step " + std::to_string(e));
  }
  // The steps without indirect attenuation have a table of zero indirect opacities; with it, not.
  const auto any_indirect = [](const PreintegrationTable& t) {
    return std::any_of(t.indirect.begin(), t.indirect.end(), [](float v) { return v != 0.f; });
  };
  EXPECT_FALSE(any_indirect(build_preintegration_table(without, kLength)));
  EXPECT_TRUE(any_indirect(build_preintegration_table(with, kLength)));
}

TEST(PreintegrationUpdate, NoOpAndShadingOnlyEditsRecomputeNothing) {
  const TfTable1D tf = test::random_tf(30);
  PreintegrationCache cache;
  const PreintegrationTable before = cache.table(tf, kLength);
  EXPECT_TRUE(cache.last_update().rebuilt);
  cache.table(tf, kLength);
  EXPECT_FALSE(cache.last_update().rebuilt);
  EXPECT_EQ(cache.last_update().tables_updated, 0u);
  // The shading weight is not pre-integrated.
  TfTable1D shaded = tf;
  shaded.entries[12].shading = 0.25f;
  const PreintegrationTable& t = cache.table(shaded, kLength);
  EXPECT_EQ(cache.last_update().tables_updated, 0u);
  expect_bitwise_equal(t, before, "shading only");
  expect_bitwise_equal(t, build_preintegration_table(shaded, kLength), "shading only, fresh");
}

// Entries the edit cannot change are not even recomputed: they keep a NaN planted before.
TEST(PreintegrationUpdate, OnlyTheEntriesAnEditCanChangeAreRecomputed) {
  constexpr std::size_t n = 32;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (const PreintegrationMethod method : {PreintegrationMethod::Exact, PreintegrationMethod::Approximate}) {
    const NodeSpan spans[] = {{0, 0}, {n - 1, n - 1}, {10, 10}, {5, 12}};
    for (const auto& [first, last] : spans) {
      const TfTable1D before = test::ramp_tf(n), after = edited(before, first, last, 21);
      PreintegrationTable t = build_preintegration_table(before, kLength, method);
      for (std::size_t b = 0; b < n; ++b)
        for (std::size_t f = 0; f < n; ++f)
          if (!can_change(f, b, first, last)) t.rgba[4 * t.index(f, b)] = nan;
      update_preintegration(t, before, after);
      const PreintegrationTable fresh = build_preintegration_table(after, kLength, method);
      std::size_t kept = 0;
      for (std::size_t b = 0; b < n; ++b) {
        for (std::size_t f = 0; f < n; ++f) {
          const float v = t.rgba[4 * t.index(f, b)];
          if (!can_change(f, b, first, last)) {
            ASSERT_TRUE(std::isnan(v)) << "entry (" << f << ", " << b << ") was recomputed; edit " << first << ".." << last;
            ++kept;
          } else {
            ASSERT_NEAR(v, fresh.rgba[4 * fresh.index(f, b)], method == PreintegrationMethod::Exact ? 0.0 : 1e-7)
                << "entry (" << f << ", " << b << ")";
          }
        }
      }
      EXPECT_GT(kept, n) << "edit " << first << ".." << last;  // a local edit leaves most of the table alone
    }
  }
}

TEST(PreintegrationUpdate, OtherSizeL0LengthOrMethodRebuilds) {
  const TfTable1D tf = test::random_tf(24);
  PreintegrationCache cache;
  cache.table(tf, kLength);
  const auto expect_rebuilt = [&](const TfTable1D& next, double length, PreintegrationMethod method, const char* what) {
    const PreintegrationTable& t = cache.table(next, length, method);
    EXPECT_TRUE(cache.last_update().rebuilt) << what;
    expect_bitwise_equal(t, build_preintegration_table(next, length, method), what);
  };
  expect_rebuilt(test::random_tf(31), kLength, PreintegrationMethod::Exact, "size");
  TfTable1D other_l0 = test::random_tf(31);
  other_l0.l0 = 0.5;
  expect_rebuilt(other_l0, kLength, PreintegrationMethod::Exact, "l0");
  expect_rebuilt(other_l0, 2.0 * kLength, PreintegrationMethod::Exact, "length");
  expect_rebuilt(other_l0, 2.0 * kLength, PreintegrationMethod::Approximate, "method");
  // The free function rebuilds on a size change too.
  PreintegrationTable t = build_preintegration_table(tf, kLength);
  EXPECT_TRUE(update_preintegration(t, tf, test::ramp_tf(9)).rebuilt);
  expect_bitwise_equal(t, build_preintegration_table(test::ramp_tf(9), kLength), "free function, size");
}

TEST(PreintegrationUpdate, MalformedTfIsAnErrorAndTheNextCallRebuilds) {
  const TfTable1D tf = test::random_tf(20);
  PreintegrationCache cache;
  cache.table(tf, kLength);
  TfTable1D bad = tf;
  bad.entries[4].alpha = 1.5f;
  EXPECT_THROW(cache.table(bad, kLength), Error);
  PreintegrationTable t = build_preintegration_table(tf, kLength);
  EXPECT_THROW(update_preintegration(t, tf, bad), Error);
  expect_bitwise_equal(t, build_preintegration_table(tf, kLength), "left as it was");
  const TfTable1D next = edited(tf, 3, 5, 9);
  cache.table(next, kLength);
  EXPECT_TRUE(cache.last_update().rebuilt);
}

// The cache keeps the Exact method's bin slabs between edits (classify/preintegration/detail/preintegration_slabs.h);
// whatever came between (a rebuild for another length, a refused TF, a 2D table), the next
// edit's table is still the full build's.
TEST(PreintegrationUpdate, KeptSlabsFollowRebuildsRefusalsAndTwoDimensionalTables) {
  constexpr std::size_t n = 48;
  PreintegrationCache cache;
  TfTable1D tf = test::plateau_tf(n);
  double length = kLength;
  unsigned seed = 50;
  const auto edit_and_check = [&](const char* what) {
    for (int e = 0; e < 3; ++e) {
      tf = edited(tf, 5 + 7 * e, 9 + 7 * e, ++seed);
      const PreintegrationTable& t = cache.table(tf, length);
      expect_bitwise_equal(t, build_preintegration_table(tf, length), std::string(what) + ", edit " + std::to_string(e));
    }
  };
  cache.table(tf, length);
  edit_and_check("first edits");
  length = 0.25 * kLength;
  cache.table(tf, length);
  EXPECT_TRUE(cache.last_update().rebuilt);
  edit_and_check("after a rebuild for another length");
  TfTable1D bad = tf;
  bad.entries[3].alpha = -0.5f;
  EXPECT_THROW(cache.table(bad, length), Error);
  cache.table(tf, length);
  edit_and_check("after a refused TF");
  TfTable2D two_d;
  two_d.value_bins = n;
  two_d.gradient_bins = 2;
  two_d.entries = test::random_tf(2 * n, 77).entries;
  cache.table(two_d, length, 2);
  cache.table(tf, length);
  EXPECT_TRUE(cache.last_update().rebuilt);
  edit_and_check("after a 2D table");
}

// --- 2D TFs: one table per gradient node ---

TfTable2D random_tf_2d(std::size_t value_bins, std::size_t gradient_bins, unsigned seed) {
  TfTable2D tf;
  tf.value_bins = value_bins;
  tf.gradient_bins = gradient_bins;
  tf.entries = test::random_tf(value_bins * gradient_bins, seed).entries;
  return tf;
}

// Rows j0..j1, nodes i0..i1 replaced by random values.
TfTable2D edited_2d(TfTable2D tf, std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1, unsigned seed) {
  const TfTable2D noise = random_tf_2d(tf.value_bins, tf.gradient_bins, seed);
  for (std::size_t j = j0; j <= j1; ++j)
    for (std::size_t i = i0; i <= i1; ++i) tf.at(i, j) = noise.at(i, j);
  return tf;
}

void expect_bitwise_equal(const PreintegrationTable3D& a, const PreintegrationTable3D& b, const std::string& what) {
  ASSERT_EQ(a.gradient_bins(), b.gradient_bins()) << what;
  for (std::size_t j = 0; j < a.gradient_bins(); ++j) expect_bitwise_equal(a.slices[j], b.slices[j], what + ", node " + std::to_string(j));
}

TEST(PreintegrationUpdate2D, RandomLocalEditsEqualAFullRebuild) {
  constexpr std::size_t ns = 24, ng = 6;
  std::mt19937 rng(5);
  // G = the TF's rows (what the renderer uses), fewer and more nodes (slices blend rows).
  for (const std::size_t g : {ng, std::size_t{4}, std::size_t{11}}) {
    TfTable2D tf = random_tf_2d(ns, ng, 1);
    PreintegrationCache cache;
    cache.table(tf, kLength, g);
    for (int e = 0; e < 12; ++e) {
      std::uniform_int_distribution<std::size_t> node(0, ns - 1), row(0, ng - 1);
      const std::size_t i0 = node(rng), i1 = std::min(ns - 1, i0 + 4), j0 = row(rng), j1 = std::min(ng - 1, j0 + e % 3);
      tf = edited_2d(tf, i0, i1, j0, j1, 50 + static_cast<unsigned>(e));
      const PreintegrationTable3D& t = cache.table(tf, kLength, g);
      const std::string what = "G " + std::to_string(g) + ", edit " + std::to_string(e);
      EXPECT_FALSE(cache.last_update().rebuilt) << what;
      if (g == ng) {
        EXPECT_EQ(cache.last_update().tables_updated, j1 - j0 + 1) << what;  // the edited rows only
      }
      expect_bitwise_equal(t, build_preintegration_table_2d(tf, kLength, g), what);
    }
  }
}

TEST(PreintegrationUpdate2D, UnchangedNodesAndEntriesAreNotRecomputed) {
  constexpr std::size_t ns = 20, ng = 5, first = 8, last = 10, row = 3;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const TfTable2D before = random_tf_2d(ns, ng, 2), after = edited_2d(before, first, last, row, row, 3);
  PreintegrationTable3D t = build_preintegration_table_2d(before, kLength, ng);
  for (std::size_t j = 0; j < ng; ++j)
    for (std::size_t b = 0; b < ns; ++b)
      for (std::size_t f = 0; f < ns; ++f)
        if (j != row || !can_change(f, b, first, last)) t.slices[j].rgba[4 * t.slices[j].index(f, b)] = nan;
  const PreintegrationUpdate u = update_preintegration(t, before, after);
  EXPECT_FALSE(u.rebuilt);
  EXPECT_EQ(u.tables_updated, 1u);
  const PreintegrationTable3D fresh = build_preintegration_table_2d(after, kLength, ng);
  for (std::size_t j = 0; j < ng; ++j)
    for (std::size_t b = 0; b < ns; ++b)
      for (std::size_t f = 0; f < ns; ++f) {
        const float v = t.slices[j].rgba[4 * t.slices[j].index(f, b)];
        if (j != row || !can_change(f, b, first, last)) {
          ASSERT_TRUE(std::isnan(v)) << "node " << j << " entry (" << f << ", " << b << ") was recomputed";
        } else {
          ASSERT_EQ(v, fresh.slices[j].rgba[4 * fresh.slices[j].index(f, b)]) << "node " << j << " entry (" << f << ", " << b << ")";
        }
      }
}

TEST(PreintegrationUpdate2D, OtherSizeL0LengthOrGradientNodesRebuild) {
  PreintegrationCache cache;
  cache.table(random_tf_2d(16, 4, 1), kLength, 4);
  const auto expect_rebuilt = [&](const TfTable2D& tf, double length, std::size_t g, const char* what) {
    const PreintegrationTable3D& t = cache.table(tf, length, g);
    EXPECT_TRUE(cache.last_update().rebuilt) << what;
    expect_bitwise_equal(t, build_preintegration_table_2d(tf, length, g), what);
  };
  expect_rebuilt(random_tf_2d(18, 4, 2), kLength, 4, "value bins");
  expect_rebuilt(random_tf_2d(18, 5, 2), kLength, 5, "gradient bins");
  TfTable2D other_l0 = random_tf_2d(18, 5, 2);
  other_l0.l0 = 2.0;
  expect_rebuilt(other_l0, kLength, 5, "l0");
  expect_rebuilt(other_l0, 0.5 * kLength, 5, "length");
  expect_rebuilt(other_l0, 0.5 * kLength, 3, "gradient nodes");
  // From a 1D table to a 2D one and back.
  cache.table(test::random_tf(16), kLength);
  EXPECT_TRUE(cache.last_update().rebuilt);
  cache.table(other_l0, 0.5 * kLength, 3);
  EXPECT_TRUE(cache.last_update().rebuilt);
}

// A stop between gradient nodes leaves the cache without a table; the next call builds the
// edited TF's table whole and equals a full build.
TEST(PreintegrationUpdate2D, AStopMidwayLeavesNoTableAndTheNextCallRebuilds) {
  TfTable2D tf = random_tf_2d(16, 6, 1);
  PreintegrationCache cache;
  cache.table(tf, kLength, 6);
  tf = edited_2d(tf, 2, 12, 0, 5, 9);  // every row
  std::stop_source stop;
  stop.request_stop();
  EXPECT_EQ(cache.table(tf, kLength, 6, stop.get_token()), nullptr);
  EXPECT_TRUE(cache.last_update().stopped);
  const PreintegrationTable3D* t = cache.table(tf, kLength, 6, std::stop_source().get_token());
  ASSERT_NE(t, nullptr);
  EXPECT_TRUE(cache.last_update().rebuilt);
  EXPECT_FALSE(cache.last_update().stopped);
  expect_bitwise_equal(*t, build_preintegration_table_2d(tf, kLength, 6), "after the stop");

  // A stop before the first table: none, then a whole one.
  PreintegrationCache fresh;
  EXPECT_EQ(fresh.table(tf, kLength, 6, stop.get_token()), nullptr);
  expect_bitwise_equal(fresh.table(tf, kLength, 6), build_preintegration_table_2d(tf, kLength, 6), "fresh");

  // update_preintegration itself says it stopped.
  PreintegrationTable3D table = build_preintegration_table_2d(tf, kLength, 6);
  EXPECT_TRUE(update_preintegration(table, tf, edited_2d(tf, 0, 3, 0, 5, 10), stop.get_token()).stopped);
}

}  // namespace
}  // namespace tfwb
