#pragma once
// Painting directly into the 2D TF domain (seed 17.3: "the ability to paint directly into the
// transfer function domain"): a raster over (s, g) whose cells hold the TF channels, edited with
// a round brush. It joins the widgets as one more contributor when the table is rasterized.
#include <array>
#include <cstddef>
#include <vector>

#include "widgets/widget.h"

namespace tfwb {

struct PaintCell {
  std::array<float, 3> color{0.f, 0.f, 0.f};
  float alpha = 0.f;  // opacity for l0
  std::array<float, 3> indirect{0.f, 0.f, 0.f};
  float shading = 1.f;
  bool operator==(const PaintCell&) const = default;
};

// Cell (i, j) sits at (s, g) = (i / (width - 1), j / (height - 1)), value index fastest, like
// TfTable2D. Empty (0 x 0) until the first stroke, which allocates it at the document's 2D table
// resolution; a table of another resolution samples it bilinearly.
struct PaintLayer {
  std::size_t width = 0;
  std::size_t height = 0;
  std::vector<PaintCell> cells;

  bool empty() const { return cells.empty(); }
  PaintCell& at(std::size_t i, std::size_t j) { return cells[i + width * j]; }
  const PaintCell& at(std::size_t i, std::size_t j) const { return cells[i + width * j]; }
  bool operator==(const PaintLayer&) const = default;
};

// A round brush in normalized (s, g) units. Its weight is 1 within (1 - softness) * radius of
// the stroke and falls linearly to 0 at `radius`. Painting moves every channel of a cell towards
// the brush by that weight; erasing scales alpha and indirect by (1 - weight).
struct Brush {
  double radius = 0.03;
  double softness = 0.5;  // in [0, 1]
  bool erase = false;
  Rgb color{1.0, 1.0, 1.0};
  double opacity = 0.5;
  Rgb indirect{0.25, 0.25, 0.25};
  double shading = 1.0;
  bool operator==(const Brush&) const = default;
};

// A rectangle of cells [x0, x0 + width) x [y0, y0 + height) of a paint layer.
struct PaintRegion {
  std::size_t x0 = 0, y0 = 0, width = 0, height = 0;
  std::vector<PaintCell> cells;  // width * height, x fastest
  bool operator==(const PaintRegion&) const = default;
};

// A stroke along the polyline `points` (x = s, y = g; one point: a dab): each cell's weight is
// the brush weight at its distance to the polyline, so overlapping parts of one stroke do not
// build up. Returns the rectangle of cells the stroke can touch (empty when none).
PaintRegion stroke_bounds(const PaintLayer& layer, const Brush& brush, const std::vector<Vec2>& points);
void paint_stroke(PaintLayer& layer, const Brush& brush, const std::vector<Vec2>& points);

PaintRegion copy_region(const PaintLayer& layer, const PaintRegion& bounds);  // fills bounds' cells
void write_region(PaintLayer& layer, const PaintRegion& region);             // throws if it does not fit

// Bilinear sample at (s, g), clamped to [0, 1]^2. The layer must not be empty.
PaintCell sample(const PaintLayer& layer, double s, double g);

// Brush parameters brought into range (radius >= kMinWidgetExtent, the rest in [0, 1]);
// throws std::invalid_argument when one is not finite.
Brush sanitized(const Brush& brush);

}  // namespace tfwb
