// f'' along the gradient (second_derivative.h): zero for linear ramps, 2 for squares along any
// direction, in physical units over anisotropic spacing, scaled with the data mapping, NaN
// around non-finite voxels; streamed row by row; the |f''| percentile.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "classify/analysis/second_derivative.h"

using namespace tfwb;

namespace {

template <class T, class F>
Volume make_volume(Dims dims, Vec3d spacing, F&& f) {
  Volume v(dims, scalar_type_of<T>(), spacing);
  auto voxels = v.mutable_voxels<T>();
  for (std::size_t z = 0; z < dims[2]; ++z)
    for (std::size_t y = 0; y < dims[1]; ++y)
      for (std::size_t x = 0; x < dims[0]; ++x) voxels[v.index(x, y, z)] = static_cast<T>(f(x, y, z));
  return v;
}

bool inside(const Dims& d, std::size_t x, std::size_t y, std::size_t z) {
  return x > 0 && y > 0 && z > 0 && x + 1 < d[0] && y + 1 < d[1] && z + 1 < d[2];
}

}  // namespace

TEST(SecondDerivative, LinearRampIsZeroEverywhere) {
  // Integer values: every difference is exact, so f'' is exactly 0, borders included.
  const Volume v = make_volume<std::int16_t>({12, 9, 7}, {0.7, 1.3, 2.1}, [](std::size_t x, std::size_t y, std::size_t z) {
    return 3.0 * x - 2.0 * y + 5.0 * z + 10.0;
  });
  const LargeArray<float> f2 = compute_second_derivative(v);
  for (std::size_t i = 0; i < f2.size(); ++i) ASSERT_EQ(f2.data()[i], 0.0f) << "voxel " << i;
}

TEST(SecondDerivative, LinearRampInPhysicalUnitsIsZeroToRounding) {
  const Vec3d h{0.7, 1.3, 2.1};
  const Volume v = make_volume<float>({12, 9, 7}, h, [&](std::size_t x, std::size_t y, std::size_t z) {
    return 3.0 * x * h[0] - 2.0 * y * h[1] + 0.5 * z * h[2] + 10.0;
  });
  const LargeArray<float> f2 = compute_second_derivative(v);
  // Float values of magnitude 30 round by 2e-6; H divides differences by h^2 >= 0.49.
  for (std::size_t i = 0; i < f2.size(); ++i) ASSERT_NEAR(f2.data()[i], 0.0, 2e-5) << "voxel " << i;
}

TEST(SecondDerivative, SquareAlongXIsTwoInPhysicalUnits) {
  const Vec3d h{0.5, 1.25, 3.0};
  const Dims d{17, 6, 5};
  const Volume v = make_volume<float>(d, h, [&](std::size_t x, std::size_t, std::size_t) {
    const double xm = static_cast<double>(x) * h[0];
    return xm * xm;  // exact in float: multiples of 1/4 below 2^6
  });
  const LargeArray<float> f2 = compute_second_derivative(v);
  for (std::size_t z = 0; z < d[2]; ++z)
    for (std::size_t y = 0; y < d[1]; ++y)
      for (std::size_t x = 0; x < d[0]; ++x) ASSERT_EQ(f2.data()[v.index(x, y, z)], 2.0f) << x << "," << y << "," << z;
}

TEST(SecondDerivative, SquareAlongAnObliqueDirectionIsTwoInside) {
  // f = (a . p)^2 with a unit a: grad f = 2 (a . p) a, H = 2 a a^T, so f'' = 2; central
  // differences are exact for quadratics, mixed terms included.
  const Vec3d h{1.0, 0.5, 2.0};
  const double a[3] = {0.48, 0.6, 0.64};  // |a| = 1
  const Dims d{11, 13, 9};
  const Volume v = make_volume<double>(d, h, [&](std::size_t x, std::size_t y, std::size_t z) {
    const double t = a[0] * x * h[0] + a[1] * y * h[1] + a[2] * z * h[2] + 1.0;
    return t * t;
  });
  const LargeArray<float> f2 = compute_second_derivative(v);
  for (std::size_t z = 0; z < d[2]; ++z)
    for (std::size_t y = 0; y < d[1]; ++y)
      for (std::size_t x = 0; x < d[0]; ++x) {
        if (!inside(d, x, y, z)) continue;
        ASSERT_NEAR(f2.data()[v.index(x, y, z)], 2.0, 1e-5) << x << "," << y << "," << z;
      }
}

