#include "widgets/shapes/box_1d.h"

#include "widgets/shapes/shape_helpers.h"
#include "widgets/widget_math.h"

namespace tfwb {

using T = ShapeTraits<Box1D>;

double T::value(const Box1D& x, double s, double) { return widget_math::soft_interval(s, x.lo, x.hi, x.softness); }

std::string T::problem(const Box1D& x) { return shape_helpers::ordered_problem("lo", x.lo, "hi", x.hi); }

void T::finish_sanitize(Box1D& x) { shape_helpers::order(x.lo, x.hi); }

std::vector<Handle> T::handles(const Box1D& x, double op) {
  return {{HandleKind::EdgeSLo, {x.lo, 0.5 * op}},
          {HandleKind::EdgeSHi, {x.hi, 0.5 * op}},
          {HandleKind::Opacity, {0.5 * (x.lo + x.hi), op}}};
}

bool T::drag(Box1D& x, HandleKind kind, Vec2 d, Vec2 p, double& op) {
  if (kind == HandleKind::Body) shape_helpers::shift_interval(x.lo, x.hi, d.x);
  else if (kind == HandleKind::EdgeSLo) x.lo = std::clamp(p.x, 0.0, x.hi - kMinWidgetExtent);
  else if (kind == HandleKind::EdgeSHi) x.hi = std::clamp(p.x, x.lo + kMinWidgetExtent, 1.0);
  else if (kind == HandleKind::Opacity) op = shape_helpers::clamp01(p.y);
  else return false;
  return true;
}

}  // namespace tfwb
