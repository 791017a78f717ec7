#include "widgets/shapes/triangle_2d.h"

#include <cmath>

#include "widgets/shapes/shape_helpers.h"

namespace tfwb {

using T = ShapeTraits<Triangle2D>;

DomainRect T::support(const Triangle2D& x) {
  return {x.apex_s - 0.5 * x.top_width, x.apex_s + 0.5 * x.top_width, x.g_lo, x.g_hi};
}

std::string T::problem(const Triangle2D& x) {
  std::string p = shape_helpers::ordered_problem("g_lo", x.g_lo, "g_hi", x.g_hi);
  if (p.empty() && x.g_hi < kMinWidgetExtent) p = "'g_hi' must be positive";
  return p;
}

void T::finish_sanitize(Triangle2D& x) {
  shape_helpers::order(x.g_lo, x.g_hi);
  x.g_hi = std::max(x.g_hi, kMinWidgetExtent);
}

std::vector<Handle> T::handles(const Triangle2D& x, double) {
  const double hw = 0.5 * x.top_width;
  return {{HandleKind::TopLeft, {x.apex_s - hw, x.g_hi}},
          {HandleKind::TopRight, {x.apex_s + hw, x.g_hi}},
          {HandleKind::Cutoff, {x.apex_s, x.g_lo}},
          {HandleKind::Apex, {x.apex_s, 0.0}}};
}

bool T::drag(Triangle2D& x, HandleKind kind, Vec2 d, Vec2 p, double&) {
  using shape_helpers::clamp01;
  switch (kind) {
    case HandleKind::Body: x.apex_s = clamp01(x.apex_s + d.x); return true;
    case HandleKind::Apex: x.apex_s = clamp01(p.x); return true;
    case HandleKind::TopLeft:
    case HandleKind::TopRight:
      x.top_width = std::clamp(2.0 * std::abs(p.x - x.apex_s), kMinWidgetExtent, 2.0);
      x.g_hi = std::clamp(p.y, std::max(x.g_lo, kMinWidgetExtent), 1.0);
      return true;
    case HandleKind::Cutoff: x.g_lo = std::clamp(p.y, 0.0, x.g_hi); return true;
    default: return false;
  }
}

bool T::contains(const Triangle2D& x, Vec2 p) {
  if (p.y < x.g_lo || p.y > x.g_hi) return false;
  return std::abs(p.x - x.apex_s) <= 0.5 * x.top_width * p.y / x.g_hi;
}

std::vector<ShapeOutline> T::outline(const Triangle2D& x, int) {
  const double half_top = 0.5 * x.top_width, half_lo = half_top * x.g_lo / x.g_hi;
  ShapeOutline region{{{x.apex_s - half_lo, x.g_lo}, {x.apex_s - half_top, x.g_hi}, {x.apex_s + half_top, x.g_hi},
                       {x.apex_s + half_lo, x.g_lo}},
                      true, false};
  ShapeOutline apex{{{x.apex_s - half_lo, x.g_lo}, {x.apex_s, 0.0}, {x.apex_s + half_lo, x.g_lo}}, false, true};
  return {region, apex};
}

Triangle2D T::from_drag(Vec2 a, Vec2 b) {
  const double g_hi = std::clamp(b.y, 0.05, 1.0);
  const Triangle2D d{};
  return {.apex_s = a.x, .top_width = std::max(2.0 * std::abs(b.x - a.x), 2.0 * kMinWidgetExtent),
          .g_lo = std::min(d.g_lo, 0.5 * g_hi), .g_hi = g_hi, .softness = d.softness};
}

}  // namespace tfwb
