// GradientField: spacing-aware central differences, one-sided borders, size-1 axes, NaN voxels,
// and the exact percentile rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <random>

#include "classify/analysis/gradient.h"
#include "support/volume_of_function.h"

using namespace tfwb;

namespace {

using test::make_volume;

// Reference percentile by full sort, Hyndman & Fan type 7.
double sorted_percentile(std::vector<float> values, double p) {
  std::erase_if(values, [](float v) { return !std::isfinite(v); });
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double q = p / 100.0 * static_cast<double>(values.size() - 1);
  const std::size_t k = static_cast<std::size_t>(q);
  if (k + 1 >= values.size()) return values.back();
  return values[k] + (q - static_cast<double>(k)) * (static_cast<double>(values[k + 1]) - values[k]);
}

}  // namespace

TEST(Gradient, LinearRampWithAnisotropicSpacingIsExactEverywhere) {
  // f = a X + b Y + c Z + d in physical coordinates X = i h_x (dyadic numbers: exact in float).
  const double a = 3.0, b = -1.5, c = 0.75, d = 10.0;
  const Vec3d h{0.5, 2.0, 0.25};
  const Volume v = make_volume<float>({6, 5, 4}, h, [&](std::size_t x, std::size_t y, std::size_t z) {
    return a * x * h[0] + b * y * h[1] + c * z * h[2] + d;
  });
  const GradientField g = GradientField::compute(v);
  ASSERT_EQ(g.vectors().size(), v.voxel_count());
  for (std::size_t i = 0; i < v.voxel_count(); ++i) {
    EXPECT_EQ(g.vectors()[i][0], a) << i;
    EXPECT_EQ(g.vectors()[i][1], b) << i;
    EXPECT_EQ(g.vectors()[i][2], c) << i;
    EXPECT_FLOAT_EQ(g.magnitudes()[i], static_cast<float>(std::sqrt(a * a + b * b + c * c)));
  }
}

TEST(Gradient, IntegerRampUsesScaleOffsetAndSpacing) {
  // Stored s = x + 2y + 3z, data = 0.5 s - 7, spacing (0.3, 0.7, 1.1) mm: grad = 0.5 (1/0.3, 2/0.7, 3/1.1).
  const Vec3d h{0.3, 0.7, 1.1};
  for (ScalarType type : {ScalarType::U8, ScalarType::I16, ScalarType::U32, ScalarType::F64}) {
    Volume v({5, 4, 3}, type, h);
    visit_scalar(type, [&](auto tag) {
      using T = decltype(tag);
      auto voxels = v.mutable_voxels<T>();
      for (std::size_t z = 0; z < 3; ++z)
        for (std::size_t y = 0; y < 4; ++y)
          for (std::size_t x = 0; x < 5; ++x) voxels[v.index(x, y, z)] = static_cast<T>(x + 2 * y + 3 * z);
    });
    v.set_value_mapping(0.5, -7.0);
    const GradientField g = GradientField::compute(v);
    for (std::size_t i = 0; i < v.voxel_count(); ++i) {
      EXPECT_NEAR(g.vectors()[i][0], 0.5 / 0.3, 1e-6) << scalar_name(type);
      EXPECT_NEAR(g.vectors()[i][1], 1.0 / 0.7, 1e-6) << scalar_name(type);
      EXPECT_NEAR(g.vectors()[i][2], 1.5 / 1.1, 1e-6) << scalar_name(type);
    }
  }
}

