#include "scene/bench_report.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "classify/error.h"
#include "classify/io/byte_io.h"

namespace tfwb {
namespace {

// PNG, or JPEG (quality 92) when the path ends in .jpg: photographs of renderings compress
// badly as PNG.
void write_image_atomic(const std::filesystem::path& path, const cv::Mat& bgr) {
  std::vector<unsigned char> bytes;
  const bool jpeg = path.extension() == ".jpg";
  const std::vector<int> params = jpeg ? std::vector<int>{cv::IMWRITE_JPEG_QUALITY, 92} : std::vector<int>{};
  if (!cv::imencode(jpeg ? ".jpg" : ".png", bgr, bytes, params)) throw Error(path.string(), "", "could not encode the image");
  write_file_atomic(path, std::span(reinterpret_cast<const std::byte*>(bytes.data()), bytes.size()));
}

std::string format_number(double v, const char* format) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

// Text with a dark outline, readable over images and the plot's white.
void label(cv::Mat& image, const std::string& text, cv::Point at, double scale, const cv::Scalar& color, bool outline) {
  if (outline) cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, color, 1, cv::LINE_AA);
}

// Hue by mode, darker shaded; the cubic filters' curves in the mode's colour turned toward
// another hue (its channels rotated once for the B-spline, twice for Catmull-Rom).
cv::Scalar curve_color(const std::string& mode, bool shading, const std::string& filter) {
  cv::Scalar base = mode == "preclass" ? cv::Scalar(40, 40, 220) : mode == "post" ? cv::Scalar(200, 90, 20)
                                                                              : cv::Scalar(40, 160, 40);
  const int turns = filter == "bspline" ? 1 : filter == "catmull-rom" ? 2 : 0;
  for (int t = 0; t < turns; ++t) base = cv::Scalar(0.5 * base[2] + 0.5 * base[0], base[0], base[1]);
  return shading ? base * 0.6 : base;
}

// The error a row is plotted at: against the analytic image where measured (where the filters
// pay), else against the reference.
double plotted_error(const BenchRow& r) { return std::max(r.rmse_analytic >= 0.0 ? r.rmse_analytic : r.rmse, 1e-8); }

struct Axis {
  double lo_log, hi_log;  // decades
  int from, to;           // pixels
  double map(double v) const { return from + (std::log10(v) - lo_log) / (hi_log - lo_log) * (to - from); }
};

Axis decades(double lo, double hi, int from, int to) {
  double a = std::floor(std::log10(lo)), b = std::ceil(std::log10(hi));
  if (b <= a) b = a + 1;
  return {a, b, from, to};
}

cv::Mat plot_panel(const std::string& scene, const std::vector<const BenchRow*>& rows) {
  const int width = 560, height = 420, left = 70, right = 160, top = 34, bottom = 48;
  cv::Mat panel(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  double t_lo = 1e300, t_hi = 0, e_lo = 1e300, e_hi = 0;
  for (const BenchRow* r : rows) {
    t_lo = std::min(t_lo, r->frame_ms), t_hi = std::max(t_hi, r->frame_ms);
    const double e = plotted_error(*r);
    e_lo = std::min(e_lo, e), e_hi = std::max(e_hi, e);
  }
  t_lo = std::max(t_lo, 1e-3);
  const Axis x = decades(t_lo, t_hi, left, width - right), y = decades(e_lo, e_hi, height - bottom, top);
  // Grid and decade labels.
  for (double d = x.lo_log; d <= x.hi_log + 1e-9; ++d) {
    const int px = static_cast<int>(std::lround(x.map(std::pow(10.0, d))));
    cv::line(panel, {px, top}, {px, height - bottom}, cv::Scalar(225, 225, 225));
    label(panel, format_number(std::pow(10.0, d), "%g"), {px - 12, height - bottom + 18}, 0.42, cv::Scalar(60, 60, 60), false);
  }
  for (double d = y.lo_log; d <= y.hi_log + 1e-9; ++d) {
    const int py = static_cast<int>(std::lround(y.map(std::pow(10.0, d))));
    cv::line(panel, {left, py}, {width - right, py}, cv::Scalar(225, 225, 225));
    label(panel, "1e" + format_number(d, "%.0f"), {8, py + 5}, 0.42, cv::Scalar(60, 60, 60), false);
  }
  cv::rectangle(panel, {left, top}, {width - right, height - bottom}, cv::Scalar(120, 120, 120));
  const bool analytic = std::any_of(rows.begin(), rows.end(), [](const BenchRow* r) { return r->rmse_analytic >= 0.0; });
  label(panel, scene, {analytic ? left + 90 : left, 22}, 0.6, cv::Scalar(0, 0, 0), false);
  label(panel, "frame time (ms, median)", {left + 90, height - 10}, 0.45, cv::Scalar(0, 0, 0), false);
  label(panel, analytic ? "RMSE vs analytic" : "RMSE", {8, top - 10}, 0.45, cv::Scalar(0, 0, 0), false);
  // One curve per (mode, shading, filter), through increasing slice rates.
  std::map<std::tuple<std::string, bool, std::string>, std::vector<const BenchRow*>> curves;
  for (const BenchRow* r : rows) curves[{r->mode, r->shading, r->filter}].push_back(r);
  int legend_y = top + 14;
  for (auto& [key, points] : curves) {
    std::sort(points.begin(), points.end(), [](auto* a, auto* b) { return a->slices_per_voxel < b->slices_per_voxel; });
    const auto& [mode, shading, filter] = key;
    const cv::Scalar color = curve_color(mode, shading, filter);
    std::vector<cv::Point> line;
    for (const BenchRow* r : points)
      line.emplace_back(static_cast<int>(std::lround(x.map(std::max(r->frame_ms, 1e-3)))),
                        static_cast<int>(std::lround(y.map(plotted_error(*r)))));
    cv::polylines(panel, line, false, color, 2, cv::LINE_AA);
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (shading)
        cv::rectangle(panel, line[i] - cv::Point(4, 4), line[i] + cv::Point(4, 4), color, cv::FILLED);
      else
        cv::circle(panel, line[i], 4, color, cv::FILLED, cv::LINE_AA);
      if (i == 0 || i + 1 == line.size())
        label(panel, format_number(points[i]->slices_per_voxel, "%g"), line[i] + cv::Point(6, -6), 0.38, color, false);
    }
    const cv::Point mark(width - right + 14, legend_y);
    cv::line(panel, mark - cv::Point(8, 0), mark + cv::Point(8, 0), color, 2);
    if (shading) cv::rectangle(panel, mark - cv::Point(3, 3), mark + cv::Point(3, 3), color, cv::FILLED);
    else cv::circle(panel, mark, 3, color, cv::FILLED);
    // Short where a filter is named: "preint sh c-rom" fits the legend.
    const bool cubic = filter != "trilinear";
    const std::string text = mode + (shading ? (cubic ? " sh" : " shaded") : "") +
                             (cubic ? " " + std::string(filter == "catmull-rom" ? "c-rom" : filter) : "");
    label(panel, text, mark + cv::Point(14, 5), 0.42, cv::Scalar(0, 0, 0), false);
    legend_y += 22;
  }
  label(panel, "labels: slices/voxel", {width - right + 6, legend_y + 10}, 0.38, cv::Scalar(90, 90, 90), false);
  return panel;
}

cv::Mat to_bgr8(const RgbaImage& image) {
  cv::Mat out(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const Rgbaf p = image.at(x, y);  // premultiplied over black: the colour as it is
      auto byte = [](float v) { return static_cast<unsigned char>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); };
      out.at<cv::Vec3b>(y, x) = {byte(p[2]), byte(p[1]), byte(p[0])};
    }
  return out;
}

}  // namespace

