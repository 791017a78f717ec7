#pragma once
// Tick values and labels for the editors' axes, independent of any toolkit: "nice" steps of
// 1, 2 or 5 times a power of ten (Heckbert, "Nice numbers for graph labels", Graphics Gems, 1990)
// over a data range, made coarser until the labels fit the axis's pixels without overlapping; and
// the decades of a log1p-scaled count axis. Positions are pixels along the axis from its start
// (left for a horizontal axis, bottom for a vertical one).
#include <functional>
#include <string>
#include <vector>

namespace tfwb {

struct AxisTick {
  double value = 0.0;     // in data units (a count for the count axis)
  double position = 0.0;  // pixels along the axis
  std::string label;
  double label_lo = 0.0, label_hi = 0.0;  // the label's extent along the axis, in pixels
};

// The axis's pixels and where labels may lie on it.
struct AxisLayout {
  double length_px = 0.0;
  double label_lo_px = 0.0;   // labels lie inside [label_lo_px, label_hi_px]; ticks outside it
  double label_hi_px = -1.0;  // are left out (< label_lo_px: the whole axis, up to length_px)
  double gap_px = 8.0;            // the least space between two labels
  double target_spacing_px = 80.0;  // the spacing Heckbert's step aims at, before fitting
};

// A label's extent along the axis in pixels (a text's width on a horizontal axis, its height on
// a vertical one).
using LabelExtent = std::function<double(const std::string&)>;

// Heckbert's nice number near x > 0: 1, 2, 5 or 10 times a power of ten, rounded to the nearest
// (round) or the next one up (not round).
double nice_number(double x, bool round);
// The nice step after `step` (1 -> 2 -> 5 -> 10 times the same power of ten).
double next_nice_step(double step);
double previous_nice_step(double step);  // 10 -> 5 -> 2 -> 1
// The value's label with the digits a step of `step` needs (fixed point; exponent form for
// magnitudes from 1e6 or below 1e-3).
std::string tick_label(double value, double step);

// Ticks at the multiples of a nice step inside [lo, hi] (the data values at the axis's start
// and end, lo < hi), each label centred on its tick and moved inside the label interval; the
// step is the smallest nice step from Heckbert's (on the range itself; finer if that gives fewer
// than two ticks) for which no two labels overlap (closer than gap_px). Empty when lo < hi does not hold or the axis has no pixels.
std::vector<AxisTick> linear_ticks(double lo, double hi, const AxisLayout& layout, const LabelExtent& extent);

// The count axis of a histogram drawn as log(1 + count) / log(1 + max_count) over the axis:
// ticks at the decades 1, 10, 100, ... up to max_count, every k-th one for the smallest k at
// which the labels do not overlap. Empty when max_count < 1.
std::vector<AxisTick> count_decade_ticks(double max_count, const AxisLayout& layout, const LabelExtent& extent);

}  // namespace tfwb
