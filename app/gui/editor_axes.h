#pragma once
// The TF editors' axes, drawn inside their canvases: value ticks in data units (s through the
// value window), gradient ticks in data units per mm (g times g_max), the 1D histogram's count
// decades (log scale), and the axis titles. Tick values and label placement come from
// widgets/axis_ticks.h; every label drawn is recorded in Workbench::axis_labels.
#include <imgui.h>

#include "app/gui/domain_canvas.h"
#include "app/gui/workbench.h"

namespace tfwb::app::gui {

// The height of the band along the canvas's bottom edge that holds the value labels, and of the
// band along its top that holds the titles: no other label lies in them.
float axis_band_px();

// Along the bottom edge: the window's data values over the view's s range.
void draw_value_axis(Workbench& wb, ImDrawList* draw, const DomainCanvas& canvas, const char* axis_name);
// Along the left edge of the 2D canvas: |grad f| in data units per mm over the view's g range, or
// with a y volume its data values over the view's y range, titled with its file name.
void draw_gradient_axis(Workbench& wb, ImDrawList* draw, const DomainCanvas& canvas);
// Along the right edge of the 1D canvas: the decades of counts, at the log1p height the
// histogram's log bars have (classify/analysis/histogram.h, display_count).
void draw_count_axis(Workbench& wb, ImDrawList* draw, const DomainCanvas& canvas, double max_count);

}  // namespace tfwb::app::gui
