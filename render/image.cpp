#include "render/image.h"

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

}  // namespace tfwb
