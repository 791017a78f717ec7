#pragma once
// The reference image's row loop: every pixel's colour and estimated error, multi-threaded over
// rows (classify/parallel.h), with the image's error summary (render_reference_estimated).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <functional>
#include <vector>

#include "classify/parallel.h"
#include "render/reference/adaptive_ray.h"
#include "render/reference/reference_integrator.h"

namespace tfwb {

// pixel(x, y, error, segments) -> Rgbaf; progress (may be empty) gets the fraction of rows done.
template <class Pixel>
ReferenceResult integrate_image(int width, int height, const std::function<void(double)>& progress, const Pixel& pixel) {
  ReferenceResult result{RgbaImage(width, height), std::vector<float>(static_cast<std::size_t>(width) * height, 0.f)};
  std::vector<std::size_t> segments(result.pixel_error.size(), 0);
  std::atomic<std::size_t> rows_done{0};
  const auto rows = static_cast<std::size_t>(height);
  parallel_for(0, rows, [&](std::size_t lo, std::size_t hi) {
    for (std::size_t y = lo; y < hi; ++y) {
      for (int x = 0; x < width; ++x) {
        const std::size_t i = y * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
        double error = 0.0;
        const Rgbaf c = pixel(x, static_cast<int>(y), error, segments[i]);
        result.pixel_error[i] = static_cast<float>(error);
        std::copy(c.begin(), c.end(), result.image.pixel(x, static_cast<int>(y)));
      }
      const std::size_t done = ++rows_done;
      if (progress) progress(static_cast<double>(done) / static_cast<double>(rows));
    }
  });
  summarize_pixel_errors(result.pixel_error, segments, result.max_error, result.rms_error, result.mean_segments);
  return result;
}

}  // namespace tfwb
