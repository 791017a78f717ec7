#include "classify/analysis/histogram_image.h"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"

namespace tfwb {
namespace {

int cell_pixels(std::size_t bins, std::size_t target_pixels) {
  return static_cast<int>(std::max<std::size_t>(1, target_pixels / bins));
}

// Rows [height - round(d * height), height) of the columns [x0, x1) become `grey`.
void draw_bar(cv::Mat& image, int x0, int x1, float d, unsigned char grey) {
  const int height = image.rows;
  const int top = height - static_cast<int>(std::lround(static_cast<double>(d) * height));
  for (int y = std::max(top, 0); y < height; ++y) std::fill(image.ptr<unsigned char>(y) + x0, image.ptr<unsigned char>(y) + x1, grey);
}

void append_number(std::string& out, double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

void append_count(std::string& out, double count) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, static_cast<unsigned long long>(count));
  out.append(buffer, result.ptr);
}

}  // namespace

cv::Mat histogram_1d_image(const Histogram1D& histogram, Histogram1DView view) {
  const std::size_t bins = histogram.bins();
  const int bar = cell_pixels(bins, 512);
  cv::Mat image(kHistogram1DImageHeight, static_cast<int>(bins) * bar, CV_8UC1, cv::Scalar(255));
  const std::vector<float> linear = histogram.display(CountScale::Linear);
  const std::vector<float> log = histogram.display(CountScale::Log);
  for (std::size_t i = 0; i < bins; ++i) {
    const int x0 = static_cast<int>(i) * bar, x1 = x0 + bar;
    if (view != Histogram1DView::Linear) draw_bar(image, x0, x1, log[i], kLogGrey);
    if (view != Histogram1DView::Log) draw_bar(image, x0, x1, linear[i], 0);
  }
  return image;
}

cv::Mat histogram_2d_image(const Histogram2D& histogram, CountScale scale) {
  const int cx = cell_pixels(histogram.value_bins, 256), cy = cell_pixels(histogram.gradient_bins, 256);
  const int width = static_cast<int>(histogram.value_bins) * cx, height = static_cast<int>(histogram.gradient_bins) * cy;
  cv::Mat image(height, width, CV_8UC1);
  const std::vector<float> d = histogram.display(scale);
  for (int y = 0; y < height; ++y) {
    const std::size_t g = histogram.gradient_bins - 1 - static_cast<std::size_t>(y / cy);  // g grows upward
    unsigned char* row = image.ptr<unsigned char>(y);
    for (int x = 0; x < width; ++x) {
      const float shown = d[g * histogram.value_bins + static_cast<std::size_t>(x / cx)];
      row[x] = static_cast<unsigned char>(std::lround(255.0 * (1.0 - static_cast<double>(shown))));
    }
  }
  return image;
}

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> encoded;
  try {
    if (!cv::imencode(".png", image, encoded)) throw Error(path.string(), "", "OpenCV could not encode the PNG");
  } catch (const cv::Exception& e) {
    throw Error(path.string(), "", std::string("OpenCV could not encode the PNG: ") + e.what());
  }
  write_file_atomic(path, std::as_bytes(std::span(encoded)));
}

std::string histogram_csv(const Histogram1D& histogram) {
  std::string out = "bin,value_lo,value_hi,count\n";
  for (std::size_t i = 0; i < histogram.bins(); ++i) {
    out += std::to_string(i);
    out += ',';
    append_number(out, histogram.bin_lo(i));
    out += ',';
    append_number(out, histogram.bin_hi(i));
    out += ',';
    append_count(out, histogram.counts[i]);
    out += '\n';
  }
  return out;
}

std::string histogram_csv(const Histogram2D& histogram) {
  const std::size_t nv = histogram.value_bins, ng = histogram.gradient_bins;
  const ValueWindow& w = histogram.window;
  std::string out = histogram.y_range ? "y_lo,y_hi" : "g_lo,g_hi";
  // The second axis' bin ends: g in [0, 1], or y in the y volume's data units.
  const ValueWindow axis = histogram.y_range.value_or(ValueWindow{0.0, 1.0});
  const auto axis_at = [&](std::size_t bin) {
    return bin == ng ? axis.hi : axis.lo + (axis.hi - axis.lo) * static_cast<double>(bin) / static_cast<double>(ng);
  };
  for (std::size_t v = 0; v < nv; ++v) {
    out += ',';
    append_number(out, w.lo + (w.hi - w.lo) * static_cast<double>(v) / static_cast<double>(nv));
  }
  out += '\n';
  for (std::size_t g = 0; g < ng; ++g) {
    append_number(out, axis_at(g));
    out += ',';
    append_number(out, axis_at(g + 1));
    for (std::size_t v = 0; v < nv; ++v) {
      out += ',';
      append_count(out, histogram.count(v, g));
    }
    out += '\n';
  }
  return out;
}

void write_histogram_csv(const std::filesystem::path& path, const Histogram1D& histogram) {
  write_file_atomic(path, histogram_csv(histogram));
}

void write_histogram_csv(const std::filesystem::path& path, const Histogram2D& histogram) {
  write_file_atomic(path, histogram_csv(histogram));
}

}  // namespace tfwb