TEST(Gradient, QuadraticIsExactInsideAndOneSidedAtBorders) {
  // f = X^2 + 2 Y^2 - Z^2; central differences are exact for quadratics: df/dX = 2X.
  const Vec3d h{0.5, 0.25, 2.0};
  auto X = [&](std::size_t i, int axis) { return static_cast<double>(i) * h[axis]; };
  auto f = [&](std::size_t x, std::size_t y, std::size_t z) {
    return X(x, 0) * X(x, 0) + 2.0 * X(y, 1) * X(y, 1) - X(z, 2) * X(z, 2);
  };
  const Dims dims{7, 6, 5};
  const Volume v = make_volume<double>(dims, h, f);
  const GradientField g = GradientField::compute(v);
  for (std::size_t z = 1; z + 1 < dims[2]; ++z)
    for (std::size_t y = 1; y + 1 < dims[1]; ++y)
      for (std::size_t x = 1; x + 1 < dims[0]; ++x) {
        const auto& grad = g.vectors()[v.index(x, y, z)];
        EXPECT_FLOAT_EQ(grad[0], static_cast<float>(2.0 * X(x, 0)));
        EXPECT_FLOAT_EQ(grad[1], static_cast<float>(4.0 * X(y, 1)));
        EXPECT_FLOAT_EQ(grad[2], static_cast<float>(-2.0 * X(z, 2)));
      }
  // Borders: one-sided (f(1) - f(0)) / h and (f(n-1) - f(n-2)) / h.
  const std::size_t last = dims[0] - 1;
  EXPECT_FLOAT_EQ(g.vectors()[v.index(0, 2, 2)][0], static_cast<float>((f(1, 2, 2) - f(0, 2, 2)) / h[0]));
  EXPECT_FLOAT_EQ(g.vectors()[v.index(last, 2, 2)][0], static_cast<float>((f(last, 2, 2) - f(last - 1, 2, 2)) / h[0]));
  EXPECT_FLOAT_EQ(g.vectors()[v.index(3, 0, 2)][1], static_cast<float>((f(3, 1, 2) - f(3, 0, 2)) / h[1]));
  EXPECT_FLOAT_EQ(g.vectors()[v.index(3, 2, dims[2] - 1)][2],
                  static_cast<float>((f(3, 2, dims[2] - 1) - f(3, 2, dims[2] - 2)) / h[2]));
  EXPECT_NE(g.vectors()[v.index(0, 2, 2)][0], 0.0f);  // the true derivative 0 is not what a border gives
}

TEST(Gradient, AxisOfSizeOneHasZeroDerivative) {
  const Volume slab = make_volume<std::int16_t>({4, 3, 1}, {1, 1, 1}, [](std::size_t x, std::size_t y, std::size_t) {
    return 10 * x + 100 * y;
  });
  const GradientField g = GradientField::compute(slab);
  for (std::size_t i = 0; i < slab.voxel_count(); ++i) {
    EXPECT_EQ(g.vectors()[i][2], 0.0f);
    EXPECT_FLOAT_EQ(g.vectors()[i][0], 10.0f);
    EXPECT_FLOAT_EQ(g.vectors()[i][1], 100.0f);
  }
  const Volume single = make_volume<float>({1, 1, 1}, {1, 1, 1}, [](auto, auto, auto) { return 42.0; });
  const GradientField g1 = GradientField::compute(single);
  EXPECT_EQ(g1.magnitudes()[0], 0.0f);
  const Volume column = make_volume<std::uint8_t>({1, 1, 5}, {1, 1, 2}, [](auto, auto, std::size_t z) { return 4 * z; });
  const GradientField gc = GradientField::compute(column);
  for (std::size_t z = 0; z < 5; ++z) EXPECT_FLOAT_EQ(gc.vectors()[z][2], 2.0f);
}

TEST(Gradient, NonFiniteVoxelsGiveNaNGradientsAndAreIgnoredByPercentile) {
  Volume v = make_volume<float>({5, 5, 5}, {1, 1, 1}, [](std::size_t x, auto, auto) { return 2.0 * x; });
  auto f = v.mutable_voxels<float>();
  const std::size_t nan_at = v.index(2, 2, 2), inf_at = v.index(0, 0, 0);
  f[nan_at] = std::numeric_limits<float>::quiet_NaN();
  f[inf_at] = std::numeric_limits<float>::infinity();
  const GradientField g = GradientField::compute(v);
  EXPECT_TRUE(std::isnan(g.magnitudes()[nan_at]));
  EXPECT_TRUE(std::isnan(g.magnitudes()[inf_at]));
  EXPECT_TRUE(std::isnan(g.magnitudes()[v.index(1, 2, 2)]));  // its x stencil reads the NaN
  EXPECT_FLOAT_EQ(g.magnitudes()[v.index(4, 4, 4)], 2.0f);     // far away: untouched
  std::vector<float> all(g.magnitudes().begin(), g.magnitudes().end());
  EXPECT_DOUBLE_EQ(g.percentile(50.0), sorted_percentile(all, 50.0));
  EXPECT_TRUE(std::isfinite(g.percentile(100.0)));
}

TEST(Gradient, MagnitudesOnlyMatchTheFullField) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 255);
  const Volume v = make_volume<std::uint8_t>({17, 9, 5}, {0.5, 1.0, 2.0}, [&](auto, auto, auto) { return u(rng); });
  const GradientField full = GradientField::compute(v);
  const GradientField only = GradientField::compute(v, GradientParts::MagnitudesOnly);
  EXPECT_TRUE(full.has_vectors());
  EXPECT_FALSE(only.has_vectors());
  EXPECT_TRUE(only.vectors().empty());
  ASSERT_EQ(only.magnitudes().size(), v.voxel_count());
  EXPECT_TRUE(std::equal(full.magnitudes().begin(), full.magnitudes().end(), only.magnitudes().begin()));
  EXPECT_EQ(full.percentile(99.9), only.percentile(99.9));
}

