#pragma once
// A linear RGBA float image (DESIGN.md: images are linear RGBA in [0, 1]) and the error metrics
// every render test and benchmark uses. Pixels are premultiplied (associated) RGBA, row 0 at the
// top, x fastest.
#include <array>
#include <cstddef>
#include <vector>

namespace tfwb {

using Rgbf = std::array<float, 3>;
using Rgbaf = std::array<float, 4>;

struct RgbaImage {
  int width = 0;
  int height = 0;
  std::vector<float> pixels;  // width * height * 4

  RgbaImage() = default;
  RgbaImage(int width, int height);  // all zero (transparent black)

  std::size_t pixel_count() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }
  float* pixel(int x, int y) { return pixels.data() + 4 * (static_cast<std::size_t>(y) * width + x); }
  const float* pixel(int x, int y) const { return pixels.data() + 4 * (static_cast<std::size_t>(y) * width + x); }
  Rgbaf at(int x, int y) const {
    const float* p = pixel(x, y);
    return {p[0], p[1], p[2], p[3]};
  }
};

// Error of `image` against `reference` over all four premultiplied channels of every pixel
// (DESIGN.md): RMSE, the largest absolute difference, and PSNR = 20 log10(1 / RMSE)
// (infinite for identical images). Throws std::invalid_argument when the sizes differ.
struct ImageError {
  double rmse = 0.0;
  double max_abs = 0.0;
  double psnr_db = 0.0;
};
ImageError compare_images(const RgbaImage& image, const RgbaImage& reference);

// The image over an opaque background: C + (1 - alpha) background, alpha = 1.
RgbaImage composite_over(const RgbaImage& image, const Rgbf& background);

// The image resampled to width x height by bilinear interpolation of its premultiplied RGBA,
// pixel centres aligned (pixel (x, y) of the result samples the source at
// ((x + 1/2) w / width - 1/2, (y + 1/2) h / height - 1/2), clamped to the edge pixels): how a
// reduced frame is shown at full size and measured there.
RgbaImage resize_bilinear(const RgbaImage& image, int width, int height);

}  // namespace tfwb
