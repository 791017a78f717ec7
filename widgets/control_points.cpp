#include "widgets/control_points.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tfwb {

const char* channel_name(Channel channel) {
  switch (channel) {
    case Channel::Color: return "color";
    case Channel::Opacity: return "opacity";
    case Channel::Indirect: return "indirect";
    case Channel::Shading: return "shading";
  }
  return "?";
}

bool is_scalar(Channel channel) { return channel == Channel::Opacity || channel == Channel::Shading; }

std::vector<ControlPoint>& TfChannels1D::points(Channel c) {
  switch (c) {
    case Channel::Color: return color;
    case Channel::Opacity: return opacity;
    case Channel::Indirect: return indirect;
    case Channel::Shading: break;
  }
  return shading;
}

const std::vector<ControlPoint>& TfChannels1D::points(Channel c) const {
  return const_cast<TfChannels1D*>(this)->points(c);
}

Rgb channel_default(Channel channel) {
  switch (channel) {
    case Channel::Color: return {1.0, 1.0, 1.0};
    case Channel::Opacity: return {0.0, 0.0, 0.0};
    case Channel::Indirect: return {0.0, 0.0, 0.0};
    case Channel::Shading: break;
  }
  return {1.0, 1.0, 1.0};
}

namespace {
Rgb lerp(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

// Value at s given that points[k - 1].s <= s < points[k].s (k in 1..n-1), or the ends.
Rgb value_in_segment(const std::vector<ControlPoint>& p, std::size_t k, double s) {
  if (k == 0) return p.front().value;
  if (k >= p.size()) return p.back().value;
  const ControlPoint& a = p[k - 1];
  const ControlPoint& b = p[k];
  const double span = b.s - a.s;
  return span > 0.0 ? lerp(a.value, b.value, (s - a.s) / span) : b.value;
}
}  // namespace

Rgb evaluate(const std::vector<ControlPoint>& points, Channel channel, double s) {
  if (points.empty()) return channel_default(channel);
  const double x = std::isnan(s) ? 0.0 : std::clamp(s, 0.0, 1.0);
  // First point strictly beyond x: at a step (equal positions) the later point wins.
  const auto it = std::upper_bound(points.begin(), points.end(), x,
                                   [](double v, const ControlPoint& p) { return v < p.s; });
  return value_in_segment(points, static_cast<std::size_t>(it - points.begin()), x);
}

void evaluate_grid(const std::vector<ControlPoint>& points, Channel channel, std::vector<Rgb>& out, std::size_t n) {
  out.resize(n);
  if (points.empty()) {
    std::fill(out.begin(), out.end(), channel_default(channel));
    return;
  }
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = n > 1 ? static_cast<double>(i) / static_cast<double>(n - 1) : 0.0;
    while (k < points.size() && points[k].s <= s) ++k;
    out[i] = value_in_segment(points, k, s);
  }
}

std::vector<ControlPoint> first_points(Channel channel, const ControlPoint& point) {
  if (!is_scalar(channel) && channel != Channel::Indirect) return {point};
  const Rgb end = channel_default(channel);
  std::vector<ControlPoint> out;
  if (point.s > 0.0) out.push_back({0.0, end});
  out.push_back(point);
  if (point.s < 1.0) out.push_back({1.0, end});
  return out;
}

std::size_t sorted_insert_index(const std::vector<ControlPoint>& points, double s) {
  const auto it = std::upper_bound(points.begin(), points.end(), s,
                                   [](double v, const ControlPoint& p) { return v < p.s; });
  return static_cast<std::size_t>(it - points.begin());
}

ControlPoint sanitized(const ControlPoint& point, Channel channel) {
  if (!std::isfinite(point.s) || !std::isfinite(point.value[0]) || !std::isfinite(point.value[1]) ||
      !std::isfinite(point.value[2]))
    throw std::invalid_argument(std::string(channel_name(channel)) + " control point has a non-finite number");
  ControlPoint p;
  p.s = std::clamp(point.s, 0.0, 1.0);
  for (int c = 0; c < 3; ++c) p.value[c] = std::clamp(point.value[c], 0.0, 1.0);
  if (is_scalar(channel)) p.value = {p.value[0], p.value[0], p.value[0]};
  return p;
}

std::string channel_problem(const std::vector<ControlPoint>& points, Channel channel) {
  const std::string name = channel_name(channel);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ControlPoint& p = points[i];
    const std::string where = name + " control point " + std::to_string(i);
    if (!std::isfinite(p.s) || !std::isfinite(p.value[0]) || !std::isfinite(p.value[1]) || !std::isfinite(p.value[2]))
      return where + " has a non-finite number";
    if (p.s < 0.0 || p.s > 1.0) return where + ": position s = " + std::to_string(p.s) + " is outside [0, 1]";
    for (double v : p.value)
      if (v < 0.0 || v > 1.0) return where + ": value " + std::to_string(v) + " is outside [0, 1]";
    if (is_scalar(channel) && (p.value[1] != p.value[0] || p.value[2] != p.value[0]))
      return where + ": a " + name + " point keeps its number in all three values";
    if (i > 0 && p.s < points[i - 1].s) return where + " is not sorted by position (s decreases)";
  }
  return {};
}

}  // namespace tfwb
