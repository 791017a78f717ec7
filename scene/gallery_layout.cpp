// Grid layout and the picture of the design gallery (scene/gallery_layout.h).
#include "scene/gallery_layout.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace tfwb {

GalleryLayout grid_layout(const std::vector<std::array<double, 2>>& points) {
  GalleryLayout layout;
  const int k = static_cast<int>(points.size());
  layout.cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max(k, 1))))) + 1;
  layout.rows = (k + layout.cols - 1) / layout.cols + 1;
  std::array<double, 2> lo{0.0, 0.0}, hi{0.0, 0.0};
  for (std::size_t axis = 0; axis < 2; ++axis)
    if (!points.empty()) {
      const auto [mn, mx] = std::minmax_element(points.begin(), points.end(),
                                                [&](const auto& a, const auto& b) { return a[axis] < b[axis]; });
      lo[axis] = (*mn)[axis], hi[axis] = (*mx)[axis];
    }
  const auto scaled = [&](double v, std::size_t axis, int cells) {
    const double span = hi[axis] - lo[axis];
    return span > 0.0 ? (v - lo[axis]) / span * (cells - 1) : 0.5 * (cells - 1);
  };
  std::vector<bool> taken(static_cast<std::size_t>(layout.cols * layout.rows), false);
  for (const auto& p : points) {
    const double x = scaled(p[0], 0, layout.cols), y = scaled(p[1], 1, layout.rows);
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int c = 0; c < layout.cols * layout.rows; ++c) {
      if (taken[static_cast<std::size_t>(c)]) continue;
      const double dx = c % layout.cols - x, dy = c / layout.cols - y, dist = dx * dx + dy * dy;
      if (dist < best_d) best_d = dist, best = c;
    }
    taken[static_cast<std::size_t>(best)] = true;
    layout.cells.push_back({best % layout.cols, best / layout.cols});
  }
  return layout;
}

RgbaImage compose_gallery(const std::vector<RgbaImage>& thumbnails, const GalleryLayout& layout) {
  if (thumbnails.size() != layout.cells.size()) throw std::invalid_argument("one cell per thumbnail is needed");
  if (thumbnails.empty()) throw std::invalid_argument("a gallery needs at least one thumbnail");
  const int w = thumbnails[0].width, h = thumbnails[0].height;
  const int width = layout.cols * (w + kGalleryGapPx) + kGalleryGapPx;
  const int height = layout.rows * (h + kGalleryGapPx) + kGalleryGapPx;
  cv::Mat picture(height, width, CV_8UC3, cv::Scalar(38, 38, 38));
  const auto byte = [](float v) { return static_cast<unsigned char>(std::lround(255.0f * std::clamp(v, 0.0f, 1.0f))); };
  for (std::size_t t = 0; t < thumbnails.size(); ++t) {
    const RgbaImage& image = thumbnails[t];
    if (image.width != w || image.height != h) throw std::invalid_argument("the thumbnails differ in size");
    const int x0 = kGalleryGapPx + layout.cells[t].col * (w + kGalleryGapPx);
    const int y0 = kGalleryGapPx + layout.cells[t].row * (h + kGalleryGapPx);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const float* p = image.pixel(x, y);  // premultiplied over black: the colour as it is
        auto& q = picture.at<cv::Vec3b>(y0 + y, x0 + x);
        q = cv::Vec3b(byte(p[0]), byte(p[1]), byte(p[2]));
      }
    const std::string label = std::to_string(t);
    const cv::Point at(x0 + 4, y0 + 16);
    cv::putText(picture, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(picture, label, at, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  RgbaImage out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const auto& q = picture.at<cv::Vec3b>(y, x);
      float* p = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(q[c]) / 255.0f;
      p[3] = 1.0f;
    }
  return out;
}

}  // namespace tfwb
