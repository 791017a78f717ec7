#include "render/image/image.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace tfwb {

RgbaImage::RgbaImage(int w, int h) : width(w), height(h) {
  if (w <= 0 || h <= 0) throw std::invalid_argument("image size must be positive, got " + std::to_string(w) + "x" + std::to_string(h));
  pixels.assign(pixel_count() * 4, 0.f);
}

ImageError compare_images(const RgbaImage& image, const RgbaImage& reference) {
  if (image.width != reference.width || image.height != reference.height)
    throw std::invalid_argument("compare_images: sizes differ (" + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " vs " + std::to_string(reference.width) + "x" +
                                std::to_string(reference.height) + ")");
  double sum = 0.0, max_abs = 0.0;
  for (std::size_t i = 0; i < image.pixels.size(); ++i) {
    const double d = static_cast<double>(image.pixels[i]) - static_cast<double>(reference.pixels[i]);
    sum += d * d;
    max_abs = std::max(max_abs, std::abs(d));
  }
  ImageError e;
  e.rmse = image.pixels.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(image.pixels.size()));
  e.max_abs = max_abs;
  e.psnr_db = e.rmse > 0.0 ? 20.0 * std::log10(1.0 / e.rmse) : std::numeric_limits<double>::infinity();
  return e;
}

RgbaImage composite_over(const RgbaImage& image, const Rgbf& background) {
  RgbaImage out = image;
  for (std::size_t i = 0; i < out.pixel_count(); ++i) {
    float* p = out.pixels.data() + 4 * i;
    const float t = 1.f - p[3];
    for (int c = 0; c < 3; ++c) p[c] += t * background[c];
    p[3] = 1.f;
  }
  return out;
}

RgbaImage resize_bilinear(const RgbaImage& image, int width, int height) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("resize_bilinear: the image is empty");
  RgbaImage out(width, height);
  // Per output column (and row): the two source columns and the weight of the second.
  struct Tap {
    int i0, i1;
    float t;
  };
  const auto taps = [](int from, int to) {
    std::vector<Tap> result(static_cast<std::size_t>(to));
    for (int x = 0; x < to; ++x) {
      const double u = std::clamp((x + 0.5) * from / to - 0.5, 0.0, static_cast<double>(from - 1));
      const int i0 = std::min(static_cast<int>(u), from - 1);
      result[static_cast<std::size_t>(x)] = {i0, std::min(i0 + 1, from - 1), static_cast<float>(u - i0)};
    }
    return result;
  };
  const std::vector<Tap> columns = taps(image.width, width), rows = taps(image.height, height);
  for (int y = 0; y < height; ++y) {
    const Tap& r = rows[static_cast<std::size_t>(y)];
    for (int x = 0; x < width; ++x) {
      const Tap& c = columns[static_cast<std::size_t>(x)];
      const float *p00 = image.pixel(c.i0, r.i0), *p10 = image.pixel(c.i1, r.i0), *p01 = image.pixel(c.i0, r.i1),
                  *p11 = image.pixel(c.i1, r.i1);
      float* q = out.pixel(x, y);
      for (int k = 0; k < 4; ++k) {
        const float top = p00[k] + c.t * (p10[k] - p00[k]), bottom = p01[k] + c.t * (p11[k] - p01[k]);
        q[k] = top + r.t * (bottom - top);
      }
    }
  }
  return out;
}

}  // namespace tfwb
