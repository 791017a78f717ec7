#include "widgets/paint_layer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tfwb {
namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

double cell_s(const PaintLayer& l, std::size_t i) { return l.width > 1 ? double(i) / double(l.width - 1) : 0.0; }
double cell_g(const PaintLayer& l, std::size_t j) { return l.height > 1 ? double(j) / double(l.height - 1) : 0.0; }

// Distance from p to the segment [a, b].
double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

double brush_weight(const Brush& brush, double distance) {
  if (distance >= brush.radius) return 0.0;
  const double inner = (1.0 - brush.softness) * brush.radius;
  if (distance <= inner) return 1.0;
  return (brush.radius - distance) / (brush.radius - inner);
}

float mixf(float a, double b, double w) { return static_cast<float>(a + w * (b - a)); }

}  // namespace

PaintRegion stroke_bounds(const PaintLayer& layer, const Brush& brush, const std::vector<Vec2>& points) {
  PaintRegion r;
  if (layer.empty() || points.empty()) return r;
  double s_lo = 1.0, s_hi = 0.0, g_lo = 1.0, g_hi = 0.0;
  for (const Vec2& p : points) {
    s_lo = std::min(s_lo, p.x - brush.radius), s_hi = std::max(s_hi, p.x + brush.radius);
    g_lo = std::min(g_lo, p.y - brush.radius), g_hi = std::max(g_hi, p.y + brush.radius);
  }
  s_lo = clamp01(s_lo), s_hi = clamp01(s_hi), g_lo = clamp01(g_lo), g_hi = clamp01(g_hi);
  if (s_lo > s_hi || g_lo > g_hi) return r;
  const double ws = double(layer.width - 1), hg = double(layer.height - 1);
  const auto x0 = static_cast<std::size_t>(std::floor(s_lo * ws));
  const auto x1 = std::min(layer.width - 1, static_cast<std::size_t>(std::ceil(s_hi * ws)));
  const auto y0 = static_cast<std::size_t>(std::floor(g_lo * hg));
  const auto y1 = std::min(layer.height - 1, static_cast<std::size_t>(std::ceil(g_hi * hg)));
  r.x0 = x0, r.y0 = y0, r.width = x1 - x0 + 1, r.height = y1 - y0 + 1;
  return r;
}

void paint_stroke(PaintLayer& layer, const Brush& brush, const std::vector<Vec2>& points) {
  const PaintRegion r = stroke_bounds(layer, brush, points);
  for (std::size_t j = r.y0; j < r.y0 + r.height; ++j)
    for (std::size_t i = r.x0; i < r.x0 + r.width; ++i) {
      const Vec2 c{cell_s(layer, i), cell_g(layer, j)};
      double d = std::hypot(c.x - points[0].x, c.y - points[0].y);
      for (std::size_t k = 1; k < points.size(); ++k) d = std::min(d, segment_distance(c, points[k - 1], points[k]));
      const double w = brush_weight(brush, d);
      if (w <= 0.0) continue;
      PaintCell& cell = layer.at(i, j);
      if (brush.erase) {
        cell.alpha = static_cast<float>(cell.alpha * (1.0 - w));
        for (float& x : cell.indirect) x = static_cast<float>(x * (1.0 - w));
        continue;
      }
      for (int ch = 0; ch < 3; ++ch) {
        cell.color[ch] = mixf(cell.color[ch], brush.color[ch], w);
        cell.indirect[ch] = mixf(cell.indirect[ch], brush.indirect[ch], w);
      }
      cell.alpha = mixf(cell.alpha, brush.opacity, w);
      cell.shading = mixf(cell.shading, brush.shading, w);
    }
}

PaintRegion copy_region(const PaintLayer& layer, const PaintRegion& bounds) {
  PaintRegion r{bounds.x0, bounds.y0, bounds.width, bounds.height, {}};
  r.cells.reserve(r.width * r.height);
  for (std::size_t j = r.y0; j < r.y0 + r.height; ++j)
    for (std::size_t i = r.x0; i < r.x0 + r.width; ++i) r.cells.push_back(layer.at(i, j));
  return r;
}

void write_region(PaintLayer& layer, const PaintRegion& r) {
  if (r.x0 + r.width > layer.width || r.y0 + r.height > layer.height || r.cells.size() != r.width * r.height)
    throw std::invalid_argument("paint region does not fit the paint layer");
  std::size_t k = 0;
  for (std::size_t j = r.y0; j < r.y0 + r.height; ++j)
    for (std::size_t i = r.x0; i < r.x0 + r.width; ++i) layer.at(i, j) = r.cells[k++];
}

PaintCell sample(const PaintLayer& layer, double s, double g) {
  auto cell = [](double x, std::size_t n) {
    const double t = clamp01(std::isnan(x) ? 0.0 : x) * double(n - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(t), n > 1 ? n - 2 : 0);
    return std::pair{i, n > 1 ? static_cast<float>(t - double(i)) : 0.f};
  };
  const auto [i, ti] = cell(s, layer.width);
  const auto [j, tj] = cell(g, layer.height);
  const std::size_t i1 = std::min(i + 1, layer.width - 1), j1 = std::min(j + 1, layer.height - 1);
  const PaintCell &a = layer.at(i, j), &b = layer.at(i1, j), &c = layer.at(i, j1), &d = layer.at(i1, j1);
  // Plain copies for the lambda: clang before 16 cannot capture structured bindings.
  const float wi = ti, wj = tj;
  auto bl = [wi, wj](float pa, float pb, float pc, float pd) {
    return (pa + wi * (pb - pa)) + wj * ((pc + wi * (pd - pc)) - (pa + wi * (pb - pa)));
  };
  PaintCell r;
  for (int ch = 0; ch < 3; ++ch) {
    r.color[ch] = bl(a.color[ch], b.color[ch], c.color[ch], d.color[ch]);
    r.indirect[ch] = bl(a.indirect[ch], b.indirect[ch], c.indirect[ch], d.indirect[ch]);
  }
  r.alpha = bl(a.alpha, b.alpha, c.alpha, d.alpha);
  r.shading = bl(a.shading, b.shading, c.shading, d.shading);
  return r;
}

Brush sanitized(const Brush& brush) {
  const double values[] = {brush.radius, brush.softness, brush.opacity, brush.shading, brush.color[0], brush.color[1],
                           brush.color[2], brush.indirect[0], brush.indirect[1], brush.indirect[2]};
  for (double v : values)
    if (!std::isfinite(v)) throw std::invalid_argument("paint brush has a non-finite parameter");
  Brush b = brush;
  b.radius = std::clamp(b.radius, kMinWidgetExtent, 1.0);
  b.softness = clamp01(b.softness), b.opacity = clamp01(b.opacity), b.shading = clamp01(b.shading);
  for (int c = 0; c < 3; ++c) b.color[c] = clamp01(b.color[c]), b.indirect[c] = clamp01(b.indirect[c]);
  return b;
}

}  // namespace tfwb