TEST(SecondDerivative, StoredValuesAreMappedToDataValues) {
  Volume v = make_volume<std::int16_t>({9, 4, 4}, {1.0, 1.0, 1.0}, [](std::size_t x, std::size_t, std::size_t) {
    return static_cast<double>(x * x);
  });
  v.set_value_mapping(0.5, -100.0);  // data = stored / 2 - 100: f'' = 1
  const LargeArray<float> f2 = compute_second_derivative(v);
  EXPECT_EQ(f2.data()[v.index(4, 1, 1)], 1.0f);
}

TEST(SecondDerivative, HomogeneousAndFlatVoxelsAreZero) {
  const Volume v = make_volume<std::uint8_t>({5, 5, 5}, {1.0, 1.0, 1.0}, [](std::size_t, std::size_t, std::size_t) { return 7.0; });
  const LargeArray<float> f2 = compute_second_derivative(v);
  for (std::size_t i = 0; i < f2.size(); ++i) ASSERT_EQ(f2.data()[i], 0.0f);
}

TEST(SecondDerivative, NonFiniteVoxelsGiveNaNWhereTheStencilReadsThem) {
  Volume v = make_volume<float>({7, 7, 7}, {1.0, 1.0, 1.0}, [](std::size_t x, std::size_t y, std::size_t z) {
    return static_cast<double>(x * x + y + 2 * z);
  });
  v.mutable_voxels<float>()[v.index(3, 3, 3)] = std::numeric_limits<float>::quiet_NaN();
  const LargeArray<float> f2 = compute_second_derivative(v);
  EXPECT_TRUE(std::isnan(f2.data()[v.index(3, 3, 3)]));
  EXPECT_TRUE(std::isnan(f2.data()[v.index(4, 3, 3)]));
  EXPECT_TRUE(std::isnan(f2.data()[v.index(3, 2, 3)]));
  EXPECT_TRUE(std::isnan(f2.data()[v.index(4, 4, 3)]));  // the mixed stencil reads the diagonal
  EXPECT_FALSE(std::isnan(f2.data()[v.index(5, 5, 5)]));
}

TEST(SecondDerivative, RowsComeOnceEachWithTheFieldsNumbers) {
  const Volume v = make_volume<std::int16_t>({23, 11, 7}, {0.8, 1.1, 1.7}, [](std::size_t x, std::size_t y, std::size_t z) {
    return std::sin(0.3 * x) * 300.0 + std::cos(0.5 * y) * 200.0 + 17.0 * z;
  });
  const LargeArray<float> field = compute_second_derivative(v);
  std::vector<int> seen(11 * 7, 0);
  std::mutex mutex;
  bool ok = true;
  for_each_second_derivative_row(v, [&](std::size_t row, std::span<const float> values) {
    std::lock_guard lock(mutex);
    ++seen[row];
    for (std::size_t x = 0; x < values.size(); ++x) ok = ok && values[x] == field.data()[23 * row + x];
    ok = ok && values.size() == 23;
  });
  EXPECT_TRUE(ok);
  for (int s : seen) EXPECT_EQ(s, 1);
}

TEST(SecondDerivative, AbsolutePercentileInterpolatesOrderStatisticsOfTheFiniteMagnitudes) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> values{-4.f, 1.f, nan, 3.f, -2.f, 0.f};  // |.|: 0 1 2 3 4
  EXPECT_DOUBLE_EQ(absolute_percentile(values, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(absolute_percentile(values, 100.0), 4.0);
  EXPECT_DOUBLE_EQ(absolute_percentile(values, 50.0), 2.0);
  EXPECT_DOUBLE_EQ(absolute_percentile(values, 62.5), 2.5);
  EXPECT_DOUBLE_EQ(absolute_percentile(std::vector<float>{nan}, 50.0), 0.0);
  EXPECT_THROW(absolute_percentile(values, 101.0), std::invalid_argument);
  EXPECT_THROW(absolute_percentile(values, -1.0), std::invalid_argument);
}
