#include "widgets/shapes/ramp_2d.h"

#include "widgets/shapes/shape_helpers.h"

namespace tfwb {

using T = ShapeTraits<Ramp2D>;

double T::value(const Ramp2D& x, double s, double g) {
  if (s < x.s_lo || s > x.s_hi || g < x.g_lo || g > x.g_hi) return 0.0;
  const double f = x.axis == RampAxis::Value ? widget_math::ramp(s, x.s_lo, x.s_hi) : widget_math::ramp(g, x.g_lo, x.g_hi);
  return x.descending ? 1.0 - f : f;
}

std::string T::problem(const Ramp2D& x) {
  std::string p = shape_helpers::ordered_problem("s_lo", x.s_lo, "s_hi", x.s_hi);
  return p.empty() ? shape_helpers::ordered_problem("g_lo", x.g_lo, "g_hi", x.g_hi) : p;
}

void T::finish_sanitize(Ramp2D& x) { shape_helpers::order(x.s_lo, x.s_hi), shape_helpers::order(x.g_lo, x.g_hi); }

std::vector<Handle> T::handles(const Ramp2D& x, double) { return shape_helpers::rect_handles(x); }

Vec2 T::body(const Ramp2D& x, double) { return shape_helpers::rect_centre(x); }

bool T::drag(Ramp2D& x, HandleKind kind, Vec2 d, Vec2 p, double&) { return shape_helpers::drag_rect(x, kind, d, p); }

bool T::contains(const Ramp2D& x, Vec2 p) { return shape_helpers::rect_contains(x, p); }

std::vector<ShapeOutline> T::outline(const Ramp2D& x, int) {
  const double ms = 0.5 * (x.s_lo + x.s_hi), mg = 0.5 * (x.g_lo + x.g_hi);
  const double ds = 0.35 * (x.s_hi - x.s_lo), dg = 0.35 * (x.g_hi - x.g_lo);
  const double sign = x.descending ? -1.0 : 1.0;
  ShapeOutline arrow;
  arrow.faint = true;
  if (x.axis == RampAxis::Value)
    arrow.points = {{ms - sign * ds, mg}, {ms + sign * ds, mg}, {ms + sign * 0.7 * ds, mg + 0.3 * dg},
                    {ms + sign * ds, mg}, {ms + sign * 0.7 * ds, mg - 0.3 * dg}};
  else
    arrow.points = {{ms, mg - sign * dg}, {ms, mg + sign * dg}, {ms - 0.3 * ds, mg + sign * 0.7 * dg},
                    {ms, mg + sign * dg}, {ms + 0.3 * ds, mg + sign * 0.7 * dg}};
  return {shape_helpers::rectangle(x.s_lo, x.s_hi, x.g_lo, x.g_hi), arrow};
}

Ramp2D T::from_drag(Vec2 a, Vec2 b) {
  Ramp2D r;
  shape_helpers::rect_from_drag(r, a, b);
  return r;
}

void T::prepare_rows(const Ramp2D& x, RowGrid& grid) {
  grid.tabulate([&](double s) {
    if (s < x.s_lo || s > x.s_hi) return 0.0;
    if (x.axis == RampAxis::Gradient) return 1.0;
    const double f = widget_math::ramp(s, x.s_lo, x.s_hi);
    return x.descending ? 1.0 - f : f;
  });
}

}  // namespace tfwb
