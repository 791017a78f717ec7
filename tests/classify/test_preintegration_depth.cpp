// Pre-integration tables' optical depths (PreintegrationTable::depth): alpha = 1 - exp(-depth)
// wherever float resolves alpha, and the whole depth where alpha rounds to 1, for every method,
// in 2D tables and after local updates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/optical_model.h"

namespace tfwb {
namespace {

// Opacity rising from 0 to 1 (opaque: extinction capped at -ln(1e-6) / l0) over [0.2, 0.5].
TfTable1D ramp_to_opaque(std::size_t n = 32, double l0 = 1.0) {
  TfTable1D tf;
  tf.l0 = l0;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);
    tf.entries[i].alpha = static_cast<float>(std::clamp((s - 0.2) / 0.3, 0.0, 1.0));
    tf.entries[i].color = {0.9f, static_cast<float>(s), 0.1f};
  }
  return tf;
}

const double kMaxExtinction = -std::log1p(-kMaxOpacity);  // per l0: 13.8

TEST(PreintegrationDepth, OpaqueEntriesKeepTheirWholeDepth) {
  // A slab of 4 l0 through the opaque part has depth 4 x 13.8 = 55, its opacity 1 in float.
  const TfTable1D tf = ramp_to_opaque(32, 0.5);
  for (const PreintegrationMethod method :
       {PreintegrationMethod::Exact, PreintegrationMethod::Approximate, PreintegrationMethod::Reference}) {
    const PreintegrationTable t = build_preintegration_table(tf, 2.0, method);
    ASSERT_EQ(t.depth.size(), t.size * t.size);
    EXPECT_EQ(t.at(31, 31).alpha, 1.0);
    EXPECT_NEAR(t.at(31, 31).depth, kMaxExtinction * 4.0, 1e-5 * kMaxExtinction * 4.0);
    EXPECT_NEAR(t.depth[t.index(31, 31)], kMaxExtinction * 4.0, 1e-4);
    // The Reference method stops integrating past depth 40 (nothing behind it is visible).
    if (method != PreintegrationMethod::Reference) {
      EXPECT_NEAR(t.depth[t.index(20, 31)], kMaxExtinction * 4.0, 1e-4) << "s 0.65 to 1: opaque throughout";
    }
    EXPECT_EQ(t.depth[t.index(0, 0)], 0.f);
  }
}

TEST(PreintegrationDepth, DepthAndOpacityAgreeWhereFloatResolvesTheOpacity) {
  const TfTable1D tf = ramp_to_opaque();
  for (const PreintegrationMethod method :
       {PreintegrationMethod::Exact, PreintegrationMethod::Approximate, PreintegrationMethod::Reference}) {
    const PreintegrationTable t = build_preintegration_table(tf, 2.0, method);
    std::size_t saturated = 0;
    for (std::size_t b = 0; b < t.size; ++b)
      for (std::size_t f = 0; f < t.size; ++f) {
        const double alpha = t.rgba[4 * t.index(f, b) + 3], depth = t.depth[t.index(f, b)];
        EXPECT_GE(depth, 0.0);
        EXPECT_LE(depth, kMaxExtinction * 2.0 + 1e-5);
        if (alpha < 0.999) {
          EXPECT_NEAR(-std::expm1(-depth), alpha, 2e-7 + 1e-6 * alpha) << f << ", " << b;
        } else {
          ++saturated;
          EXPECT_GE(depth, 6.9 - 1e-4) << f << ", " << b;  // 1 - exp(-6.9) = 0.999
        }
      }
    EXPECT_GT(saturated, 0u);
  }
}

TEST(PreintegrationDepth, TwoDimensionalTablesInterleaveTheSlicesDepths) {
  TfTable2D tf;
  tf.value_bins = 8;
  tf.gradient_bins = 3;
  tf.entries.resize(24);
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t i = 0; i < 8; ++i) tf.at(i, j).alpha = static_cast<float>(0.1 * (i + j));
  const PreintegrationTable3D t = build_preintegration_table_2d(tf, 2.0, 3);
  std::vector<float> depth;
  t.depth(depth);
  ASSERT_EQ(depth.size(), 8u * 8u * 3u);
  for (std::size_t j = 0; j < 3; ++j)
    for (std::size_t k = 0; k < 64; ++k) EXPECT_EQ(depth[k + 64 * j], t.slices[j].depth[k]);
}

TEST(PreintegrationDepth, LocalUpdatesKeepTheDepthsOfAFullRebuild) {
  TfTable1D tf = ramp_to_opaque(64);
  PreintegrationTable t = build_preintegration_table(tf, 3.0);
  tf.entries[20].alpha = 1.f;
  tf.entries[21].alpha = 0.f;
  const auto range = changed_value_range(ramp_to_opaque(64), tf);
  ASSERT_TRUE(range);
  update_preintegration_table(t, tf, range->lo, range->hi);
  EXPECT_EQ(t.depth, build_preintegration_table(tf, 3.0).depth);
  // A table whose depths went missing is refused, naming the update.
  t.depth.clear();
  try {
    update_preintegration_table(t, tf, 0.0, 1.0);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("update"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tfwb
