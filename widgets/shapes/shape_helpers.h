#pragma once
// Pieces several shapes share: clamping, interval moves, the rectangle handles of Box2D and
// Ramp2D, the rotated-ellipse handles of Gaussian2D and Ellipse2D, rectangle and ellipse
// outlines, and the ordering check of validation. Internal to widgets/shapes/.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "widgets/shapes/shape_types.h"

namespace tfwb::shape_helpers {

inline double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

inline void order(double& lo, double& hi) {
  if (lo > hi) std::swap(lo, hi);
}

// Moves [lo, hi] by d, as far as the domain [0, 1] lets it go without changing its width.
inline void shift_interval(double& lo, double& hi, double d) {
  const double dd = std::clamp(d, -std::min(lo, hi), 1.0 - std::max(lo, hi));
  lo += dd, hi += dd;
}

// "" or the problem that lo exceeds hi (validation, after the ranges).
inline std::string ordered_problem(const char* lo_name, double lo, const char* hi_name, double hi) {
  if (lo > hi) return std::string("'") + lo_name + "' must not exceed '" + hi_name + "'";
  return {};
}

// ---- rectangles (s_lo, s_hi, g_lo, g_hi) ----------------------------------------------------
template <class Rect>
Vec2 rect_centre(const Rect& r) {
  return {0.5 * (r.s_lo + r.s_hi), 0.5 * (r.g_lo + r.g_hi)};
}

template <class Rect>
std::vector<Handle> rect_handles(const Rect& r) {
  const double ms = 0.5 * (r.s_lo + r.s_hi), mg = 0.5 * (r.g_lo + r.g_hi);
  return {{HandleKind::CornerLoLo, {r.s_lo, r.g_lo}}, {HandleKind::CornerHiLo, {r.s_hi, r.g_lo}},
          {HandleKind::CornerLoHi, {r.s_lo, r.g_hi}}, {HandleKind::CornerHiHi, {r.s_hi, r.g_hi}},
          {HandleKind::EdgeSLo, {r.s_lo, mg}},        {HandleKind::EdgeSHi, {r.s_hi, mg}},
          {HandleKind::EdgeGLo, {ms, r.g_lo}},        {HandleKind::EdgeGHi, {ms, r.g_hi}}};
}

// Body drags move the rectangle, corner and edge handles move its sides; false for other handles.
template <class Rect>
bool drag_rect(Rect& r, HandleKind k, Vec2 d, Vec2 p) {
  constexpr double kMin = kMinWidgetExtent;
  auto set_s_lo = [&] { r.s_lo = std::clamp(p.x, 0.0, r.s_hi - kMin); };
  auto set_s_hi = [&] { r.s_hi = std::clamp(p.x, r.s_lo + kMin, 1.0); };
  auto set_g_lo = [&] { r.g_lo = std::clamp(p.y, 0.0, r.g_hi - kMin); };
  auto set_g_hi = [&] { r.g_hi = std::clamp(p.y, r.g_lo + kMin, 1.0); };
  switch (k) {
    case HandleKind::Body: shift_interval(r.s_lo, r.s_hi, d.x), shift_interval(r.g_lo, r.g_hi, d.y); return true;
    case HandleKind::CornerLoLo: set_s_lo(), set_g_lo(); return true;
    case HandleKind::CornerHiLo: set_s_hi(), set_g_lo(); return true;
    case HandleKind::CornerLoHi: set_s_lo(), set_g_hi(); return true;
    case HandleKind::CornerHiHi: set_s_hi(), set_g_hi(); return true;
    case HandleKind::EdgeSLo: set_s_lo(); return true;
    case HandleKind::EdgeSHi: set_s_hi(); return true;
    case HandleKind::EdgeGLo: set_g_lo(); return true;
    case HandleKind::EdgeGHi: set_g_hi(); return true;
    default: return false;
  }
}

template <class Rect>
bool rect_contains(const Rect& r, Vec2 p) {
  return p.x >= r.s_lo && p.x <= r.s_hi && p.y >= r.g_lo && p.y <= r.g_hi;
}

inline ShapeOutline rectangle(double s_lo, double s_hi, double g_lo, double g_hi) {
  return {{{s_lo, g_lo}, {s_hi, g_lo}, {s_hi, g_hi}, {s_lo, g_hi}}, true, false};
}

// A create drag from a to b: the rectangle they span, at least 2 kMinWidgetExtent wide and high.
template <class Rect>
void rect_from_drag(Rect& r, Vec2 a, Vec2 b) {
  const double lo = 2.0 * kMinWidgetExtent;
  r.s_lo = std::min(a.x, b.x), r.s_hi = std::max(std::max(a.x, b.x), r.s_lo + lo);
  r.g_lo = std::min(a.y, b.y), r.g_hi = std::max(std::max(a.y, b.y), r.g_lo + lo);
}

// ---- rotated ellipses (center_s, center_g, radius_s, radius_g, rotation_rad) ----------------
template <class E>
std::vector<Handle> ellipse_handles(const E& x) {
  const double c = std::cos(x.rotation_rad), sn = std::sin(x.rotation_rad);
  const double k = std::sqrt(0.5);
  return {{HandleKind::RadiusS, {x.center_s + x.radius_s * c, x.center_g + x.radius_s * sn}},
          {HandleKind::RadiusG, {x.center_s - x.radius_g * sn, x.center_g + x.radius_g * c}},
          {HandleKind::Rotation,
           {x.center_s + k * (x.radius_s * c - x.radius_g * sn), x.center_g + k * (x.radius_s * sn + x.radius_g * c)}},
          {HandleKind::Center, {x.center_s, x.center_g}}};
}

// Body and centre move it, the radius handles set a semi-axis to the pointer's distance along
// it, the rotation handle turns it; false for other handles.
template <class E>
bool drag_ellipse(E& x, HandleKind kind, Vec2 d, Vec2 p) {
  const double c = std::cos(x.rotation_rad), sn = std::sin(x.rotation_rad);
  const double rs = p.x - x.center_s, rg = p.y - x.center_g;  // pointer relative to the centre
  switch (kind) {
    case HandleKind::Body:
    case HandleKind::Center: x.center_s = clamp01(x.center_s + d.x), x.center_g = clamp01(x.center_g + d.y); return true;
    case HandleKind::RadiusS: x.radius_s = std::clamp(std::abs(rs * c + rg * sn), kMinWidgetExtent, 2.0); return true;
    case HandleKind::RadiusG: x.radius_g = std::clamp(std::abs(-rs * sn + rg * c), kMinWidgetExtent, 2.0); return true;
    case HandleKind::Rotation:
      if (rs != 0.0 || rg != 0.0) x.rotation_rad = std::atan2(rg, rs) - std::atan2(x.radius_g, x.radius_s);
      return true;
    default: return false;
  }
}

// The ellipse with the shape's semi-axes scaled by `scale`, as a closed polygon.
template <class E>
ShapeOutline ellipse_outline(const E& x, int segments, double scale = 1.0) {
  ShapeOutline o;
  o.closed = true;
  const double c = std::cos(x.rotation_rad), sn = std::sin(x.rotation_rad);
  for (int i = 0; i < segments; ++i) {
    const double t = 2.0 * std::numbers::pi * i / segments;
    const double u = scale * x.radius_s * std::cos(t), v = scale * x.radius_g * std::sin(t);
    o.points.push_back({x.center_s + c * u - sn * v, x.center_g + sn * u + c * v});
  }
  return o;
}

// The bounding box of the ellipse with semi-axes scaled by `scale`.
template <class E>
DomainRect ellipse_bounds(const E& x, double scale) {
  const double c = std::cos(x.rotation_rad), sn = std::sin(x.rotation_rad);
  const double hs = scale * std::hypot(x.radius_s * c, x.radius_g * sn);
  const double hg = scale * std::hypot(x.radius_s * sn, x.radius_g * c);
  return {x.center_s - hs, x.center_s + hs, x.center_g - hg, x.center_g + hg};
}

}  // namespace tfwb::shape_helpers
