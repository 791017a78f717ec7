// Synthetic volumes: the documented fields, sizes, types, and errors for bad names.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_io.h"

using namespace tfwb;

namespace {
double coord(std::size_t i, std::size_t n) { return -1.0 + 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n); }
}  // namespace

TEST(Synthetic, DefaultSizesAndTypes) {
  const Volume phantom = make_synthetic("synthetic:phantom:32");
  EXPECT_EQ(phantom.dims(), (Dims{32, 32, 32}));
  EXPECT_EQ(phantom.type(), ScalarType::I16);
  EXPECT_EQ(make_synthetic("synthetic:marschner-lobb").dims()[0], 41u);
  EXPECT_EQ(make_synthetic("synthetic:legendre").dims()[0], 16u);
  EXPECT_EQ(load_volume("synthetic:sphere:8").type(), ScalarType::F32);
}

TEST(Synthetic, PhantomHasItsMaterialsWhereDocumented) {
  using M = PhantomMaterials;
  const std::size_t n = 64;
  const Volume v = make_synthetic("synthetic:phantom:64");
  EXPECT_EQ(v.value(0, 0, 0), M::air);             // corner: far outside the skin
  EXPECT_NEAR(v.value(n / 2, n / 2 - 12, n / 2), M::soft_tissue, 1.0);  // inside the shell, off the vessel
  // Along +x through the centre, the bone shell lies between 0.70 and 0.90 of the skin radius.
  const double mid_shell = 0.5 * (kPhantomBoneOuter + kPhantomBoneInner) * kPhantomSkinRadii[0];
  std::size_t best = 0;
  for (std::size_t x = 0; x < n; ++x)
    if (std::abs(coord(x, n) - mid_shell) < std::abs(coord(best, n) - mid_shell)) best = x;
  EXPECT_GT(v.value(best, n / 2, n / 2), 0.85 * M::bone);
  // Boundaries are blurred: some voxels lie strictly between air and tissue.
  std::size_t between = 0;
  for (std::size_t x = 0; x < n; ++x) {
    const double value = v.value(x, n / 2, n / 2);
    between += value > M::air + 50 && value < M::soft_tissue - 50;
  }
  EXPECT_GE(between, 2u);
  EXPECT_EQ(v.range().min, M::air);
  EXPECT_LE(v.range().max, M::bone + M::vessel);
}

TEST(Synthetic, MarschnerLobbMatchesItsFormula) {
  const std::size_t n = 41;
  const Volume v = make_synthetic("synthetic:marschner-lobb");
  const double x = coord(7, n), y = coord(30, n), z = coord(12, n);
  const double pi = std::numbers::pi;
  const double rho_r = std::cos(2 * pi * 6 * std::cos(pi * std::hypot(x, y) / 2));
  const double expected = (1 - std::sin(pi * z / 2) + 0.25 * (1 + rho_r)) / 2.5;
  EXPECT_NEAR(v.value(7, 30, 12), expected, 1e-6);
  EXPECT_GE(v.range().min, 0.0);
  EXPECT_LE(v.range().max, 1.0);
}

TEST(Synthetic, SphereAndLegendreFields) {
  const Volume s = make_synthetic("synthetic:sphere:16");
  EXPECT_NEAR(s.value(8, 8, 8), 1.0 - std::sqrt(3.0) / 16.0, 1e-6);  // voxel centre next to the middle
  const Volume l = make_synthetic("synthetic:legendre:16");
  const double x = coord(2, 16), y = coord(5, 16), z = coord(13, 16);
  EXPECT_NEAR(l.value(2, 5, 13), 0.5 + 0.5 * (x * x - y * y) * z, 1e-6);
}

TEST(Synthetic, BadNamesAndSizesAreClearErrors) {
  EXPECT_THROW(make_synthetic("synthetic:teapot"), Error);
  EXPECT_THROW(make_synthetic("synthetic:phantom:0"), Error);
  EXPECT_THROW(make_synthetic("synthetic:phantom:abc"), Error);
  EXPECT_THROW(make_synthetic("synthetic:phantom:4096"), Error);
  try {
    make_synthetic("synthetic:teapot");
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "synthetic:teapot");
    EXPECT_NE(std::string(e.what()).find("phantom"), std::string::npos);
  }
}
