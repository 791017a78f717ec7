#include "widgets/handles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "widgets/widget_math.h"

namespace tfwb {
namespace {

constexpr double kMin = kMinWidgetExtent;
const double kInvE = std::exp(-1.0);

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

[[noreturn]] void no_such_handle(const Widget& w, HandleKind k) {
  throw std::invalid_argument(std::string(shape_name(w.shape)) + " widget has no '" + handle_name(k) + "' handle");
}

// The point a 2D widget's body and opacity slider hang off.
Vec2 centre_2d(const WidgetShape& shape) {
  return std::visit(Overloaded{
                        [](const Gaussian2D& x) { return Vec2{x.center_s, x.center_g}; },
                        [](const Triangle2D& x) { return Vec2{x.apex_s, 0.5 * (x.g_lo + x.g_hi)}; },
                        [](const Ramp2D& x) { return Vec2{0.5 * (x.s_lo + x.s_hi), 0.5 * (x.g_lo + x.g_hi)}; },
                        [](const Box2D& x) { return Vec2{0.5 * (x.s_lo + x.s_hi), 0.5 * (x.g_lo + x.g_hi)}; },
                        [](const auto&) { return Vec2{}; },
                    },
                    shape);
}

Vec2 opacity_slider(const Widget& w) {
  const Vec2 c = centre_2d(w.shape);
  return {c.x + kOpacityHandleOffset, c.y + (w.style.opacity - 0.5) * kOpacityHandleSpan};
}

// Rectangle handles shared by Box2D and Ramp2D.
template <class Rect>
std::vector<Handle> rect_handles(const Rect& r) {
  const double ms = 0.5 * (r.s_lo + r.s_hi), mg = 0.5 * (r.g_lo + r.g_hi);
  return {{HandleKind::corner_lo_lo, {r.s_lo, r.g_lo}}, {HandleKind::corner_hi_lo, {r.s_hi, r.g_lo}},
          {HandleKind::corner_lo_hi, {r.s_lo, r.g_hi}}, {HandleKind::corner_hi_hi, {r.s_hi, r.g_hi}},
          {HandleKind::edge_s_lo, {r.s_lo, mg}},        {HandleKind::edge_s_hi, {r.s_hi, mg}},
          {HandleKind::edge_g_lo, {ms, r.g_lo}},        {HandleKind::edge_g_hi, {ms, r.g_hi}}};
}

template <class Rect>
bool set_rect_handle(Rect& r, HandleKind k, Vec2 p) {
  auto set_s_lo = [&] { r.s_lo = std::clamp(p.x, 0.0, r.s_hi - kMin); };
  auto set_s_hi = [&] { r.s_hi = std::clamp(p.x, r.s_lo + kMin, 1.0); };
  auto set_g_lo = [&] { r.g_lo = std::clamp(p.y, 0.0, r.g_hi - kMin); };
  auto set_g_hi = [&] { r.g_hi = std::clamp(p.y, r.g_lo + kMin, 1.0); };
  switch (k) {
    case HandleKind::corner_lo_lo: set_s_lo(), set_g_lo(); return true;
    case HandleKind::corner_hi_lo: set_s_hi(), set_g_lo(); return true;
    case HandleKind::corner_lo_hi: set_s_lo(), set_g_hi(); return true;
    case HandleKind::corner_hi_hi: set_s_hi(), set_g_hi(); return true;
    case HandleKind::edge_s_lo: set_s_lo(); return true;
    case HandleKind::edge_s_hi: set_s_hi(); return true;
    case HandleKind::edge_g_lo: set_g_lo(); return true;
    case HandleKind::edge_g_hi: set_g_hi(); return true;
    default: return false;
  }
}

// Moves [lo, hi] by d, as far as the domain [0, 1] lets it go without changing its width.
void shift_interval(double& lo, double& hi, double d) {
  const double dd = std::clamp(d, -std::min(lo, hi), 1.0 - std::max(lo, hi));
  lo += dd, hi += dd;
}

}  // namespace

EditorDomain domain_of(const WidgetShape& shape) {
  return is_1d(shape) ? EditorDomain::value_opacity : EditorDomain::value_gradient;
}

const char* handle_name(HandleKind k) {
  switch (k) {
    case HandleKind::body: return "body";
    case HandleKind::center: return "center";
    case HandleKind::width: return "width";
    case HandleKind::radius_s: return "radius_s";
    case HandleKind::radius_g: return "radius_g";
    case HandleKind::rotation: return "rotation";
    case HandleKind::opacity: return "opacity";
    case HandleKind::apex: return "apex";
    case HandleKind::top_left: return "top_left";
    case HandleKind::top_right: return "top_right";
    case HandleKind::cutoff: return "cutoff";
    case HandleKind::edge_s_lo: return "edge_s_lo";
    case HandleKind::edge_s_hi: return "edge_s_hi";
    case HandleKind::edge_g_lo: return "edge_g_lo";
    case HandleKind::edge_g_hi: return "edge_g_hi";
    case HandleKind::corner_lo_lo: return "corner_lo_lo";
    case HandleKind::corner_hi_lo: return "corner_hi_lo";
    case HandleKind::corner_lo_hi: return "corner_lo_hi";
    case HandleKind::corner_hi_hi: return "corner_hi_hi";
    case HandleKind::ramp_start: return "ramp_start";
    case HandleKind::ramp_end: return "ramp_end";
  }
  return "?";
}

std::vector<Handle> handles(const Widget& w) {
  const double op = w.style.opacity;
  std::vector<Handle> h = std::visit(
      Overloaded{
          [&](const Gaussian1D& x) {
            return std::vector<Handle>{{HandleKind::center, {x.center, op}},
                                       {HandleKind::width, {x.center + x.radius, op * kInvE}}};
          },
          [&](const Box1D& x) {
            return std::vector<Handle>{{HandleKind::edge_s_lo, {x.lo, 0.5 * op}},
                                       {HandleKind::edge_s_hi, {x.hi, 0.5 * op}},
                                       {HandleKind::opacity, {0.5 * (x.lo + x.hi), op}}};
          },
          [&](const Ramp1D& x) {
            return std::vector<Handle>{{HandleKind::ramp_start, {x.start, 0.0}}, {HandleKind::ramp_end, {x.end, op}}};
          },
          [&](const Gaussian2D& x) {
            const double c = std::cos(x.rotation_rad), sn = std::sin(x.rotation_rad);
            const double k = std::sqrt(0.5);
            return std::vector<Handle>{
                {HandleKind::radius_s, {x.center_s + x.radius_s * c, x.center_g + x.radius_s * sn}},
                {HandleKind::radius_g, {x.center_s - x.radius_g * sn, x.center_g + x.radius_g * c}},
                {HandleKind::rotation,
                 {x.center_s + k * (x.radius_s * c - x.radius_g * sn), x.center_g + k * (x.radius_s * sn + x.radius_g * c)}},
                {HandleKind::center, {x.center_s, x.center_g}},
                {HandleKind::opacity, opacity_slider(w)}};
          },
          [&](const Triangle2D& x) {
            const double hw = 0.5 * x.top_width;
            return std::vector<Handle>{{HandleKind::top_left, {x.apex_s - hw, x.g_hi}},
                                       {HandleKind::top_right, {x.apex_s + hw, x.g_hi}},
                                       {HandleKind::cutoff, {x.apex_s, x.g_lo}},
                                       {HandleKind::apex, {x.apex_s, 0.0}},
                                       {HandleKind::opacity, opacity_slider(w)}};
          },
          [&](const Ramp2D& x) {
            auto v = rect_handles(x);
            v.push_back({HandleKind::opacity, opacity_slider(w)});
            return v;
          },
          [&](const Box2D& x) {
            auto v = rect_handles(x);
            v.push_back({HandleKind::opacity, opacity_slider(w)});
            return v;
          },
      },
      w.shape);
  return h;
}

Vec2 handle_position(const Widget& w, HandleKind kind) {
  if (kind == HandleKind::body) {
    return std::visit(Overloaded{
                          [&](const Gaussian1D& x) { return Vec2{x.center, 0.5 * w.style.opacity}; },
                          [&](const Box1D& x) { return Vec2{0.5 * (x.lo + x.hi), 0.5 * w.style.opacity}; },
                          [&](const Ramp1D& x) { return Vec2{0.5 * (x.start + x.end), 0.5 * w.style.opacity}; },
                          [&](const auto&) { return centre_2d(w.shape); },
                      },
                      w.shape);
  }
  for (const Handle& h : handles(w))
    if (h.kind == kind) return h.position;
  no_such_handle(w, kind);
}

bool body_contains(const Widget& w, Vec2 p) {
  return std::visit(Overloaded{
                        [&](const Gaussian2D& x) {
                          return widget_math::ellipse_frame(x).distance2(p.x, p.y) <= 1.0;
                        },
                        [&](const Triangle2D& x) {
                          if (p.y < x.g_lo || p.y > x.g_hi) return false;
                          return std::abs(p.x - x.apex_s) <= 0.5 * x.top_width * p.y / x.g_hi;
                        },
                        [&](const Ramp2D& x) {
                          return p.x >= x.s_lo && p.x <= x.s_hi && p.y >= x.g_lo && p.y <= x.g_hi;
                        },
                        [&](const Box2D& x) {
                          return p.x >= x.s_lo && p.x <= x.s_hi && p.y >= x.g_lo && p.y <= x.g_hi;
                        },
                        [&](const auto&) {  // 1D: under the curve
                          const double f = shape_value(w.shape, p.x, 0.0);
                          return f > 0.0 && p.y >= 0.0 && p.y <= w.style.opacity * f;
                        },
                    },
                    w.shape);
}

Widget dragged(const Widget& widget, HandleKind kind, Vec2 from, Vec2 to) {
  const Vec2 d{to.x - from.x, to.y - from.y};
  const Vec2 old = handle_position(widget, kind);  // also rejects a handle the kind lacks
  const Vec2 p{old.x + d.x, old.y + d.y};
  Widget w = widget;
  double& op = w.style.opacity;
  auto set_slider = [&] { op = clamp01((p.y - centre_2d(w.shape).y) / kOpacityHandleSpan + 0.5); };
  bool ok = true;
  std::visit(
      Overloaded{
          [&](Gaussian1D& x) {
            if (kind == HandleKind::body) x.center = clamp01(x.center + d.x);
            else if (kind == HandleKind::center) x.center = clamp01(p.x), op = clamp01(p.y);
            else if (kind == HandleKind::width) x.radius = std::clamp(std::abs(p.x - x.center), kMin, 2.0);
            else ok = false;
          },
          [&](Box1D& x) {
            if (kind == HandleKind::body) shift_interval(x.lo, x.hi, d.x);
            else if (kind == HandleKind::edge_s_lo) x.lo = std::clamp(p.x, 0.0, x.hi - kMin);
            else if (kind == HandleKind::edge_s_hi) x.hi = std::clamp(p.x, x.lo + kMin, 1.0);
            else if (kind == HandleKind::opacity) op = clamp01(p.y);
            else ok = false;
          },
          [&](Ramp1D& x) {
            if (kind == HandleKind::body) shift_interval(x.start, x.end, d.x);
            else if (kind == HandleKind::ramp_start) x.start = clamp01(p.x);
            else if (kind == HandleKind::ramp_end) x.end = clamp01(p.x), op = clamp01(p.y);
            else ok = false;
          },
          [&](Gaussian2D& x) {
            const double c = std::cos(x.rotation_rad), sn = std::sin(x.rotation_rad);
            const double rs = p.x - x.center_s, rg = p.y - x.center_g;  // pointer relative to the centre
            switch (kind) {
              case HandleKind::body:
              case HandleKind::center: x.center_s = clamp01(x.center_s + d.x), x.center_g = clamp01(x.center_g + d.y); break;
              case HandleKind::radius_s: x.radius_s = std::clamp(std::abs(rs * c + rg * sn), kMin, 2.0); break;
              case HandleKind::radius_g: x.radius_g = std::clamp(std::abs(-rs * sn + rg * c), kMin, 2.0); break;
              case HandleKind::rotation:
                if (rs != 0.0 || rg != 0.0) x.rotation_rad = std::atan2(rg, rs) - std::atan2(x.radius_g, x.radius_s);
                break;
              case HandleKind::opacity: set_slider(); break;
              default: ok = false;
            }
          },
          [&](Triangle2D& x) {
            switch (kind) {
              case HandleKind::body: x.apex_s = clamp01(x.apex_s + d.x); break;
              case HandleKind::apex: x.apex_s = clamp01(p.x); break;
              case HandleKind::top_left:
              case HandleKind::top_right:
                x.top_width = std::clamp(2.0 * std::abs(p.x - x.apex_s), kMin, 2.0);
                x.g_hi = std::clamp(p.y, std::max(x.g_lo, kMin), 1.0);
                break;
              case HandleKind::cutoff: x.g_lo = std::clamp(p.y, 0.0, x.g_hi); break;
              case HandleKind::opacity: set_slider(); break;
              default: ok = false;
            }
          },
          [&](Ramp2D& x) {
            if (kind == HandleKind::body) shift_interval(x.s_lo, x.s_hi, d.x), shift_interval(x.g_lo, x.g_hi, d.y);
            else if (kind == HandleKind::opacity) set_slider();
            else ok = set_rect_handle(x, kind, p);
          },
          [&](Box2D& x) {
            if (kind == HandleKind::body) shift_interval(x.s_lo, x.s_hi, d.x), shift_interval(x.g_lo, x.g_hi, d.y);
            else if (kind == HandleKind::opacity) set_slider();
            else ok = set_rect_handle(x, kind, p);
          },
      },
      w.shape);
  if (!ok) no_such_handle(widget, kind);
  return sanitized(w);
}

std::optional<Hit> hit_test(const TfDocument& doc, EditorDomain domain, Vec2 p, Vec2 radius) {
  if (!(radius.x > 0.0 && radius.y > 0.0)) throw std::invalid_argument("pick radius must be positive");
  // Handles first, topmost widget first.
  for (auto it = doc.widgets.rbegin(); it != doc.widgets.rend(); ++it) {
    if (domain_of(it->shape) != domain) continue;
    std::optional<Hit> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (const Handle& h : handles(*it)) {
      const double dx = (p.x - h.position.x) / radius.x, dy = (p.y - h.position.y) / radius.y;
      const double dist = dx * dx + dy * dy;
      if (dist <= 1.0 && dist < best_d) best = Hit{it->id, h.kind}, best_d = dist;
    }
    if (best) return best;
  }
  for (auto it = doc.widgets.rbegin(); it != doc.widgets.rend(); ++it)
    if (domain_of(it->shape) == domain && body_contains(*it, p)) return Hit{it->id, HandleKind::body};
  return std::nullopt;
}

std::optional<std::size_t> hit_control_point(const TfChannels1D& channels, Channel channel, Vec2 p, Vec2 radius) {
  if (!(radius.x > 0.0 && radius.y > 0.0)) throw std::invalid_argument("pick radius must be positive");
  const auto& pts = channels.points(channel);
  std::optional<std::size_t> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double dx = (p.x - pts[i].s) / radius.x;
    const double dy = is_scalar(channel) ? (p.y - pts[i].value[0]) / radius.y : 0.0;
    const double dist = dx * dx + dy * dy;
    if (dist <= 1.0 && dist < best_d) best = i, best_d = dist;
  }
  return best;
}

}  // namespace tfwb
