#include "render/image/image_io.h"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"

namespace tfwb {
namespace {

float clamp01(float v) { return std::isnan(v) ? 0.f : std::clamp(v, 0.f, 1.f); }

}  // namespace

void write_png(const std::filesystem::path& path, const RgbaImage& image, PngDepth depth) {
  const bool wide = depth == PngDepth::Bits16;
  const double max_code = wide ? 65535.0 : 255.0;
  cv::Mat mat(image.height, image.width, wide ? CV_16UC4 : CV_8UC4);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      const float a = clamp01(p[3]);
      double straight[4];
      for (int c = 0; c < 3; ++c) straight[c] = a > 0.f ? clamp01(p[c] / a) : 0.0;
      straight[3] = a;
      // OpenCV orders channels B, G, R, A.
      const int order[4] = {2, 1, 0, 3};
      for (int c = 0; c < 4; ++c) {
        const double code = std::round(straight[order[c]] * max_code);
        if (wide)
          mat.ptr<cv::Vec4w>(y)[x][c] = static_cast<unsigned short>(code);
        else
          mat.ptr<cv::Vec4b>(y)[x][c] = static_cast<unsigned char>(code);
      }
    }
  std::vector<unsigned char> encoded;
  if (!cv::imencode(".png", mat, encoded)) throw Error(path.string(), "", "could not encode the image as PNG");
  write_file_atomic(path, std::as_bytes(std::span(encoded)));
}

RgbaImage read_png(const std::filesystem::path& path) {
  const std::vector<std::byte> bytes = read_file_bytes(path);
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<std::byte*>(bytes.data()));
  cv::Mat mat = cv::imdecode(raw, cv::IMREAD_UNCHANGED);
  if (mat.empty()) throw Error(path.string(), "", "not a readable PNG image");
  const int depth = mat.depth();
  if (depth != CV_8U && depth != CV_16U) throw Error(path.string(), "", "PNG with an unsupported sample depth");
  const double max_code = depth == CV_16U ? 65535.0 : 255.0;
  const int channels = mat.channels();
  RgbaImage image(mat.cols, mat.rows);
  for (int y = 0; y < mat.rows; ++y)
    for (int x = 0; x < mat.cols; ++x) {
      double v[4] = {0, 0, 0, max_code};
      for (int c = 0; c < channels; ++c)
        v[c] = depth == CV_16U ? mat.ptr<unsigned short>(y)[x * channels + c] : mat.ptr<unsigned char>(y)[x * channels + c];
      double rgba[4];
      if (channels <= 2) {
        rgba[0] = rgba[1] = rgba[2] = v[0];
        rgba[3] = channels == 2 ? v[1] : max_code;
      } else {  // B, G, R[, A]
        rgba[0] = v[2];
        rgba[1] = v[1];
        rgba[2] = v[0];
        rgba[3] = channels == 4 ? v[3] : max_code;
      }
      float* p = image.pixel(x, y);
      p[3] = static_cast<float>(rgba[3] / max_code);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<float>(rgba[c] / max_code) * p[3];
    }
  return image;
}

namespace {

// A PFM of `channels` (3: colour "PF" of RGB; 1: grey "Pf" of alpha), little-endian, rows bottom to top.
void write_pfm_channels(const std::filesystem::path& path, const RgbaImage& image, int channels) {
  std::ostringstream header;
  // A negative scale marks little-endian samples.
  header << (channels == 3 ? "PF" : "Pf") << "\n" << image.width << " " << image.height << "\n-1.0\n";
  const std::string head = header.str();
  const std::size_t pixel_bytes = static_cast<std::size_t>(channels) * sizeof(float);
  std::vector<std::byte> out(head.size() + image.pixel_count() * pixel_bytes);
  std::memcpy(out.data(), head.data(), head.size());
  std::byte* dst = out.data() + head.size();
  for (int y = image.height - 1; y >= 0; --y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      float samples[3] = {p[0], p[1], p[2]};
      if (channels == 1) samples[0] = p[3];
      const auto bytes = std::as_writable_bytes(std::span(samples, static_cast<std::size_t>(channels)));
      if (host_endian() == Endian::Big) swap_byte_order(bytes, sizeof(float));
      std::memcpy(dst, bytes.data(), pixel_bytes);
      dst += pixel_bytes;
    }
  write_file_atomic(path, out);
}

}  // namespace

void write_pfm(const std::filesystem::path& path, const RgbaImage& image) { write_pfm_channels(path, image, 3); }

void write_pfm_alpha(const std::filesystem::path& path, const RgbaImage& image) { write_pfm_channels(path, image, 1); }

RgbaImage read_pfm(const std::filesystem::path& path) {
  const std::vector<std::byte> bytes = read_file_bytes(path);
  const std::string file = path.string();
  // The header is three whitespace-separated tokens after the magic: width, height, scale.
  std::size_t pos = 0;
  auto token = [&](const char* what) {
    while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    const std::size_t start = pos;
    while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    if (start == pos) throw Error(file, "byte " + std::to_string(start), std::string("PFM header ends before its ") + what);
    return std::string(reinterpret_cast<const char*>(bytes.data()) + start, pos - start);
  };
  const std::string magic = token("magic");
  if (magic != "PF" && magic != "Pf") throw Error(file, "byte 0", "not a PFM file (magic must be PF or Pf, got '" + magic + "')");
  const int channels = magic == "PF" ? 3 : 1;
  long width = 0, height = 0;
  double scale = 0.0;
  try {
    std::size_t used = 0;
    const std::string w = token("width"), h = token("height"), s = token("scale");
    width = std::stol(w, &used);
    if (used != w.size()) throw std::invalid_argument(w);
    height = std::stol(h, &used);
    if (used != h.size()) throw std::invalid_argument(h);
    scale = std::stod(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
  } catch (const std::logic_error&) {
    throw Error(file, "header", "PFM width, height and scale must be numbers");
  }
  if (width <= 0 || height <= 0 || width > 65536 || height > 65536 || scale == 0.0 || !std::isfinite(scale))
    throw Error(file, "header", "PFM size must be 1..65536 and the scale non-zero");
  ++pos;  // exactly one whitespace character ends the header
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * channels;
  if (bytes.size() < pos + count * sizeof(float))
    throw Error(file, "byte " + std::to_string(bytes.size()),
                "PFM data truncated: " + std::to_string(count * sizeof(float)) + " bytes expected after the header");
  std::vector<float> samples(count);
  std::memcpy(samples.data(), bytes.data() + pos, count * sizeof(float));
  const Endian order = scale < 0 ? Endian::Little : Endian::Big;
  if (order != host_endian()) swap_byte_order(std::as_writable_bytes(std::span(samples)), sizeof(float));
  RgbaImage image(static_cast<int>(width), static_cast<int>(height));
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* s = samples.data() + (static_cast<std::size_t>(image.height - 1 - y) * width + x) * channels;
      float* p = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = s[channels == 3 ? c : 0];
      p[3] = 1.f;
    }
  return image;
}

}  // namespace tfwb
