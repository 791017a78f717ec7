// The cubic filters' bricks (classify/analysis/cubic_brick_ranges.h): their taps' ranges grow by
// two voxels and clamp at the faces, slab by slab as in one pass, and the ranges bound what the
// filters return, value and derivative, at random points anywhere in each brick's region (the
// box faces included) of random volumes; Catmull-Rom's bound is reached.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "classify/analysis/bspline_prefilter.h"
#include "classify/analysis/cubic_brick_ranges.h"
#include "render/reference/cubic_sampler.h"

namespace tfwb {
namespace {

std::vector<float> random_values(const Dims& d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.f, 1.f);
  std::vector<float> v(d[0] * d[1] * d[2]);
  for (float& x : v) x = value(rng);
  return v;
}

// Blocks of 3^3 voxels of one random value, half of them 0: flat and empty neighbourhoods.
std::vector<float> blocky_values(const Dims& d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.f, 1.f);
  std::vector<float> blocks((d[0] / 3 + 1) * (d[1] / 3 + 1) * (d[2] / 3 + 1));
  for (float& b : blocks) b = value(rng) < 0.5f ? 0.f : value(rng);
  std::vector<float> v(d[0] * d[1] * d[2]);
  for (std::size_t z = 0; z < d[2]; ++z)
    for (std::size_t y = 0; y < d[1]; ++y)
      for (std::size_t x = 0; x < d[0]; ++x)
        v[x + d[0] * (y + d[1] * z)] = blocks[x / 3 + (d[0] / 3 + 1) * (y / 3 + (d[1] / 3 + 1) * (z / 3))];
  return v;
}

TEST(CubicBrickRanges, TapRangesGrowByTwoVoxelsAndClampAtTheFaces) {
  std::vector<float> s(40 * 20 * 17, 0.5f);
  s[14] = 0.1f;  // voxel (14, 0, 0): brick 0's, within 2 of brick 1 but not within 1
  s[33] = 0.9f;  // voxel (33, 0, 0): brick 2's second voxel, within 2 of brick 1
  const Dims d{40, 20, 17};
  const BrickRanges trilinear = brick_ranges(d, s, 16), cubic = cubic_tap_ranges(d, s, 16);
  EXPECT_EQ(cubic.halo_voxels, 2u);
  EXPECT_FLOAT_EQ(trilinear.s_min[trilinear.brick_index(1, 0, 0)], 0.5f);
  EXPECT_FLOAT_EQ(trilinear.s_max[trilinear.brick_index(1, 0, 0)], 0.5f);
  EXPECT_FLOAT_EQ(cubic.s_min[cubic.brick_index(1, 0, 0)], 0.1f);
  EXPECT_FLOAT_EQ(cubic.s_max[cubic.brick_index(1, 0, 0)], 0.9f);
  EXPECT_FLOAT_EQ(cubic.s_max[cubic.brick_index(1, 1, 0)], 0.5f);  // y 16.. is 16 away from row 0
  EXPECT_FLOAT_EQ(cubic.s_min[cubic.brick_index(0, 0, 1)], 0.5f);  // z 16: 16 away from slice 0
  EXPECT_FLOAT_EQ(cubic.s_max[cubic.brick_index(2, 0, 0)], 0.9f);
}

TEST(CubicBrickRanges, SlabRangesOfTwoHalosEqualThoseOfOnePass) {
  const Dims d{37, 21, 30};
  const std::vector<float> s = random_values(d, 5);
  SlabRanges slabs(d, 8, 2);
  const std::size_t slice = d[0] * d[1];
  for (std::size_t z0 : {std::size_t(20), std::size_t(0), std::size_t(7)}) {  // any order, any slab sizes
    const std::size_t n = z0 == 20 ? 10 : z0 == 0 ? 7 : 13;
    slabs.add(z0, n, std::span(s).subspan(z0 * slice, n * slice));
  }
  for (std::size_t halo : {1, 2}) {
    const BrickRanges gathered = brick_ranges(slabs, halo), whole = brick_ranges(d, s, 8, halo);
    EXPECT_EQ(gathered.halo_voxels, halo);
    EXPECT_EQ(gathered.s_min, whole.s_min) << "halo " << halo;
    EXPECT_EQ(gathered.s_max, whole.s_max) << "halo " << halo;
  }
  EXPECT_THROW(brick_ranges(SlabRanges(d, 8), 2), std::invalid_argument);  // not gathered
  EXPECT_THROW(cubic_brick_ranges(ReconstructionFilter::BSpline, brick_ranges(d, s, 8)), std::invalid_argument);
}

// The largest excess over the bounds at random points of every brick's region, per filter: the
// value outside [s_min, s_max], |ds/du| over g's bound (scale 1 per axis).
struct Excess {
  double value = -1.0, slope = -1.0, g = -1.0;
  double overshoot = 0.0;  // Catmull-Rom: the value's largest distance past its taps' range, per width
};

