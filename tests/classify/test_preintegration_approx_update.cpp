// The approximate method's local update reproduces a full build bit for bit: both sum a
// segment's bins in the same order along its row, whatever entries are selected.
#include <gtest/gtest.h>

#include <random>

#include "classify/preintegration/preintegration_table.h"
#include "classify/preintegration/preintegration_update.h"
#include "support/ct_like_tf.h"
#include "support/test_preintegration_support.h"

namespace tfwb {
namespace {

TEST(PreintegrationApproximate, LocalUpdatesEqualAFullBuildBitForBit) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (const TfTable1D& start : {test::ct_like_tf(64, 2), test::plateau_tf(64), test::spike_tf(64)}) {
    TfTable1D before = start;
    PreintegrationTable table = build_preintegration_table(before, 1.7, PreintegrationMethod::Approximate);
    for (int edit = 0; edit < 6; ++edit) {
      TfTable1D after = before;
      const std::size_t from = static_cast<std::size_t>(rng() % 60), to = from + rng() % 4;
      for (std::size_t i = from; i <= to; ++i) {
        after.entries[i].alpha = u(rng);
        after.entries[i].color = {u(rng), u(rng), u(rng)};
        after.entries[i].indirect = {u(rng), u(rng), u(rng)};
      }
      update_preintegration(table, before, after);
      const PreintegrationTable rebuilt = build_preintegration_table(after, 1.7, PreintegrationMethod::Approximate);
      EXPECT_EQ(table.rgba, rebuilt.rgba) << "edit of nodes " << from << ".." << to;
      EXPECT_EQ(table.indirect, rebuilt.indirect) << "edit of nodes " << from << ".." << to;
      before = after;
    }
  }
}

}  // namespace
}  // namespace tfwb
