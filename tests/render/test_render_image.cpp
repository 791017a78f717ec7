// Image type, error metrics and the PNG/PFM writers and readers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "classify/error.h"
#include "render/image/image.h"
#include "render/image/image_io.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

RgbaImage gradient_image(int w, int h, bool opaque) {
  RgbaImage image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = image.pixel(x, y);
      const float a = opaque ? 1.f : static_cast<float>(x + 1) / static_cast<float>(w);
      p[0] = a * static_cast<float>(x) / static_cast<float>(w - 1);
      p[1] = a * static_cast<float>(y) / static_cast<float>(h - 1);
      p[2] = a * 0.3f;
      p[3] = a;
    }
  return image;
}

TEST(ImageError, MatchesHandComputedValues) {
  RgbaImage a(2, 1), b(2, 1);
  b.pixel(1, 0)[2] = 0.5f;  // one of 8 samples differs by 0.5
  const ImageError e = compare_images(a, b);
  EXPECT_DOUBLE_EQ(e.rmse, std::sqrt(0.25 / 8.0));
  EXPECT_DOUBLE_EQ(e.max_abs, 0.5);
  EXPECT_NEAR(e.psnr_db, 20.0 * std::log10(1.0 / std::sqrt(0.25 / 8.0)), 1e-12);
  EXPECT_TRUE(std::isinf(compare_images(a, a).psnr_db));
  EXPECT_EQ(compare_images(a, a).rmse, 0.0);
  EXPECT_THROW(compare_images(a, RgbaImage(1, 2)), std::invalid_argument);
}

TEST(CompositeOver, AddsTheBackgroundBehindTransparentPixels) {
  RgbaImage image(1, 1);
  float* p = image.pixel(0, 0);
  p[0] = 0.2f, p[1] = 0.1f, p[2] = 0.f, p[3] = 0.25f;
  const Rgbaf out = composite_over(image, {1.f, 0.5f, 0.f}).at(0, 0);
  EXPECT_FLOAT_EQ(out[0], 0.2f + 0.75f);
  EXPECT_FLOAT_EQ(out[1], 0.1f + 0.375f);
  EXPECT_FLOAT_EQ(out[2], 0.f);
  EXPECT_FLOAT_EQ(out[3], 1.f);
}

// Bilinear interpolation reproduces a linear image exactly where the taps lie inside it, keeps
// a constant, and clamps at the edges; doubling puts the taps at 1/4 and 3/4 between pixels.
TEST(ResizeBilinear, DoublingIsExactOnALinearImageAndClampsAtTheEdges) {
  RgbaImage small(4, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      float* p = small.pixel(x, y);
      p[0] = 0.1f * static_cast<float>(x);
      p[1] = 0.2f * static_cast<float>(y);
      p[2] = 0.5f;
      p[3] = 0.05f * static_cast<float>(x + y);
    }
  const RgbaImage big = resize_bilinear(small, 8, 6);
  ASSERT_EQ(big.width, 8);
  ASSERT_EQ(big.height, 6);
  for (int y = 0; y < 6; ++y)
    for (int x = 0; x < 8; ++x) {
      // Source coordinate (x + 1/2) / 2 - 1/2, clamped to the outermost pixel centres.
      const float u = std::clamp((x + 0.5f) / 2.f - 0.5f, 0.f, 3.f), v = std::clamp((y + 0.5f) / 2.f - 0.5f, 0.f, 2.f);
      const Rgbaf p = big.at(x, y);
      EXPECT_NEAR(p[0], 0.1f * u, 1e-6) << x << "," << y;
      EXPECT_NEAR(p[1], 0.2f * v, 1e-6) << x << "," << y;
      EXPECT_FLOAT_EQ(p[2], 0.5f);
      EXPECT_NEAR(p[3], 0.05f * (u + v), 1e-6) << x << "," << y;
    }
  // The same size is the identity.
  EXPECT_EQ(compare_images(resize_bilinear(small, 4, 3), small).max_abs, 0.0);
}

TEST(Pfm, RoundTripIsExact) {
  test::TempDir dir;
  const RgbaImage image = gradient_image(13, 7, true);
  write_pfm(dir / "a.pfm", image);
  const RgbaImage back = read_pfm(dir / "a.pfm");
  ASSERT_EQ(back.width, 13);
  ASSERT_EQ(back.height, 7);
  EXPECT_EQ(compare_images(back, image).max_abs, 0.0);
}

// write_pfm and write_pfm_alpha together hold a premultiplied image whole: RGB, then alpha as a
// grey PFM (read back into every colour channel).
TEST(Pfm, AlphaGoesIntoAGreyPfmExactly) {
  test::TempDir dir;
  RgbaImage image = gradient_image(9, 5, true);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) image.pixel(x, y)[3] = 0.1f * static_cast<float>(x) + 0.013f * static_cast<float>(y);
  write_pfm_alpha(dir / "alpha.pfm", image);
  const RgbaImage back = read_pfm(dir / "alpha.pfm");
  ASSERT_EQ(back.width, 9);
  ASSERT_EQ(back.height, 5);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 3; ++c) EXPECT_EQ(back.at(x, y)[c], image.at(x, y)[3]) << x << "," << y;
  // The header "Pf\n9 5\n-1.0\n" (12 bytes) and one float per pixel: a single channel.
  EXPECT_EQ(std::filesystem::file_size(dir / "alpha.pfm"), 12u + 9u * 5u * sizeof(float));
}

TEST(Pfm, RejectsBrokenFilesWithAReason) {
  test::TempDir dir;
  std::ofstream(dir / "bad.pfm") << "P6\n2 2\n255\n";
  EXPECT_THROW(read_pfm(dir / "bad.pfm"), Error);
  std::ofstream(dir / "short.pfm") << "PF\n4 4\n-1.0\n0123";
  try {
    read_pfm(dir / "short.pfm");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(Png, EightBitRoundTripIsWithinHalfACode) {
  test::TempDir dir;
  const RgbaImage image = gradient_image(17, 9, true);
  write_png(dir / "a.png", image, PngDepth::Bits8);
  EXPECT_LE(compare_images(read_png(dir / "a.png"), image).max_abs, 0.5 / 255.0 + 1e-6);
}

TEST(Png, SixteenBitRoundTripKeepsStraightAlpha) {
  test::TempDir dir;
  const RgbaImage image = gradient_image(17, 9, false);
  write_png(dir / "a.png", image, PngDepth::Bits16);
  const RgbaImage back = read_png(dir / "a.png");
  // Colour is stored straight (C / alpha) and multiplied back: error stays near one code.
  EXPECT_LE(compare_images(back, image).max_abs, 1.5 / 65535.0);
}

TEST(Png, WriteFailureLeavesNoFile) {
  test::TempDir dir;
  EXPECT_THROW(write_png(dir / "missing-folder" / "a.png", RgbaImage(2, 2)), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing-folder"));
}

}  // namespace
}  // namespace tfwb
