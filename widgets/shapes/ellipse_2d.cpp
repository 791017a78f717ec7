#include "widgets/shapes/ellipse_2d.h"

#include "widgets/shapes/shape_helpers.h"

namespace tfwb {

using T = ShapeTraits<Ellipse2D>;

DomainRect T::support(const Ellipse2D& x) { return shape_helpers::ellipse_bounds(x, 1.0); }

std::vector<Handle> T::handles(const Ellipse2D& x, double) { return shape_helpers::ellipse_handles(x); }

bool T::drag(Ellipse2D& x, HandleKind kind, Vec2 d, Vec2 p, double&) { return shape_helpers::drag_ellipse(x, kind, d, p); }

bool T::contains(const Ellipse2D& x, Vec2 p) { return widget_math::ellipse_frame(x).distance2(p.x, p.y) <= 1.0; }

std::vector<ShapeOutline> T::outline(const Ellipse2D& x, int segments) {
  std::vector<ShapeOutline> o{shape_helpers::ellipse_outline(x, segments)};
  if (x.softness > 0.0 && x.softness < 1.0) {
    o.push_back(shape_helpers::ellipse_outline(x, segments, 1.0 - x.softness));
    o.back().faint = true;
  }
  return o;
}

Ellipse2D T::from_drag(Vec2 a, Vec2 b) {
  const double lo = 2.0 * kMinWidgetExtent;
  Ellipse2D e;
  e.center_s = a.x, e.center_g = a.y;
  e.radius_s = std::max(std::abs(b.x - a.x), lo), e.radius_g = std::max(std::abs(b.y - a.y), lo);
  return e;
}

}  // namespace tfwb
