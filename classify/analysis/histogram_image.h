#pragma once
// Pictures and tables of the histograms: 8-bit grey images (OpenCV), PNG and CSV files.
//
// 1D (seed Fig. 17.4a): one bar per bin on a white background, bars rising from the bottom;
//   the log-scaled counts in grey (kLogGrey) behind the linear counts in black. Each bin is
//   max(1, floor(512 / bins)) pixels wide; the image is kHistogram1DImageHeight pixels high.
// 2D (seed Fig. 17.4b): one cell per bin, value along x (left to right), gradient magnitude
//   increasing upward (the bottom row is g bin 0); grey = 255 (1 - d) with d the log-scaled
//   count, so empty bins are white and the most frequent bin is black. Each cell is
//   max(1, floor(256 / bins)) pixels along each axis.
// CSV (comma-separated, one header line, numbers written to round-trip):
//   1D: "bin,value_lo,value_hi,count", one line per bin.
//   2D: header "g_lo,g_hi,<value_lo of value bin 0>,...,<value_lo of bin N-1>", then one line
//       per gradient bin j (g from j/M to (j+1)/M, normalized units): g_lo,g_hi,counts...
//       A joint histogram (y_range set) writes "y_lo,y_hi,..." with its y bins' ends in the
//       y volume's data units.
// Files are written atomically (a failure leaves an existing file as it was); errors throw
// tfwb::Error naming the file.
#include <cstddef>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "classify/analysis/histogram.h"

namespace tfwb {

enum class Histogram1DView {
  LinearAndLog,  // Fig. 17.4a: linear black over log grey
  Linear,        // linear counts only (black)
  Log,           // log counts only (grey)
};

inline constexpr int kHistogram1DImageHeight = 256;
inline constexpr unsigned char kLogGrey = 160;

// CV_8UC1 images.
cv::Mat histogram_1d_image(const Histogram1D& histogram, Histogram1DView view = Histogram1DView::LinearAndLog);
cv::Mat histogram_2d_image(const Histogram2D& histogram, CountScale scale = CountScale::Log);

// Encodes with cv::imencode and writes atomically.
void write_png(const std::filesystem::path& path, const cv::Mat& image);

std::string histogram_csv(const Histogram1D& histogram);
std::string histogram_csv(const Histogram2D& histogram);
void write_histogram_csv(const std::filesystem::path& path, const Histogram1D& histogram);
void write_histogram_csv(const std::filesystem::path& path, const Histogram2D& histogram);

}  // namespace tfwb
