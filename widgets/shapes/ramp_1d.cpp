#include "widgets/shapes/ramp_1d.h"

#include "widgets/shapes/shape_helpers.h"
#include "widgets/widget_math.h"

namespace tfwb {

using T = ShapeTraits<Ramp1D>;

double T::value(const Ramp1D& x, double s, double) { return widget_math::ramp(s, x.start, x.end); }

DomainRect T::support(const Ramp1D& x) {
  // f = 1 beyond the high end: the support reaches the domain's edge on that side.
  return x.start <= x.end ? DomainRect{x.start, 1.0, 0.0, 1.0} : DomainRect{0.0, x.start, 0.0, 1.0};
}

std::vector<Handle> T::handles(const Ramp1D& x, double op) {
  return {{HandleKind::RampStart, {x.start, 0.0}}, {HandleKind::RampEnd, {x.end, op}}};
}

bool T::drag(Ramp1D& x, HandleKind kind, Vec2 d, Vec2 p, double& op) {
  using shape_helpers::clamp01;
  if (kind == HandleKind::Body) shape_helpers::shift_interval(x.start, x.end, d.x);
  else if (kind == HandleKind::RampStart) x.start = clamp01(p.x);
  else if (kind == HandleKind::RampEnd) x.end = clamp01(p.x), op = clamp01(p.y);
  else return false;
  return true;
}

}  // namespace tfwb
