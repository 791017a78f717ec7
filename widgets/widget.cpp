#include "widgets/widget.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "widgets/widget_math.h"

namespace tfwb {
namespace {


double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

void order(double& lo, double& hi) {
  if (lo > hi) std::swap(lo, hi);
}

// Names every parameter of a shape, for the finiteness checks.
template <class Visit>
void for_each_parameter(const WidgetShape& shape, Visit&& visit) {
  std::visit(Overloaded{
                 [&](const Gaussian1D& w) { visit("center", w.center), visit("radius", w.radius); },
                 [&](const Box1D& w) { visit("lo", w.lo), visit("hi", w.hi), visit("softness", w.softness); },
                 [&](const Ramp1D& w) { visit("start", w.start), visit("end", w.end); },
                 [&](const Gaussian2D& w) {
                   visit("center_s", w.center_s), visit("center_g", w.center_g), visit("radius_s", w.radius_s),
                       visit("radius_g", w.radius_g), visit("rotation_rad", w.rotation_rad);
                 },
                 [&](const Triangle2D& w) {
                   visit("apex_s", w.apex_s), visit("top_width", w.top_width), visit("g_lo", w.g_lo),
                       visit("g_hi", w.g_hi), visit("softness", w.softness);
                 },
                 [&](const Ramp2D& w) {
                   visit("s_lo", w.s_lo), visit("s_hi", w.s_hi), visit("g_lo", w.g_lo), visit("g_hi", w.g_hi);
                 },
                 [&](const Box2D& w) {
                   visit("s_lo", w.s_lo), visit("s_hi", w.s_hi), visit("g_lo", w.g_lo), visit("g_hi", w.g_hi),
                       visit("softness", w.softness);
                 },
             },
             shape);
}

template <class Visit>
void for_each_style_parameter(const WidgetStyle& st, Visit&& visit) {
  static const char* color_names[3] = {"color[0]", "color[1]", "color[2]"};
  static const char* indirect_names[3] = {"indirect[0]", "indirect[1]", "indirect[2]"};
  for (int c = 0; c < 3; ++c) visit(color_names[c], st.color[c]);
  visit("opacity", st.opacity);
  for (int c = 0; c < 3; ++c) visit(indirect_names[c], st.indirect[c]);
  visit("shading", st.shading);
}

}  // namespace

const char* shape_name(const WidgetShape& shape) {
  static constexpr const char* names[] = {"gaussian1d", "box1d", "ramp1d", "gaussian", "triangle", "ramp", "box"};
  return names[shape.index()];
}

bool is_1d(const WidgetShape& shape) {
  return std::holds_alternative<Gaussian1D>(shape) || std::holds_alternative<Box1D>(shape) ||
         std::holds_alternative<Ramp1D>(shape);
}

double shape_value(const WidgetShape& shape, double s, double g) {
  using namespace widget_math;
  return std::visit(
      Overloaded{
          [&](const Gaussian1D& w) { return gaussian_profile(((s - w.center) / w.radius) * ((s - w.center) / w.radius)); },
          [&](const Box1D& w) { return soft_interval(s, w.lo, w.hi, w.softness); },
          [&](const Ramp1D& w) { return ramp(s, w.start, w.end); },
          [&](const Gaussian2D& w) {
            const EllipseFrame e = ellipse_frame(w);
            return gaussian_profile(e.distance2(s, g));
          },
          [&](const Triangle2D& w) { return triangle_profile(w, s, g); },
          [&](const Ramp2D& w) {
            if (s < w.s_lo || s > w.s_hi || g < w.g_lo || g > w.g_hi) return 0.0;
            const double f = w.axis == RampAxis::value ? ramp(s, w.s_lo, w.s_hi) : ramp(g, w.g_lo, w.g_hi);
            return w.descending ? 1.0 - f : f;
          },
          [&](const Box2D& w) { return soft_interval(s, w.s_lo, w.s_hi, w.softness) * soft_interval(g, w.g_lo, w.g_hi, w.softness); },
      },
      shape);
}

DomainRect support(const WidgetShape& shape) {
  using namespace widget_math;
  DomainRect r = std::visit(
      Overloaded{
          [](const Gaussian1D& w) {
            return DomainRect{w.center - kGaussianCutoffRadius * w.radius, w.center + kGaussianCutoffRadius * w.radius,
                              0.0, 1.0};
          },
          [](const Box1D& w) { return DomainRect{w.lo, w.hi, 0.0, 1.0}; },
          [](const Ramp1D& w) {
            // f = 1 beyond the high end: the support reaches the domain's edge on that side.
            return w.start <= w.end ? DomainRect{w.start, 1.0, 0.0, 1.0} : DomainRect{0.0, w.start, 0.0, 1.0};
          },
          [](const Gaussian2D& w) {
            const double c = std::cos(w.rotation_rad), sn = std::sin(w.rotation_rad);
            const double hs = kGaussianCutoffRadius * std::hypot(w.radius_s * c, w.radius_g * sn);
            const double hg = kGaussianCutoffRadius * std::hypot(w.radius_s * sn, w.radius_g * c);
            return DomainRect{w.center_s - hs, w.center_s + hs, w.center_g - hg, w.center_g + hg};
          },
          [](const Triangle2D& w) {
            return DomainRect{w.apex_s - 0.5 * w.top_width, w.apex_s + 0.5 * w.top_width, w.g_lo, w.g_hi};
          },
          [](const Ramp2D& w) { return DomainRect{w.s_lo, w.s_hi, w.g_lo, w.g_hi}; },
          [](const Box2D& w) { return DomainRect{w.s_lo, w.s_hi, w.g_lo, w.g_hi}; },
      },
      shape);
  r.s_lo = clamp01(r.s_lo), r.s_hi = clamp01(r.s_hi), r.g_lo = clamp01(r.g_lo), r.g_hi = clamp01(r.g_hi);
  return r;
}

std::string widget_problem(const Widget& widget) {
  std::string problem;
  auto check = [&](const char* name, double v, double lo, double hi) {
    if (!problem.empty()) return;
    if (!std::isfinite(v))
      problem = std::string(shape_name(widget.shape)) + " widget parameter '" + name + "' is not a finite number";
    else if (v < lo || v > hi)
      problem = std::string(shape_name(widget.shape)) + " widget parameter '" + name + "' = " + std::to_string(v) +
                " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
  const double inf = HUGE_VAL;
  for_each_parameter(widget.shape, [&](const char* name, double v) {
    const std::string n = name;
    if (n == "rotation_rad") check(name, v, -inf, inf);
    else if (n == "radius" || n == "radius_s" || n == "radius_g" || n == "top_width") check(name, v, kMinWidgetExtent, 2.0);
    else check(name, v, 0.0, 1.0);
  });
  for_each_style_parameter(widget.style, [&](const char* name, double v) { check(name, v, 0.0, 1.0); });
  if (!problem.empty()) return problem;
  const std::string kind = shape_name(widget.shape);
  auto ordered = [&](const char* lo_name, double lo, const char* hi_name, double hi) {
    if (problem.empty() && lo > hi)
      problem = kind + " widget: '" + lo_name + "' must not exceed '" + hi_name + "'";
  };
  std::visit(Overloaded{
                 [&](const Box1D& w) { ordered("lo", w.lo, "hi", w.hi); },
                 [&](const Triangle2D& w) {
                   ordered("g_lo", w.g_lo, "g_hi", w.g_hi);
                   if (problem.empty() && w.g_hi < kMinWidgetExtent) problem = kind + " widget: 'g_hi' must be positive";
                 },
                 [&](const Ramp2D& w) { ordered("s_lo", w.s_lo, "s_hi", w.s_hi), ordered("g_lo", w.g_lo, "g_hi", w.g_hi); },
                 [&](const Box2D& w) { ordered("s_lo", w.s_lo, "s_hi", w.s_hi), ordered("g_lo", w.g_lo, "g_hi", w.g_hi); },
                 [](const auto&) {},
             },
             widget.shape);
  return problem;
}

Widget sanitized(const Widget& widget) {
  for_each_parameter(widget.shape, [&](const char* name, double v) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string(shape_name(widget.shape)) + " widget parameter '" + name +
                                  "' is not a finite number");
  });
  for_each_style_parameter(widget.style, [&](const char* name, double v) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("widget style parameter '") + name + "' is not a finite number");
  });
  Widget w = widget;
  auto extent = [](double& x) { x = std::clamp(x, kMinWidgetExtent, 2.0); };
  std::visit(Overloaded{
                 [&](Gaussian1D& x) { x.center = clamp01(x.center), extent(x.radius); },
                 [&](Box1D& x) {
                   x.lo = clamp01(x.lo), x.hi = clamp01(x.hi), order(x.lo, x.hi), x.softness = clamp01(x.softness);
                 },
                 [&](Ramp1D& x) { x.start = clamp01(x.start), x.end = clamp01(x.end); },
                 [&](Gaussian2D& x) {
                   x.center_s = clamp01(x.center_s), x.center_g = clamp01(x.center_g);
                   extent(x.radius_s), extent(x.radius_g);
                 },
                 [&](Triangle2D& x) {
                   x.apex_s = clamp01(x.apex_s), extent(x.top_width);
                   x.g_lo = clamp01(x.g_lo), x.g_hi = clamp01(x.g_hi), order(x.g_lo, x.g_hi);
                   x.g_hi = std::max(x.g_hi, kMinWidgetExtent);
                   x.softness = clamp01(x.softness);
                 },
                 [&](Ramp2D& x) {
                   x.s_lo = clamp01(x.s_lo), x.s_hi = clamp01(x.s_hi), order(x.s_lo, x.s_hi);
                   x.g_lo = clamp01(x.g_lo), x.g_hi = clamp01(x.g_hi), order(x.g_lo, x.g_hi);
                 },
                 [&](Box2D& x) {
                   x.s_lo = clamp01(x.s_lo), x.s_hi = clamp01(x.s_hi), order(x.s_lo, x.s_hi);
                   x.g_lo = clamp01(x.g_lo), x.g_hi = clamp01(x.g_hi), order(x.g_lo, x.g_hi);
                   x.softness = clamp01(x.softness);
                 },
             },
             w.shape);
  for (int c = 0; c < 3; ++c) w.style.color[c] = clamp01(w.style.color[c]), w.style.indirect[c] = clamp01(w.style.indirect[c]);
  w.style.opacity = clamp01(w.style.opacity);
  w.style.shading = clamp01(w.style.shading);
  return w;
}

}  // namespace tfwb
