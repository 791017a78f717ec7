#include "widgets/shapes/gaussian_2d.h"

#include <algorithm>

#include "widgets/shapes/shape_helpers.h"
#include "widgets/widget_math.h"

namespace tfwb {

using T = ShapeTraits<Gaussian2D>;

double T::value(const Gaussian2D& x, double s, double g) {
  return widget_math::gaussian_profile(widget_math::ellipse_frame(x).distance2(s, g));
}

DomainRect T::support(const Gaussian2D& x) { return shape_helpers::ellipse_bounds(x, widget_math::kGaussianCutoffRadius); }

std::vector<Handle> T::handles(const Gaussian2D& x, double) { return shape_helpers::ellipse_handles(x); }

bool T::drag(Gaussian2D& x, HandleKind kind, Vec2 d, Vec2 p, double&) { return shape_helpers::drag_ellipse(x, kind, d, p); }

bool T::contains(const Gaussian2D& x, Vec2 p) { return widget_math::ellipse_frame(x).distance2(p.x, p.y) <= 1.0; }

std::vector<ShapeOutline> T::outline(const Gaussian2D& x, int segments) { return {shape_helpers::ellipse_outline(x, segments)}; }

Gaussian2D T::from_drag(Vec2 a, Vec2 b) {
  const double lo = 2.0 * kMinWidgetExtent;
  return {.center_s = a.x, .center_g = a.y, .radius_s = std::max(std::abs(b.x - a.x), lo),
          .radius_g = std::max(std::abs(b.y - a.y), lo)};
}

}  // namespace tfwb