std::string bench_csv(const std::vector<BenchRow>& rows) {
  std::ostringstream out;
  out << "scene,mode,shading,filter,slices_per_voxel,slices,frame_ms_median,frames,table_ms,rmse,max_abs,psnr_db,"
         "reference_ms,rmse_analytic\n";
  for (const BenchRow& r : rows) {
    out << r.scene << ',' << r.mode << ',' << (r.shading ? 1 : 0) << ',' << r.filter << ',' << r.slices_per_voxel << ','
        << r.slices << ',' << r.frame_ms << ',' << r.frames << ',' << r.table_ms << ',' << r.rmse << ',' << r.max_abs << ','
        << r.psnr_db << ',' << r.reference_ms << ',';
    if (r.rmse_analytic >= 0.0) out << r.rmse_analytic;  // empty where not measured
    out << '\n';
  }
  return out.str();
}

void write_error_plot(const std::filesystem::path& path, const std::vector<BenchRow>& rows) {
  std::vector<std::string> scenes;
  for (const BenchRow& r : rows)
    if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
  if (scenes.empty()) throw Error(path.string(), "", "no measurements to plot");
  std::vector<cv::Mat> panels;
  for (const auto& scene : scenes) {
    std::vector<const BenchRow*> mine;
    for (const BenchRow& r : rows)
      if (r.scene == scene) mine.push_back(&r);
    panels.push_back(plot_panel(scene, mine));
  }
  const int columns = std::min<int>(2, static_cast<int>(panels.size()));
  const int rows_n = (static_cast<int>(panels.size()) + columns - 1) / columns;
  cv::Mat sheet(rows_n * panels[0].rows, columns * panels[0].cols, CV_8UC3, cv::Scalar(255, 255, 255));
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int c = static_cast<int>(i) % columns, r = static_cast<int>(i) / columns;
    panels[i].copyTo(sheet(cv::Rect(c * panels[i].cols, r * panels[i].rows, panels[i].cols, panels[i].rows)));
  }
  write_image_atomic(path, sheet);
}

