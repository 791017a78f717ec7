// for_each_gradient_row: the gradient handed row by row, without a full-size field, has exactly
// GradientField's vectors (every row once), for integer and float volumes with NaN voxels.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

#include "classify/analysis/gradient.h"
#include "support/volume_of_function.h"

using namespace tfwb;

namespace {

using test::make_volume;

bool same_bits(float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

// Every row's vectors from for_each_gradient_row against GradientField::compute's, bit for bit.
void expect_rows_match_field(const Volume& volume) {
  const GradientField field = GradientField::compute(volume);
  const Dims& d = volume.dims();
  std::vector<int> seen(d[1] * d[2], 0);
  std::vector<std::array<float, 3>> rows(volume.voxel_count());
  std::mutex mutex;
  double last_progress = 0.0;
  for_each_gradient_row(
      volume,
      [&](std::size_t row, std::span<const std::array<float, 3>> vectors) {
        ASSERT_EQ(vectors.size(), d[0]);
        std::lock_guard lock(mutex);
        ++seen[row];
        std::copy(vectors.begin(), vectors.end(), rows.begin() + static_cast<std::ptrdiff_t>(d[0] * row));
      },
      [&](double f) {
        std::lock_guard lock(mutex);
        last_progress = std::max(last_progress, f);
      });
  EXPECT_EQ(last_progress, 1.0);
  for (std::size_t r = 0; r < seen.size(); ++r) ASSERT_EQ(seen[r], 1) << "row " << r;
  const auto expected = field.vectors();
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (int c = 0; c < 3; ++c)
      ASSERT_TRUE(same_bits(rows[i][c], expected[i][c])) << "voxel " << i << " component " << c << ": " << rows[i][c]
                                                         << " vs " << expected[i][c];
}

}  // namespace

TEST(GradientRows, Int16VolumeWithAnisotropicSpacingMatchesTheField) {
  const Volume v = make_volume<std::int16_t>({37, 29, 23}, {0.7, 1.3, 2.1}, [](std::size_t x, std::size_t y, std::size_t z) {
    return static_cast<double>((x * x * 7 + y * 13 * z + z * z * z) % 4001) - 2000.0;
  });
  expect_rows_match_field(v);
}

TEST(GradientRows, FloatVolumeWithNaNAndInfinityMatchesTheField) {
  Volume v = make_volume<float>({16, 9, 11}, {1.0, 0.5, 2.0}, [](std::size_t x, std::size_t y, std::size_t z) {
    return std::sin(0.3 * x) * std::cos(0.7 * y) + 0.1 * z;
  });
  v.mutable_voxels<float>()[v.index(3, 4, 5)] = std::numeric_limits<float>::quiet_NaN();
  v.mutable_voxels<float>()[v.index(15, 0, 10)] = std::numeric_limits<float>::infinity();
  expect_rows_match_field(v);
}

TEST(GradientRows, SizeOneAxesAndDoubleVolumesMatchTheField) {
  expect_rows_match_field(make_volume<double>({1, 5, 7}, {1.0, 1.0, 1.0}, [](std::size_t, std::size_t y, std::size_t z) {
    return 1e9 + 3.0 * y - 2.0 * z;
  }));
  expect_rows_match_field(make_volume<std::uint8_t>({300, 1, 1}, {0.25, 1.0, 1.0}, [](std::size_t x, std::size_t, std::size_t) {
    return static_cast<double>(x % 256);
  }));
}