TEST(Gradient, MagnitudeIsTheNormOfTheVector) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-5.0f, 5.0f);
  const Volume v = make_volume<float>({9, 8, 7}, {0.7, 1.3, 0.9}, [&](auto, auto, auto) { return u(rng); });
  const GradientField g = GradientField::compute(v);
  for (std::size_t i = 0; i < v.voxel_count(); ++i) {
    const auto& d = g.vectors()[i];
    EXPECT_FLOAT_EQ(g.magnitudes()[i], std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]));
  }
}

TEST(GradientPercentile, MatchesAFullSortForManyPercentiles) {
  // Large enough that the coarse buckets and the parallel passes all take part; quantized
  // values give many ties.
  std::mt19937 rng(11);
  std::gamma_distribution<double> gamma(2.0, 10.0);
  const Volume v = make_volume<std::uint8_t>({64, 64, 48}, {1.0, 0.8, 1.5}, [&](auto, auto, auto) {
    return std::min(255.0, gamma(rng));
  });
  const GradientField g = GradientField::compute(v);
  const std::vector<float> all(g.magnitudes().begin(), g.magnitudes().end());
  for (double p : {0.0, 0.1, 1.0, 25.0, 37.3, 50.0, 90.0, 99.0, 99.9, 99.99, 100.0})
    EXPECT_DOUBLE_EQ(g.percentile(p), sorted_percentile(all, p)) << "p = " << p;
  EXPECT_DOUBLE_EQ(g.percentile(100.0), *std::max_element(all.begin(), all.end()));
  EXPECT_DOUBLE_EQ(g.percentile(0.0), *std::min_element(all.begin(), all.end()));
}

TEST(GradientPercentile, InterpolatesBetweenOrderStatistics) {
  // A 4x1x1 row of values 0, 1, 3, 6 -> magnitudes 1, 1.5, 2.5, 3 (one-sided at both ends).
  const Volume v = make_volume<float>({4, 1, 1}, {1, 1, 1}, [](std::size_t x, auto, auto) {
    const double values[] = {0, 1, 3, 6};
    return values[x];
  });
  const GradientField g = GradientField::compute(v);
  EXPECT_FLOAT_EQ(g.magnitudes()[0], 1.0f);
  EXPECT_FLOAT_EQ(g.magnitudes()[1], 1.5f);
  EXPECT_FLOAT_EQ(g.magnitudes()[2], 2.5f);
  EXPECT_FLOAT_EQ(g.magnitudes()[3], 3.0f);
  EXPECT_DOUBLE_EQ(g.percentile(50.0), 2.0);        // q = 1.5: halfway between 1.5 and 2.5
  EXPECT_DOUBLE_EQ(g.percentile(0.0), 1.0);
  EXPECT_DOUBLE_EQ(g.percentile(100.0), 3.0);
  EXPECT_DOUBLE_EQ(g.percentile(90.0), 2.5 + 0.7 * 0.5);
}

TEST(GradientPercentile, EmptyConstantAndBadArguments) {
  const Volume constant = make_volume<std::uint16_t>({4, 4, 4}, {1, 1, 1}, [](auto, auto, auto) { return 7; });
  const GradientField g = GradientField::compute(constant);
  EXPECT_EQ(g.percentile(99.9), 0.0);
  Volume nans({3, 3, 1}, ScalarType::F32);
  for (float& x : nans.mutable_voxels<float>()) x = std::numeric_limits<float>::quiet_NaN();
  EXPECT_EQ(GradientField::compute(nans).percentile(50.0), 0.0);
  EXPECT_THROW(g.percentile(-1.0), std::invalid_argument);
  EXPECT_THROW(g.percentile(100.5), std::invalid_argument);
  EXPECT_THROW(g.percentile(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(Gradient, ReportsProgressUpToOne) {
  const Volume v = make_volume<std::uint8_t>({16, 16, 16}, {1, 1, 1}, [](std::size_t x, auto, auto) { return x; });
  std::atomic<double> last{-1.0};
  GradientField::compute(v, GradientParts::VectorsAndMagnitudes, [&](double f) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    last = f;
  });
  EXPECT_EQ(last.load(), 1.0);
}
