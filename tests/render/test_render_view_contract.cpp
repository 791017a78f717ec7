// The `--view +z` contract of `tfwb render` (docs/rendering.md): orthographic, looking along +z,
// and with --size equal to the volume's x by y dims, pixel (i, j) is the ray through the voxel
// centres (i, j, *), entering at z = 0. This test writes a raw volume, renders it through the
// command, and integrates each voxel column itself from the documented `--tf ramp`, with none of
// tfwb's code: s is linear between the voxel centres along z and constant in the outer half
// voxels, the TF is piecewise linear on its 256 nodes, and the column's emission-absorption
// integral is taken with a fine midpoint rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <vector>

#include "render/image/image_io.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

constexpr int kNx = 12, kNy = 9, kNz = 10;
constexpr double kSpacing[3] = {0.7, 1.3, 2.0};  // anisotropic on purpose; l0 = 0.7 mm

// Voxel values in [0, 1] with 0 and 1 present, so the default window maps v to s = v.
std::vector<float> column_volume() {
  std::vector<float> v(kNx * kNy * kNz);
  for (int z = 0; z < kNz; ++z)
    for (int y = 0; y < kNy; ++y)
      for (int x = 0; x < kNx; ++x) {
        const double a = 0.5 + 0.5 * std::sin(0.9 * x + 0.35 * y * y - 0.7 * z + 0.2 * x * z);
        v[x + kNx * (y + kNy * z)] = static_cast<float>(a);
      }
  v[0] = 0.f;
  v[1] = 1.f;
  return v;
}

// `--tf ramp` as docs/rendering.md defines it, on 256 nodes s_i = i / 255: t = clamp((s - 0.3) /
// 0.7, 0, 1), opacity 0.6 t^4 for l0, colour (0.35 + 0.65 t, 0.45 + 0.4 t, 0.85 - 0.6 t).
std::array<double, 4> ramp_node(int i) {
  const double s = i / 255.0, t = std::clamp((s - 0.3) / 0.7, 0.0, 1.0);
  return {0.35 + 0.65 * t, 0.45 + 0.4 * t, 0.85 - 0.6 * t, 0.6 * t * t * t * t};
}

std::array<double, 4> ramp_tf(double s) {
  const double x = std::clamp(s, 0.0, 1.0) * 255.0;
  const int i = std::min(static_cast<int>(x), 254);
  const double w = x - i;
  const auto a = ramp_node(i), b = ramp_node(i + 1);
  return {a[0] + w * (b[0] - a[0]), a[1] + w * (b[1] - a[1]), a[2] + w * (b[2] - a[2]), a[3] + w * (b[3] - a[3])};
}

// Premultiplied RGB of the column (x, y), front (z = 0) to back.
std::array<double, 3> column_integral(const std::vector<float>& v, int x, int y) {
  const double l0 = kSpacing[0], depth = kNz * kSpacing[2];
  const int steps = kNz * 2048;
  const double h = depth / steps;
  std::array<double, 3> color{0, 0, 0};
  double transmittance = 1.0;
  for (int k = 0; k < steps; ++k) {
    const double z_voxels = (k + 0.5) * h / kSpacing[2] - 0.5;  // in voxel-centre coordinates
    const double zc = std::clamp(z_voxels, 0.0, kNz - 1.0);
    const int z0 = std::min(static_cast<int>(zc), kNz - 2);
    const double w = zc - z0;
    const double s = (1.0 - w) * v[x + kNx * (y + kNy * z0)] + w * v[x + kNx * (y + kNy * (z0 + 1))];
    const auto tf = ramp_tf(s);
    const double tau = -std::log(1.0 - tf[3]) / l0;
    const double alpha = 1.0 - std::exp(-tau * h);
    for (int c = 0; c < 3; ++c) color[c] += transmittance * alpha * tf[c];
    transmittance *= 1.0 - alpha;
  }
  return color;
}

struct ContractCase {
  const char* what;
  std::string options;
  double max_abs, rmse;
};

TEST(RenderViewContract, PlusZRendersEqualTheVoxelColumnIntegral) {
  test::TempDir dir;
  const std::vector<float> v = column_volume();
  {
    std::ofstream out(dir / "columns.raw", std::ios::binary);
    out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
  }
  std::vector<std::array<double, 3>> expected;
  double brightest = 0.0;
  for (int y = 0; y < kNy; ++y)
    for (int x = 0; x < kNx; ++x) {
      expected.push_back(column_integral(v, x, y));
      brightest = std::max(brightest, expected.back()[0]);
    }
  ASSERT_GT(brightest, 0.2) << "the columns must be far from transparent for the test to mean something";

  // The reference integrates the same integral: at its default step (1/16 of the smallest
  // spacing) to 1.4e-4 max abs, at a 4x finer step to 3e-6 (its midpoint rule is second order).
  // The slice renderer at 4 slices per voxel (slabs of 0.175 mm) is within its slice-rate error:
  // 1e-3 max abs for post, 4e-3 for preint, whose slabs take s as linear between their ends and
  // so miss the kinks of s at the voxel centres (post samples the true s at each slab's middle).
  for (const ContractCase& c :
       {ContractCase{"CPU reference", "--reference", 3e-4, 4e-5},
        ContractCase{"CPU reference, step 1/64", "--reference --reference-step 0.015625", 1e-5, 2e-6},
        ContractCase{"post, 4 slices per voxel", "--mode post --slices-per-voxel 4", 2e-3, 4e-4},
        ContractCase{"preint, 4 slices per voxel", "--mode preint --slices-per-voxel 4", 6e-3, 1.2e-3}}) {
    SCOPED_TRACE(c.what);
    const auto pfm = dir / "c.pfm";
    const auto r = test::run_command(test::tfwb_exe() + " render " + (dir / "columns.raw").string() +
                                     " --dims 12,9,10 --type f32 --spacing 0.7,1.3,2 --tf ramp --view +z --size 12x9 " +
                                     c.options + " --float " + pfm.string() + " -o " + (dir / "c.png").string() + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const RgbaImage image = read_pfm(pfm);
    ASSERT_EQ(image.width, kNx);
    ASSERT_EQ(image.height, kNy);
    double max_abs = 0.0, sum_sq = 0.0;
    for (int y = 0; y < kNy; ++y)
      for (int x = 0; x < kNx; ++x)
        for (int ch = 0; ch < 3; ++ch) {
          const double d = image.at(x, y)[ch] - expected[x + kNx * y][ch];
          ASSERT_TRUE(std::isfinite(image.at(x, y)[ch]));
          max_abs = std::max(max_abs, std::abs(d));
          sum_sq += d * d;
        }
    const double rmse = std::sqrt(sum_sq / (3.0 * kNx * kNy));
    std::printf("  %s: max abs %.3g, RMSE %.3g against the test's own column integral\n", c.what, max_abs, rmse);
    EXPECT_LT(max_abs, c.max_abs);
    EXPECT_LT(rmse, c.rmse);
  }
}

// The columns are distinguishable: swapping two pixels of the expected image would fail the
// comparison, so the test checks the pixel-to-column mapping and not only the mean.
TEST(RenderViewContract, NeighbouringColumnsDiffer) {
  const std::vector<float> v = column_volume();
  int distinct = 0;
  for (int y = 0; y < kNy; ++y)
    for (int x = 0; x + 1 < kNx; ++x)
      distinct += std::abs(column_integral(v, x, y)[0] - column_integral(v, x + 1, y)[0]) > 1e-2;
  EXPECT_GT(distinct, kNy * (kNx - 1) / 2);
}

}  // namespace
}  // namespace tfwb