Excess worst_excess(ReconstructionFilter filter, const Dims& d, const std::vector<float>& taps, std::mt19937& rng) {
  const glm::dvec3 h{0.8, 1.0, 1.25};
  const glm::dvec3 scale = glm::dvec3(1.0) / h;  // grad f / g_max per ds/du: any scale will do
  const BrickRanges tap = cubic_tap_ranges(d, taps, 8);
  const BrickRanges r = cubic_brick_ranges(filter, tap, glm::length(scale));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Excess e;
  for (std::size_t bz = 0; bz < r.bricks[2]; ++bz)
    for (std::size_t by = 0; by < r.bricks[1]; ++by)
      for (std::size_t bx = 0; bx < r.bricks[0]; ++bx) {
        const std::size_t b = r.brick_index(bx, by, bz);
        const auto first = r.first_voxel(bx, by, bz), end = r.end_voxel(bx, by, bz);
        for (int k = 0; k < 400; ++k) {
          // u in [first - 1/2, end - 1/2] per axis, the region's faces (and the box's) included.
          glm::dvec3 u;
          for (int a = 0; a < 3; ++a) {
            const double t = k < 8 ? double((k >> a) & 1) : unit(rng);  // the corners exactly
            u[a] = double(first[a]) - 0.5 + t * double(end[a] - first[a]);
          }
          const glm::dvec3 p = (u + 0.5 - 0.5 * glm::dvec3(d[0], d[1], d[2])) * h;
          glm::dvec3 du;
          const double s = cubic_cell(filter, d, h, p).sample(taps.data(), &du);
          e.value = std::max({e.value, r.s_min[b] - s, s - r.s_max[b]});
          const double width = tap.s_max[b] - tap.s_min[b];
          const double slope_bound = cubic_slope_per_range(filter) * width;
          e.slope = std::max(e.slope, std::max({std::abs(du.x), std::abs(du.y), std::abs(du.z)}) - slope_bound - 1e-12);
          e.g = std::max(e.g, std::min(1.0, glm::length(du * scale)) - r.g_max[b]);
          if (width > 0.0)
            e.overshoot = std::max({e.overshoot, (tap.s_min[b] - s) / width, (s - tap.s_max[b]) / width});
        }
      }
  return e;
}

TEST(CubicBrickRanges, BoundTheBSplineAndItsDerivativeAtRandomPoints) {
  std::mt19937 rng(11);
  for (const Dims d : {Dims{19, 24, 17}, Dims{8, 9, 30}, Dims{33, 5, 12}})
    for (int variant = 0; variant < 2; ++variant) {
      std::vector<float> c = variant == 0 ? random_values(d, 3) : blocky_values(d, 3);
      bspline_prefilter(c, d);  // the coefficients overshoot [0, 1]: what the ranges are of
      const Excess e = worst_excess(ReconstructionFilter::BSpline, d, c, rng);
      EXPECT_LE(e.value, 1e-12) << d[0] << "x" << d[1] << "x" << d[2];
      EXPECT_LE(e.slope, 1e-9);
      EXPECT_LE(e.g, 0.0);
      EXPECT_LE(e.overshoot, 1e-12);  // a convex combination: inside its taps' range
    }
}

TEST(CubicBrickRanges, BoundCatmullRomAndItsDerivativeAtRandomPoints) {
  std::mt19937 rng(12);
  double overshoot = 0.0;
  for (const Dims d : {Dims{19, 24, 17}, Dims{8, 9, 30}, Dims{33, 5, 12}})
    for (int variant = 0; variant < 2; ++variant) {
      const std::vector<float> s = variant == 0 ? random_values(d, 4) : blocky_values(d, 4);
      const Excess e = worst_excess(ReconstructionFilter::CatmullRom, d, s, rng);
      EXPECT_LE(e.value, 1e-12) << d[0] << "x" << d[1] << "x" << d[2];
      EXPECT_LE(e.slope, 1e-9);
      EXPECT_LE(e.g, 0.0);
      overshoot = std::max(overshoot, e.overshoot);
    }
  EXPECT_GT(overshoot, 0.05);  // it does reach past its taps' range
  EXPECT_LE(overshoot, kCatmullRomOvershoot + 1e-9);
}

// The bounds are the filters' largest: taps at hi where a weight is positive reach them.
TEST(CubicBrickRanges, TheBoundsAreReached) {
  const CubicWeights cr = catmull_rom_weights(0.5), b = bspline_weights(0.5);
  double positive = 0.0;
  for (int i = 0; i < 64; ++i) {
    const double w = cr.w[i % 4] * cr.w[(i / 4) % 4] * cr.w[i / 16];
    positive += std::max(w, 0.0);
  }
  EXPECT_NEAR(positive - 1.0, kCatmullRomOvershoot, 1e-12);
  // Derivatives along x at f = 1/2: the positive parts of the combination's coefficients.
  double cr_slope = 0.0, b_slope = 0.0;
  for (int i = 0; i < 64; ++i) {
    cr_slope += std::max(cr.dw[i % 4] * cr.w[(i / 4) % 4] * cr.w[i / 16], 0.0);
    b_slope += std::max(b.dw[i % 4] * b.w[(i / 4) % 4] * b.w[i / 16], 0.0);
  }
  EXPECT_NEAR(b_slope, cubic_slope_per_range(ReconstructionFilter::BSpline), 1e-12);
  EXPECT_NEAR(cr_slope, cubic_slope_per_range(ReconstructionFilter::CatmullRom), 1e-12);
  // And nowhere in the cell more than there.
  for (int k = 0; k <= 100; ++k) {
    const CubicWeights w = catmull_rom_weights(k / 100.0);
    double p = 0.0, n = 0.0, dpos = 0.0;
    for (int a = 0; a < 4; ++a) (w.w[a] > 0 ? p : n) += std::abs(w.w[a]), dpos += std::max(w.dw[a], 0.0);
    EXPECT_LE((std::pow(p + n, 3) + 1.0) / 2.0 - 1.0, kCatmullRomOvershoot + 1e-12);
    EXPECT_LE(dpos * (p + n) * (p + n), cubic_slope_per_range(ReconstructionFilter::CatmullRom) + 1e-12);
  }
}

}  // namespace
}  // namespace tfwb
