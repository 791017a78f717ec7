#include "classify/io/dicom_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "classify/error.h"

namespace tfwb {
namespace {

double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3d minus(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d plus_scaled(const Vec3d& a, const Vec3d& b, double s) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }

std::string mm(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g mm", v);
  return text;
}

// Direction cosines written with 6 decimals (as scanners do) are unit within about 1e-5.
constexpr double kUnitTolerance = 1e-4;
// Gaps that differ by less than this fraction of the median gap are equal (scanners round
// positions to 0.01 mm or so).
constexpr double kGapTolerance = 0.01;
// A gap this many times the median gap means slices are missing.
constexpr double kMissingGapFactor = 1.9;

void check_same_geometry(const std::vector<DicomSliceGeometry>& slices, const std::vector<std::string>& names,
                         const std::string& source) {
  const DicomSliceGeometry& first = slices[0];
  if (std::abs(std::sqrt(dot(first.row, first.row)) - 1.0) > kUnitTolerance ||
      std::abs(std::sqrt(dot(first.column, first.column)) - 1.0) > kUnitTolerance ||
      std::abs(dot(first.row, first.column)) > kUnitTolerance)
    throw Error(names[0], "ImageOrientationPatient",
                "the row and column directions are not perpendicular unit vectors");
  if (!(first.spacing_x > 0) || !(first.spacing_y > 0) || !std::isfinite(first.spacing_x) ||
      !std::isfinite(first.spacing_y))
    throw Error(names[0], "PixelSpacing", "the pixel spacing must be positive");
  for (std::size_t i = 1; i < slices.size(); ++i) {
    const DicomSliceGeometry& s = slices[i];
    const double d = std::max(std::abs(dot(s.row, first.row) - 1.0), std::abs(dot(s.column, first.column) - 1.0));
    if (d > kUnitTolerance)
      throw Error(source, "",
                  "the slices have different orientations (" + names[0] + " and " + names[i] +
                      "): the series mixes acquisitions, such as a localizer; read the files of one "
                      "orientation, from a folder of their own");
    if (std::abs(s.spacing_x - first.spacing_x) > 1e-3 * first.spacing_x ||
        std::abs(s.spacing_y - first.spacing_y) > 1e-3 * first.spacing_y)
      throw Error(source, "", "the slices have different pixel spacings (" + names[0] + " and " + names[i] + ")");
  }
}

double median(std::vector<double> values) {
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

}  // namespace

DicomGrid plan_dicom_grid(const std::vector<DicomSliceGeometry>& slices, const std::vector<std::string>& names,
                          const std::string& source) {
  if (slices.empty()) throw Error(source, "", "the series has no image slices");
  check_same_geometry(slices, names, source);
  DicomGrid grid;
  const DicomSliceGeometry& first = slices[0];
  const Vec3d normal = cross(first.row, first.column);
  grid.axes = {first.row, first.column, normal};

  grid.order.resize(slices.size());
  std::iota(grid.order.begin(), grid.order.end(), std::size_t{0});
  std::vector<double> depth(slices.size());
  for (std::size_t i = 0; i < slices.size(); ++i) depth[i] = dot(slices[i].position, normal);
  std::stable_sort(grid.order.begin(), grid.order.end(), [&](std::size_t a, std::size_t b) { return depth[a] < depth[b]; });
  for (std::size_t k = 0; k < slices.size(); ++k) grid.depth.push_back(depth[grid.order[k]]);

  grid.spacing = {first.spacing_x, first.spacing_y, 1.0};
  grid.origin = slices[grid.order[0]].position;
  if (slices.size() == 1) {
    grid.slices = 1;
    grid.spacing[2] = first.spacing_x;  // one slice: no spacing to measure; as thin as a pixel
    grid.notes.push_back("one slice: its thickness along the normal is taken as the pixel spacing");
    return grid;
  }

  std::vector<double> gaps;
  for (std::size_t k = 1; k < slices.size(); ++k) {
    const double gap = grid.depth[k] - grid.depth[k - 1];
    const double scale = std::max({1.0, std::abs(grid.depth[k]), std::abs(grid.depth[k - 1])});
    if (gap <= 1e-6 * scale)
      throw Error(source, "",
                  names[grid.order[k - 1]] + " and " + names[grid.order[k]] + " lie at the same position (" +
                      mm(grid.depth[k]) + " along the slice normal): the series holds repeated slices");
    gaps.push_back(gap);
  }
  const double typical = median(gaps);
  for (std::size_t k = 0; k < gaps.size(); ++k) {
    if (std::abs(gaps[k] - typical) > kGapTolerance * typical) grid.uneven = true;
    if (gaps[k] >= kMissingGapFactor * typical)
      grid.notes.push_back("a gap of " + mm(gaps[k]) + " between " + names[grid.order[k]] + " and " +
                           names[grid.order[k + 1]] + " (at " + mm(grid.depth[k]) + " .. " + mm(grid.depth[k + 1]) +
                           " along the normal; the series' spacing is " + mm(typical) +
                           "): slices seem to be missing there, and are interpolated");
  }

  // Tilt: the stacking direction (first to last position) against the normal.
  const Vec3d stack = minus(slices[grid.order.back()].position, grid.origin);
  const double along = dot(stack, normal);
  const double across = std::sqrt(std::max(0.0, dot(stack, stack) - along * along));
  grid.tilt_degrees = std::atan2(across, along) * 180.0 / M_PI;
  // Tilted when the last slice is shifted in its plane by more than a tenth of a pixel.
  grid.tilted = across > 0.1 * std::min(first.spacing_x, first.spacing_y);

  grid.spacing[2] = typical;
  grid.resample = grid.tilted || grid.uneven;
  if (!grid.resample) {
    grid.slices = slices.size();
    return grid;
  }
  const double extent = grid.depth.back() - grid.depth.front();
  grid.slices = static_cast<std::size_t>(std::floor(extent / typical + 1e-6)) + 1;
  // Centre the grid in its plane on the slices' in-plane shifts, so a tilted series keeps its middle.
  double shift_x_lo = 0, shift_x_hi = 0, shift_y_lo = 0, shift_y_hi = 0;
  for (std::size_t k = 0; k < slices.size(); ++k) {
    const Vec3d d = minus(slices[grid.order[k]].position, slices[grid.order[0]].position);
    shift_x_lo = std::min(shift_x_lo, dot(d, first.row)), shift_x_hi = std::max(shift_x_hi, dot(d, first.row));
    shift_y_lo = std::min(shift_y_lo, dot(d, first.column)), shift_y_hi = std::max(shift_y_hi, dot(d, first.column));
  }
  grid.origin = plus_scaled(plus_scaled(grid.origin, first.row, 0.5 * (shift_x_lo + shift_x_hi)), first.column,
                            0.5 * (shift_y_lo + shift_y_hi));
  std::string why;
  if (grid.tilted) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the rows are tilted %.2f degrees against the stacking direction (gantry tilt); each slice is "
                  "shifted in its plane onto a grid whose z axis is the slice normal",
                  grid.tilt_degrees);
    why = text;
  }
  if (grid.uneven) {
    if (!why.empty()) why += "; ";
    why += "the slice gaps are not equal (" + mm(*std::min_element(gaps.begin(), gaps.end())) + " to " +
           mm(*std::max_element(gaps.begin(), gaps.end())) + ")";
  }
  grid.notes.push_back("resampled onto a regular grid: " + why + "; " + std::to_string(grid.slices) + " slices " +
                       mm(typical) + " apart along the normal (the median gap), interpolated linearly");
  return grid;
}

