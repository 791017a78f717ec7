#include "app/gui/widget_outline.h"

#include <cmath>
#include <numbers>

namespace tfwb::app::gui {
namespace {

Outline rectangle(double s_lo, double s_hi, double g_lo, double g_hi) {
  return {{{s_lo, g_lo}, {s_hi, g_lo}, {s_hi, g_hi}, {s_lo, g_hi}}, true, false};
}

Outline curve_1d(const Widget& w, int segments) {
  Outline o;
  for (int i = 0; i <= segments * 4; ++i) {
    const double s = static_cast<double>(i) / (segments * 4);
    o.points.push_back({s, w.style.opacity * shape_value(w.shape, s, 0.0)});
  }
  return o;
}

}  // namespace

std::vector<Outline> widget_outline(const Widget& widget, int segments) {
  return std::visit(
      Overloaded{
          [&](const Gaussian2D& x) {
            Outline o;
            o.closed = true;
            const double c = std::cos(x.rotation_rad), sn = std::sin(x.rotation_rad);
            for (int i = 0; i < segments; ++i) {
              const double t = 2.0 * std::numbers::pi * i / segments;
              const double u = x.radius_s * std::cos(t), v = x.radius_g * std::sin(t);
              o.points.push_back({x.center_s + c * u - sn * v, x.center_g + sn * u + c * v});
            }
            return std::vector<Outline>{o};
          },
          [&](const Triangle2D& x) {
            const double half_top = 0.5 * x.top_width, half_lo = half_top * x.g_lo / x.g_hi;
            Outline region{{{x.apex_s - half_lo, x.g_lo}, {x.apex_s - half_top, x.g_hi}, {x.apex_s + half_top, x.g_hi},
                            {x.apex_s + half_lo, x.g_lo}},
                           true, false};
            Outline apex{{{x.apex_s - half_lo, x.g_lo}, {x.apex_s, 0.0}, {x.apex_s + half_lo, x.g_lo}}, false, true};
            return std::vector<Outline>{region, apex};
          },
          [&](const Ramp2D& x) {
            const double ms = 0.5 * (x.s_lo + x.s_hi), mg = 0.5 * (x.g_lo + x.g_hi);
            const double ds = 0.35 * (x.s_hi - x.s_lo), dg = 0.35 * (x.g_hi - x.g_lo);
            const double sign = x.descending ? -1.0 : 1.0;
            Outline arrow;
            arrow.faint = true;
            if (x.axis == RampAxis::value)
              arrow.points = {{ms - sign * ds, mg}, {ms + sign * ds, mg}, {ms + sign * 0.7 * ds, mg + 0.3 * dg},
                              {ms + sign * ds, mg}, {ms + sign * 0.7 * ds, mg - 0.3 * dg}};
            else
              arrow.points = {{ms, mg - sign * dg}, {ms, mg + sign * dg}, {ms - 0.3 * ds, mg + sign * 0.7 * dg},
                              {ms, mg + sign * dg}, {ms + 0.3 * ds, mg + sign * 0.7 * dg}};
            return std::vector<Outline>{rectangle(x.s_lo, x.s_hi, x.g_lo, x.g_hi), arrow};
          },
          [&](const Box2D& x) { return std::vector<Outline>{rectangle(x.s_lo, x.s_hi, x.g_lo, x.g_hi)}; },
          [&](const auto&) { return std::vector<Outline>{curve_1d(widget, segments)}; },
      },
      widget.shape);
}

}  // namespace tfwb::app::gui
