#pragma once
// The part of the TF domain an editor shows and the map between it and the editor's pixels:
// zoom and pan change only which part of [0, 1] x [0, 1] is shown, never the domain, so every
// drawing and hit test that goes through the map follows them. Toolkit independent.
#include <array>

#include "widgets/shapes/shape_types.h"

namespace tfwb {

// The least span a view keeps along an axis (a hundredfold zoom: under three of the 256
// histogram bins).
inline constexpr double kMinViewSpan = 0.01;

// The shown interval of one domain axis, inside [0, 1].
struct ViewRange {
  double lo = 0.0, hi = 1.0;
  double span() const { return hi - lo; }
  bool operator==(const ViewRange&) const = default;
};

// The interval with its span in [kMinViewSpan, 1] (about its middle) moved inside [0, 1].
ViewRange clamped(ViewRange range);
// Zoomed by `factor` (> 1 in, < 1 out) about the domain coordinate `at`, which stays where it
// was unless the limits (the whole domain, the least span) move the interval; then clamped.
ViewRange zoomed(ViewRange range, double at, double factor);
// Moved by `delta` domain units, stopping at the domain's ends (the span is kept).
ViewRange panned(ViewRange range, double delta);

// What an editor shows: s across, y (g, or opacity in the 1D editor) up.
struct DomainView {
  ViewRange s, y;
  bool operator==(const DomainView&) const = default;
};

// A rectangle of window pixels (y down).
struct PixelBox {
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// The map between the view and a pixel box: the view's s range across the box, its y range from
// the box's bottom edge up to its top.
struct CanvasMap {
  PixelBox box;
  DomainView view;

  std::array<double, 2> to_pixel(Vec2 p) const;
  Vec2 to_domain(double x, double y) const;
  // Domain units per pixel along s and y.
  Vec2 per_pixel() const;
};

}  // namespace tfwb