void write_montage(const std::filesystem::path& path, const std::vector<MontageRow>& rows, int tile_px) {
  if (rows.empty() || rows[0].tiles.empty()) throw Error(path.string(), "", "no images for the montage");
  const int image_w = rows[0].tiles[0].image.width, image_h = rows[0].tiles[0].image.height, title_h = 24;
  const double scale = std::min(1.0, static_cast<double>(tile_px) / std::max(image_w, image_h));
  const int tile_w = std::max(1, static_cast<int>(std::lround(image_w * scale)));
  const int tile_h = std::max(1, static_cast<int>(std::lround(image_h * scale)));
  std::size_t columns = 0;
  for (const auto& row : rows) columns = std::max(columns, row.tiles.size());
  cv::Mat sheet(static_cast<int>(rows.size()) * (tile_h + title_h), static_cast<int>(columns) * tile_w, CV_8UC3,
                cv::Scalar(40, 40, 40));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const int y0 = static_cast<int>(r) * (tile_h + title_h);
    label(sheet, rows[r].title, {6, y0 + 17}, 0.5, cv::Scalar(255, 255, 255), false);
    for (std::size_t c = 0; c < rows[r].tiles.size(); ++c) {
      const MontageTile& tile = rows[r].tiles[c];
      if (tile.image.width != image_w || tile.image.height != image_h)
        throw std::invalid_argument("montage tiles must all have the same size");
      cv::Mat bgr = to_bgr8(tile.image);
      if (scale < 1.0) cv::resize(bgr, bgr, cv::Size(tile_w, tile_h), 0, 0, cv::INTER_AREA);
      label(bgr, tile.label, {5, 16}, 0.42, cv::Scalar(255, 255, 255), true);
      bgr.copyTo(sheet(cv::Rect(static_cast<int>(c) * tile_w, y0 + title_h, tile_w, tile_h)));
    }
  }
  write_image_atomic(path, sheet);
}

}  // namespace tfwb
