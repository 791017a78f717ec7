// Nice tick values and non-overlapping labels for the editors' axes (widgets/axis_ticks.h).
#include "widgets/axis_ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tfwb {
namespace {

double label_hi_of(const AxisLayout& layout) { return layout.label_hi_px < layout.label_lo_px ? layout.length_px : layout.label_hi_px; }

// Centres each label on its tick, moved inside the label interval, and says whether neighbours
// keep the gap.
bool place_labels(std::vector<AxisTick>& ticks, const AxisLayout& layout, const LabelExtent& extent) {
  const double lo = layout.label_lo_px, hi = label_hi_of(layout);
  for (AxisTick& t : ticks) {
    const double width = extent(t.label);
    t.label_lo = std::clamp(t.position - 0.5 * width, lo, std::max(lo, hi - width));
    t.label_hi = t.label_lo + width;
  }
  for (std::size_t i = 1; i < ticks.size(); ++i)
    if (ticks[i].label_lo < ticks[i - 1].label_hi + layout.gap_px) return false;
  return true;
}

// Whether a tick's position is inside the label interval (up to rounding: a tick at the axis's
// end stays).
bool inside_labels(double position, const AxisLayout& layout) {
  const double slack = 1e-6 * std::max(1.0, layout.length_px);
  return position >= layout.label_lo_px - slack && position <= label_hi_of(layout) + slack;
}

std::vector<AxisTick> ticks_of_step(double lo, double hi, double step, const AxisLayout& layout) {
  std::vector<AxisTick> ticks;
  const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
  if (!(last - first < 10000.0)) return ticks;
  for (double k = first; k <= last; k += 1.0) {
    double value = k * step;
    if (std::abs(value) < 1e-9 * step) value = 0.0;
    const double position = (value - lo) / (hi - lo) * layout.length_px;
    if (inside_labels(position, layout)) ticks.push_back({value, position, tick_label(value, step), 0.0, 0.0});
  }
  return ticks;
}

}  // namespace

double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double power = std::pow(10.0, exponent);
  const double f = x / power;
  double nice;
  if (round) nice = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  else nice = f <= 1.0 ? 1.0 : f <= 2.0 ? 2.0 : f <= 5.0 ? 5.0 : 10.0;
  return nice * power;
}

double next_nice_step(double step) {
  const double power = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double f = std::round(step / power);
  return (f < 2.0 ? 2.0 : f < 5.0 ? 5.0 : 10.0) * power;
}

double previous_nice_step(double step) {
  const double power = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double f = std::round(step / power);
  return f > 2.0 ? 2.0 * power : f > 1.0 ? power : 0.5 * power;
}

std::string tick_label(double value, double step) {
  char text[64];
  const double magnitude = std::abs(value);
  if (magnitude != 0.0 && (magnitude >= 1e6 || magnitude < 1e-3)) {
    const int digits = std::max(0, static_cast<int>(std::floor(std::log10(magnitude)) - std::floor(std::log10(step) + 1e-9)));
    std::snprintf(text, sizeof text, "%.*e", std::min(digits, 15), value);
  } else {
    const int digits = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    std::snprintf(text, sizeof text, "%.*f", std::min(digits, 15), value);
  }
  return text;
}

std::vector<AxisTick> linear_ticks(double lo, double hi, const AxisLayout& layout, const LabelExtent& extent) {
  if (!(lo < hi) || !std::isfinite(hi - lo) || !(layout.length_px > 0.0)) return {};
  // Heckbert's step for the wanted count, on the range itself (the axis cannot be widened to
  // loose labels), made finer while it gives fewer than two ticks.
  const double wanted = std::max(2.0, std::floor(layout.length_px / std::max(layout.target_spacing_px, 1.0)) + 1.0);
  double step = nice_number((hi - lo) / (wanted - 1.0), true);
  for (int i = 0; i < 8 && ticks_of_step(lo, hi, step, layout).size() < 2; ++i) step = previous_nice_step(step);
  std::vector<AxisTick> before;
  for (int attempt = 0; attempt < 64; ++attempt, step = next_nice_step(step)) {
    std::vector<AxisTick> ticks = ticks_of_step(lo, hi, step, layout);
    if (ticks.size() > 10000) continue;
    if (ticks.empty() && !before.empty()) ticks = {before[before.size() / 2]};  // the coarser step has none inside
    if (place_labels(ticks, layout, extent) || ticks.size() <= 1) return ticks;
    before = std::move(ticks);
  }
  return {};
}

std::vector<AxisTick> count_decade_ticks(double max_count, const AxisLayout& layout, const LabelExtent& extent) {
  if (!(max_count >= 1.0) || !std::isfinite(max_count) || !(layout.length_px > 0.0)) return {};
  const int decades = static_cast<int>(std::floor(std::log10(max_count) + 1e-12));
  for (int stride = 1;; ++stride) {
    std::vector<AxisTick> ticks;
    for (int k = 0; k <= decades; k += stride) {
      const double count = std::pow(10.0, k);
      const double position = std::log1p(count) / std::log1p(max_count) * layout.length_px;
      if (!inside_labels(position, layout)) continue;
      char text[32];
      if (k < 4) std::snprintf(text, sizeof text, "%.0f", count);
      else std::snprintf(text, sizeof text, "1e%d", k);
      ticks.push_back({count, position, text, 0.0, 0.0});
    }
    if (place_labels(ticks, layout, extent) || ticks.size() <= 1) return ticks;
  }
}

}  // namespace tfwb
