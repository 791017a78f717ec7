#include "widgets/shapes/box_2d.h"

#include "widgets/shapes/shape_helpers.h"

namespace tfwb {

using T = ShapeTraits<Box2D>;

std::string T::problem(const Box2D& x) {
  std::string p = shape_helpers::ordered_problem("s_lo", x.s_lo, "s_hi", x.s_hi);
  return p.empty() ? shape_helpers::ordered_problem("g_lo", x.g_lo, "g_hi", x.g_hi) : p;
}

void T::finish_sanitize(Box2D& x) { shape_helpers::order(x.s_lo, x.s_hi), shape_helpers::order(x.g_lo, x.g_hi); }

std::vector<Handle> T::handles(const Box2D& x, double) { return shape_helpers::rect_handles(x); }

Vec2 T::body(const Box2D& x, double) { return shape_helpers::rect_centre(x); }

bool T::drag(Box2D& x, HandleKind kind, Vec2 d, Vec2 p, double&) { return shape_helpers::drag_rect(x, kind, d, p); }

bool T::contains(const Box2D& x, Vec2 p) { return shape_helpers::rect_contains(x, p); }

std::vector<ShapeOutline> T::outline(const Box2D& x, int) { return {shape_helpers::rectangle(x.s_lo, x.s_hi, x.g_lo, x.g_hi)}; }

Box2D T::from_drag(Vec2 a, Vec2 b) {
  Box2D r;
  shape_helpers::rect_from_drag(r, a, b);
  return r;
}

}  // namespace tfwb
