#pragma once
// The outlines the editors draw for each widget kind, as polylines in domain coordinates:
//   2D Gaussian: its 1/e ellipse; triangle: the region between the cut-off and g_hi, and the
//   lines down to its apex; ramp and box: their rectangle (the ramp with an arrow pointing up its
//   slope); 1D widgets: the curve opacity * f(s) in the (s, opacity) editor.
#include <vector>

#include "widgets/widget.h"

namespace tfwb::app::gui {

struct Outline {
  std::vector<Vec2> points;
  bool closed = false;
  bool faint = false;  // construction lines (the triangle's apex lines, the ramp's arrow)
};

std::vector<Outline> widget_outline(const Widget& widget, int segments = 64);

}  // namespace tfwb::app::gui
