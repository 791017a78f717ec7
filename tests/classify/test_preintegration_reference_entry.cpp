// reference_table_entry: one entry of a Reference table, computed alone, is that table's entry
// bit for bit (diagonal and off-diagonal, both directions); indices outside the table are refused.
#include <gtest/gtest.h>

#include "classify/preintegration/preintegration_table.h"
#include "support/ct_like_tf.h"
#include "support/expect_error.h"

namespace tfwb {
namespace {

TEST(ReferenceTableEntry, EqualsTheReferenceTableBitForBit) {
  TfTable1D tf = test::ct_like_tf(14, 3);
  tf.l0 = 0.6;
  const PreintegrationTable table = build_preintegration_table(tf, 1.3, PreintegrationMethod::Reference);
  for (std::size_t b = 0; b < tf.size(); ++b)
    for (std::size_t f = 0; f < tf.size(); ++f) {
      const std::array<float, 4> e = reference_table_entry(tf, f, b, 1.3);
      for (int c = 0; c < 4; ++c) EXPECT_EQ(e[c], table.rgba[4 * table.index(f, b) + c]) << f << ", " << b << " channel " << c;
    }
}

TEST(ReferenceTableEntry, RefusesAnEntryOutsideTheTable) {
  const TfTable1D tf = test::ct_like_tf(8, 1);
  test::expect_error([&] { reference_table_entry(tf, 8, 0, 1.0); }, "pre-integration", test::position_is("entry (8, 0)"),
                     "lies outside the table of 8 x 8");
  test::expect_error([&] { reference_table_entry(tf, 0, 1, -1.0); }, "pre-integration", test::position_is("slab length"),
                     "it must be finite, >= 0");
}

}  // namespace
}  // namespace tfwb
