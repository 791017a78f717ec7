// The opacity-corrected TF table (classify/tf/corrected_tf_table.h), read with linear
// interpolation or at the entry nearest s: either way it stays within its tolerance of the
// optical model (interpolate alpha and colour between nodes, then correct the opacity), its
// nodes are exact, it subdivides only as much as the bound needs, and it refuses what it cannot
// bound or would make too large.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "classify/tf/corrected_tf_table.h"
#include "classify/tf/optical_model.h"
#include "support/test_preintegration_support.h"

namespace tfwb {
namespace {

constexpr double kTolerance = 1e-5;         // linear reads (the renderer's)
constexpr double kNearestTolerance = 1e-3;  // nearest reads (the renderer's at D >= l0)
constexpr double kFloat = 1e-7;             // the table's float rounding, on top of a bound

// The table read at s as a linear-filtering lookup does (in double: the test measures the
// table, not float rounding).
std::array<double, 4> read_linear(const CorrectedTfTable& t, double s) {
  const double u = std::clamp(s, 0.0, 1.0) * static_cast<double>(t.size() - 1);
  const std::size_t j = std::min(static_cast<std::size_t>(u), t.size() - 2);
  const double w = u - static_cast<double>(j);
  std::array<double, 4> v{};
  for (int c = 0; c < 4; ++c) v[c] = t.rgba[4 * j + c] + (t.rgba[4 * (j + 1) + c] - static_cast<double>(t.rgba[4 * j + c])) * w;
  return v;
}

// The entry nearest s, as the shader's texelFetch(round(s (size - 1))).
std::array<double, 4> read_nearest(const CorrectedTfTable& t, double s) {
  const std::size_t j = static_cast<std::size_t>(std::clamp(s, 0.0, 1.0) * static_cast<double>(t.size() - 1) + 0.5);
  return {t.rgba[4 * j], t.rgba[4 * j + 1], t.rgba[4 * j + 2], t.rgba[4 * j + 3]};
}

// The model at s: alpha and colour linear between the TF's nodes, alpha corrected to `length`.
std::array<double, 4> model(const TfTable1D& tf, double s, double length) {
  const double u = s * static_cast<double>(tf.size() - 1);
  const std::size_t m = std::min(static_cast<std::size_t>(u), tf.size() - 2);
  const double w = u - static_cast<double>(m);
  const TfSample& a = tf.entries[m];
  const TfSample& b = tf.entries[m + 1];
  std::array<double, 4> v{};
  for (int c = 0; c < 3; ++c) v[c] = a.color[c] + (static_cast<double>(b.color[c]) - a.color[c]) * w;
  v[3] = corrected_alpha(a.alpha + (static_cast<double>(b.alpha) - a.alpha) * w, tf.l0, length);
  return v;
}

// The largest deviation from the model over s, 16 points per table entry.
double max_alpha_error(const CorrectedTfTable& t, const TfTable1D& tf, double length, double* max_colour_error) {
  double worst = 0.0, colour = 0.0;
  const std::size_t points = 16 * t.size();
  for (std::size_t i = 0; i <= points; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(points);
    const std::array<double, 4> got = read_linear(t, s), want = model(tf, s, length);
    worst = std::max(worst, std::abs(got[3] - want[3]));
    for (int c = 0; c < 3; ++c) colour = std::max(colour, std::abs(got[c] - want[c]));
  }
  if (max_colour_error) *max_colour_error = colour;
  return worst;
}

struct Deviation {
  double alpha = 0.0;          // |alpha_table - alpha_model|
  double premultiplied = 0.0;  // |c_table alpha_table - c_model alpha_model|, per channel
};

// The largest deviation of nearest reads from the model over s, 16 points per table entry (a point half-way
// between two entries, where the nearest one changes, is among them).
Deviation deviation(const CorrectedTfTable& t, const TfTable1D& tf, double length) {
  Deviation d;
  const std::size_t points = 16 * (t.size() - 1);
  for (std::size_t i = 0; i <= points; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(points);
    const std::array<double, 4> got = read_nearest(t, s), want = model(tf, s, length);
    d.alpha = std::max(d.alpha, std::abs(got[3] - want[3]));
    for (int c = 0; c < 3; ++c) d.premultiplied = std::max(d.premultiplied, std::abs(got[c] * got[3] - want[c] * want[3]));
  }
  return d;
}

TfTable1D steep_ramp_tf() {  // the engine preset's kind: 0 -> 0.85 over 20 of 256 nodes, then 0.95
  TfTable1D tf;
  tf.entries.resize(256);
  for (std::size_t i = 0; i < 256; ++i) {
    const double s = static_cast<double>(i) / 255.0;
    tf.entries[i].alpha = static_cast<float>(s < 0.74 ? 0.0 : s < 0.82 ? 0.85 * (s - 0.74) / 0.08 : 0.85 + 0.1 * (s - 0.82) / 0.18);
    tf.entries[i].color = {static_cast<float>(s), 0.5f, static_cast<float>(1.0 - s)};
  }
  return tf;
}

TEST(CorrectedTfTable, StaysWithinItsToleranceOfTheModelAndKeepsTheColours) {
  const TfTable1D tfs[] = {steep_ramp_tf(), test::random_tf(64, 5), test::stripes_tf(32), test::ramp_tf(48)};
  int tables = 0;
  for (const TfTable1D& tf : tfs) {
    for (const double r : {0.25, 0.5, 0.58, 1.0, 1.72, 2.0, 3.5}) {
      const double length = r * tf.l0;
      const std::optional<CorrectedTfTable> t = corrected_tf_table(tf, length, kTolerance, 1 << 16);
      if (!t) continue;  // an opacity ramp into the clamp (ramp_tf's last bin)
      ++tables;
      double colour = 0.0;
      EXPECT_LE(max_alpha_error(*t, tf, length, &colour), kTolerance) << "r = " << r << ", R = " << t->subdivisions;
      EXPECT_LT(colour, 1e-6) << "r = " << r;
      EXPECT_EQ(t->size(), t->subdivisions * (tf.size() - 1) + 1);
      // Every R-th entry is a node, its opacity corrected exactly.
      for (std::size_t i = 0; i < tf.size(); ++i)
        ASSERT_FLOAT_EQ(t->rgba[4 * i * t->subdivisions + 3], static_cast<float>(corrected_alpha(tf.entries[i].alpha, tf.l0, length)));
    }
  }
  EXPECT_GE(tables, 20);
}

// The subdivision is what the bound asks for, not more: the table at R - 1 would miss the
// tolerance somewhere (for the steep ramp, whose bins curve most), and the node grid alone
// misses it by far.
TEST(CorrectedTfTable, SubdividesOnlyAsMuchAsTheToleranceNeeds) {
  const TfTable1D tf = steep_ramp_tf();
  for (const double r : {0.5, 1.72}) {
    const std::optional<CorrectedTfTable> t = corrected_tf_table(tf, r, kTolerance, 1 << 16);
    ASSERT_TRUE(t);
    EXPECT_GT(t->subdivisions, 2u) << r;
    EXPECT_LE(t->subdivisions, 16u) << r;  // 4081 entries: what the renderer allows
    const std::optional<CorrectedTfTable> coarse = corrected_tf_table(tf, r, kTolerance * 100.0, 1 << 16);
    ASSERT_TRUE(coarse);
    EXPECT_LT(coarse->subdivisions, t->subdivisions);
    EXPECT_GT(max_alpha_error(*coarse, tf, r, nullptr), kTolerance) << r;
  }
}

TEST(CorrectedTfTable, LinearCorrectionAndConstantOpacityNeedNoSubdivision) {
  const TfTable1D steep = steep_ramp_tf();
  const std::optional<CorrectedTfTable> unit = corrected_tf_table(steep, steep.l0, kTolerance, 256);
  ASSERT_TRUE(unit);  // D = l0: alpha_D = alpha
  EXPECT_EQ(unit->subdivisions, 1u);
  TfTable1D flat = test::stripes_tf(32);  // alpha 0.95 everywhere, colours alternating
  const std::optional<CorrectedTfTable> t = corrected_tf_table(flat, 0.3, kTolerance, 32);
  ASSERT_TRUE(t);
  EXPECT_EQ(t->subdivisions, 1u);
}

// An opacity ramp into the clamp: |f''| grows as (1 - a)^(r - 2) toward it, so for r < 2 the
// grid gets very fine (more entries than a renderer allows), while r >= 2 flattens it; the
// entry limit is kept.
TEST(CorrectedTfTable, RefusesWhatItCannotBoundOrWouldMakeTooLarge) {
  TfTable1D opaque;
  opaque.entries.resize(8);
  for (std::size_t i = 0; i < 8; ++i) opaque.entries[i].alpha = static_cast<float>(i) / 7.0f;  // to 1
  EXPECT_FALSE(corrected_tf_table(opaque, 0.5, kTolerance, 1 << 20));
  EXPECT_FALSE(corrected_tf_table(opaque, 1.5, kTolerance, 4096));
  for (const double r : {1.5, 3.0}) {
    const std::optional<CorrectedTfTable> t = corrected_tf_table(opaque, r, kTolerance, 1 << 20);
    ASSERT_TRUE(t) << r;
    EXPECT_LE(max_alpha_error(*t, opaque, r, nullptr), kTolerance) << r;
  }

  const TfTable1D steep = steep_ramp_tf();
  const std::size_t needed = corrected_tf_table(steep, 0.5, kTolerance, 1 << 20)->size();
  EXPECT_TRUE(corrected_tf_table(steep, 0.5, kTolerance, needed));
  EXPECT_FALSE(corrected_tf_table(steep, 0.5, kTolerance, needed - 1));
}

// One bin, opacity a0 -> a1, one colour.
TfTable1D one_bin(float a0, float a1) {
  TfTable1D tf;
  tf.entries.resize(2);
  tf.entries[0].alpha = a0;
  tf.entries[1].alpha = a1;
  for (TfSample& e : tf.entries) e.color = {0.2f, 0.4f, 0.6f};
  return tf;
}

TEST(NearestCorrectedTfTable, StaysWithinItsToleranceOfTheModelAndKeepsTheNodes) {
  const TfTable1D tfs[] = {steep_ramp_tf(), test::random_tf(64, 5), test::stripes_tf(32), test::ramp_tf(48),
                           test::spike_tf(64)};
  int tables = 0;
  for (const TfTable1D& tf : tfs) {
    for (const double r : {0.25, 0.5, 0.58, 1.0, 1.72, 2.0, 3.5}) {
      const double length = r * tf.l0;
      const std::optional<CorrectedTfTable> t = corrected_tf_table(tf, length, kNearestTolerance, 1 << 16, TableRead::Nearest);
      if (!t) continue;  // an opacity ramp into the clamp at r < 1 (ramp_tf's last bin, spike_tf)
      ++tables;
      const Deviation d = deviation(*t, tf, length);
      EXPECT_LE(d.alpha, kNearestTolerance + kFloat) << "r = " << r << ", R = " << t->subdivisions;
      EXPECT_LE(d.premultiplied, 2.0 * kNearestTolerance + kFloat) << "r = " << r << ", R = " << t->subdivisions;
      EXPECT_EQ(t->size(), t->subdivisions * (tf.size() - 1) + 1);
      // Every R-th entry is a node, its opacity corrected exactly.
      for (std::size_t i = 0; i < tf.size(); ++i) {
        ASSERT_FLOAT_EQ(t->rgba[4 * i * t->subdivisions + 3], static_cast<float>(corrected_alpha(tf.entries[i].alpha, tf.l0, length)));
        ASSERT_EQ(t->rgba[4 * i * t->subdivisions], tf.entries[i].color[0]);
      }
    }
  }
  EXPECT_GE(tables, 25);
}

// The bound is tight: the worst error over s is above 90 % of the tolerance wherever the table
// subdivides, so R is not larger than it needs; and its closed form on one bin, where alpha
// changes most over half a sub-bin at the steeper end: r = 1, f(a) = a, R = ceil(d alpha / 2 tol);
// r = 2 from a = 0, slope 2, R = ceil(d alpha / (2 (1 - sqrt(1 - tol)))); r = 1/2 below 0.5,
// f(a) = 1 - sqrt(1 - a) steepest at 0.5.
TEST(NearestCorrectedTfTable, SubdividesOnlyAsMuchAsTheToleranceNeeds) {
  const TfTable1D steep = steep_ramp_tf();
  for (const double r : {0.5, 0.58, 1.72}) {
    const std::optional<CorrectedTfTable> t = corrected_tf_table(steep, r, kNearestTolerance, 1 << 16, TableRead::Nearest);
    ASSERT_TRUE(t);
    EXPECT_GT(t->subdivisions, 8u) << r;
    EXPECT_LE(t->subdivisions, 64u) << r;  // 16321 entries: what the renderer allows
    EXPECT_GT(deviation(*t, steep, r).alpha, 0.9 * kNearestTolerance) << r;
  }
  const TfTable1D bin = one_bin(0.0f, 0.5f);
  const auto R = [&](double r) { return corrected_tf_table(bin, r, kNearestTolerance, 1 << 20, TableRead::Nearest)->subdivisions; };
  EXPECT_EQ(R(1.0), 250u);
  EXPECT_EQ(R(2.0), static_cast<std::size_t>(std::ceil(0.5 / (2.0 * (1.0 - std::sqrt(1.0 - kNearestTolerance))))));
  const double q = 0.5, delta = std::pow(std::sqrt(q) + kNearestTolerance, 2.0) - q;
  EXPECT_EQ(R(0.5), static_cast<std::size_t>(std::ceil(0.5 / (2.0 * delta))));
  for (const double r : {0.5, 1.0, 2.0}) {
    const std::optional<CorrectedTfTable> t = corrected_tf_table(bin, r, kNearestTolerance, 1 << 20, TableRead::Nearest);
    const double worst = deviation(*t, bin, r).alpha;
    EXPECT_LE(worst, kNearestTolerance + kFloat) << r;
    EXPECT_GT(worst, 0.99 * kNearestTolerance) << r;
  }
}

// Constant opacity and colour need no subdivision, whatever the length; a colour step on an
// opaque bin does (its error is premultiplied by the opacity), on a transparent one not.
TEST(NearestCorrectedTfTable, SubdividesForColourOnlyWhereTheOpacityCarriesIt) {
  const std::optional<CorrectedTfTable> flat = corrected_tf_table(one_bin(0.7f, 0.7f), 0.3, kNearestTolerance, 2, TableRead::Nearest);
  ASSERT_TRUE(flat);
  EXPECT_EQ(flat->subdivisions, 1u);
  TfTable1D stripes = test::stripes_tf(8);  // alpha 0.95, colour steps of 1
  const std::optional<CorrectedTfTable> opaque = corrected_tf_table(stripes, stripes.l0, kNearestTolerance, 1 << 16, TableRead::Nearest);
  ASSERT_TRUE(opaque);
  EXPECT_EQ(opaque->subdivisions, static_cast<std::size_t>(std::ceil(0.95 / (2.0 * kNearestTolerance))));
  for (TfSample& e : stripes.entries) e.alpha = 0.0f;
  EXPECT_EQ(corrected_tf_table(stripes, stripes.l0, kNearestTolerance, 8, TableRead::Nearest)->subdivisions, 1u);
}

// An opacity ramp into the clamp at r < 1: f's slope grows as r (1 - a)^(r - 1) toward it, so
// the grid gets very fine (more entries than a renderer allows) yet stays bounded; r > 1
// flattens it there. The entry limit is kept exactly.
TEST(NearestCorrectedTfTable, RefusesWhatWouldBeTooLarge) {
  TfTable1D opaque;
  opaque.entries.resize(8);
  for (std::size_t i = 0; i < 8; ++i) opaque.entries[i].alpha = static_cast<float>(i) / 7.0f;  // to 1
  EXPECT_FALSE(corrected_tf_table(opaque, 0.5, kNearestTolerance, 16384, TableRead::Nearest));
  const std::optional<CorrectedTfTable> fine = corrected_tf_table(opaque, 0.5, kNearestTolerance, 1 << 20, TableRead::Nearest);
  ASSERT_TRUE(fine);
  EXPECT_LE(deviation(*fine, opaque, 0.5).alpha, kNearestTolerance + kFloat);
  for (const double r : {1.5, 3.0}) {
    const std::optional<CorrectedTfTable> t = corrected_tf_table(opaque, r, kNearestTolerance, 16384, TableRead::Nearest);
    ASSERT_TRUE(t) << r;
    EXPECT_LE(deviation(*t, opaque, r).alpha, kNearestTolerance + kFloat) << r;
  }

  const TfTable1D steep = steep_ramp_tf();
  const std::size_t needed = corrected_tf_table(steep, 0.5, kNearestTolerance, 1 << 20, TableRead::Nearest)->size();
  EXPECT_TRUE(corrected_tf_table(steep, 0.5, kNearestTolerance, needed, TableRead::Nearest));
  EXPECT_FALSE(corrected_tf_table(steep, 0.5, kNearestTolerance, needed - 1, TableRead::Nearest));
}

// The renderer's choice: nearest within 1e-3 at D >= l0 and within 1e-3 (D / l0)^3 below, where
// that fits in 16384 entries; else interpolated within 1e-5 in 4096; else none.
TEST(SlabCorrectedTfTable, ReadsNearestWhereItFitsAndInterpolatesOrRefusesElse) {
  const TfTable1D steep = steep_ramp_tf();
  for (const double r : {1.75, 1.0, 0.8}) {
    const std::optional<CorrectedTfTable> t = slab_corrected_tf_table(steep, r * steep.l0);
    ASSERT_TRUE(t) << r;
    EXPECT_EQ(t->read, TableRead::Nearest) << r;
    EXPECT_LE(t->size(), 16384u) << r;
    const double tolerance = kNearestTolerance * std::min(1.0, r * r * r);
    const Deviation d = deviation(*t, steep, r * steep.l0);
    EXPECT_LE(d.alpha, tolerance + kFloat) << r;
    EXPECT_GT(d.alpha, 0.9 * tolerance) << r << ": the tolerance the renderer asks for, not a finer one";
  }
  const std::optional<CorrectedTfTable> thin = slab_corrected_tf_table(steep, 0.25 * steep.l0);
  ASSERT_TRUE(thin);
  EXPECT_EQ(thin->read, TableRead::Linear);
  EXPECT_LE(max_alpha_error(*thin, steep, 0.25 * steep.l0, nullptr), kTolerance);
  TfTable1D opaque;
  opaque.entries.resize(8);
  for (std::size_t i = 0; i < 8; ++i) opaque.entries[i].alpha = static_cast<float>(i) / 7.0f;  // to 1
  EXPECT_FALSE(slab_corrected_tf_table(opaque, 0.5));
}

TEST(CorrectedTfTable, RejectsArgumentsOutsideTheirRanges) {
  const TfTable1D tf = test::random_tf(8, 1);
  EXPECT_THROW(corrected_tf_table(tf, 0.0, kTolerance, 100), std::invalid_argument);
  EXPECT_THROW(corrected_tf_table(tf, std::nan(""), kTolerance, 100), std::invalid_argument);
  EXPECT_THROW(corrected_tf_table(tf, 1.0, 0.0, 100), std::invalid_argument);
  EXPECT_THROW(corrected_tf_table(tf, 1.0, 0.0, 100, TableRead::Nearest), std::invalid_argument);
  TfTable1D one;
  one.entries.resize(1);
  EXPECT_THROW(corrected_tf_table(one, 1.0, kTolerance, 100), std::invalid_argument);
}

}  // namespace
}  // namespace tfwb