void resample_onto_grid(const DicomGrid& grid, const std::vector<DicomSliceGeometry>& sorted, std::size_t nx,
                        std::size_t ny, const std::function<void(std::size_t, std::vector<double>&)>& slice,
                        const std::function<void(std::size_t, const std::vector<double>&)>& plane, double background) {
  std::vector<double> out(nx * ny);
  // A grid voxel (i, j) of depth t is at origin + i dx row + j dy column + (t - t0) normal; in
  // sorted slice s (same row and column) it is at pixel (i + shift_x[s], j + shift_y[s]).
  std::vector<double> shift_x(sorted.size()), shift_y(sorted.size());
  for (std::size_t s = 0; s < sorted.size(); ++s) {
    const Vec3d d = minus(grid.origin, sorted[s].position);
    shift_x[s] = dot(d, grid.axes[0]) / grid.spacing[0];
    shift_y[s] = dot(d, grid.axes[1]) / grid.spacing[1];
  }
  // Two slots of slices, each remembering which sorted slice it holds.
  std::vector<double> slot_values[2];
  std::size_t slot_slice[2] = {sorted.size(), sorted.size()};  // sorted.size(): empty
  int last_used = 1;
  const auto fetch = [&](std::size_t s) -> const std::vector<double>& {
    for (int i = 0; i < 2; ++i)
      if (slot_slice[i] == s) return slot_values[last_used = i];
    const int victim = 1 - last_used;  // keep the slot the other neighbour is in
    slice(s, slot_values[victim]);
    slot_slice[victim] = s;
    return slot_values[last_used = victim];
  };
  const auto sample = [&](const std::vector<double>& p, double x, double y, double& value) {
    if (x < -1e-9 || y < -1e-9 || x > double(nx - 1) + 1e-9 || y > double(ny - 1) + 1e-9) return false;
    const std::size_t x0 = std::min(static_cast<std::size_t>(std::max(0.0, x)), nx > 1 ? nx - 2 : 0);
    const std::size_t y0 = std::min(static_cast<std::size_t>(std::max(0.0, y)), ny > 1 ? ny - 2 : 0);
    const std::size_t x1 = std::min(x0 + 1, nx - 1), y1 = std::min(y0 + 1, ny - 1);
    const double fx = std::clamp(x - double(x0), 0.0, 1.0), fy = std::clamp(y - double(y0), 0.0, 1.0);
    const double top = p[x0 + nx * y0] * (1 - fx) + p[x1 + nx * y0] * fx;
    const double bottom = p[x0 + nx * y1] * (1 - fx) + p[x1 + nx * y1] * fx;
    value = top * (1 - fy) + bottom * fy;
    return true;
  };
  std::size_t below = 0;
  for (std::size_t k = 0; k < grid.slices; ++k) {
    const double t = grid.depth.front() + double(k) * grid.spacing[2];
    while (below + 2 < sorted.size() && grid.depth[below + 1] <= t) ++below;
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    const double span = grid.depth[above] - grid.depth[below];
    const double w = span > 0 ? std::clamp((t - grid.depth[below]) / span, 0.0, 1.0) : 0.0;
    const std::vector<double>& lower = fetch(below);
    const std::vector<double>& upper = fetch(above);
    std::fill(out.begin(), out.end(), background);
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        double a = 0, b = 0;
        const bool has_a = sample(lower, double(i) + shift_x[below], double(j) + shift_y[below], a);
        const bool has_b = sample(upper, double(i) + shift_x[above], double(j) + shift_y[above], b);
        if (has_a && has_b) out[i + nx * j] = a * (1 - w) + b * w;
      }
    plane(k, out);
  }
}

}  // namespace tfwb
