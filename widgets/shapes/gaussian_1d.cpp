#include "widgets/shapes/gaussian_1d.h"

#include <algorithm>
#include <cmath>

#include "widgets/shapes/shape_helpers.h"
#include "widgets/widget_math.h"

namespace tfwb {

using T = ShapeTraits<Gaussian1D>;

double T::value(const Gaussian1D& x, double s, double) {
  return widget_math::gaussian_profile(((s - x.center) / x.radius) * ((s - x.center) / x.radius));
}

DomainRect T::support(const Gaussian1D& x) {
  const double r = widget_math::kGaussianCutoffRadius * x.radius;
  return {x.center - r, x.center + r, 0.0, 1.0};
}

std::vector<Handle> T::handles(const Gaussian1D& x, double op) {
  return {{HandleKind::Center, {x.center, op}}, {HandleKind::Width, {x.center + x.radius, op * std::exp(-1.0)}}};
}

bool T::drag(Gaussian1D& x, HandleKind kind, Vec2 d, Vec2 p, double& op) {
  using shape_helpers::clamp01;
  if (kind == HandleKind::Body) x.center = clamp01(x.center + d.x);
  else if (kind == HandleKind::Center) x.center = clamp01(p.x), op = clamp01(p.y);
  else if (kind == HandleKind::Width) x.radius = std::clamp(std::abs(p.x - x.center), kMinWidgetExtent, 2.0);
  else return false;
  return true;
}

}  // namespace tfwb
