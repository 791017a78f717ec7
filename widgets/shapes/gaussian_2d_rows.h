#pragma once
// Gaussian2D's row loop: exp by recurrence along each row (no exp per cell).
#include <algorithm>
#include <cmath>

#include "widgets/shapes/gaussian_2d.h"
#include "widgets/widget_math.h"

namespace tfwb {

template <class Add>
void ShapeTraits<Gaussian2D>::add_row(const Gaussian2D& x, const RowGrid& grid, double g, Add&& add) {
  // Along the row, d2(s) = a (s - s*)^2 + m: evaluate only where d2 <= the cut-off.
  const widget_math::EllipseFrame e = widget_math::ellipse_frame(x);
  const double dg = g - e.sg;
  const double a = e.us * e.us + e.vs * e.vs;
  const double b = (e.us * e.ug + e.vs * e.vg) * dg;
  const double c = (e.ug * e.ug + e.vg * e.vg) * dg * dg;
  const double m = c - b * b / a;
  if (m > widget_math::kGaussianCutoffDistance2) return;
  const double centre = e.cs - b / a, half = std::sqrt((widget_math::kGaussianCutoffDistance2 - m) / a);
  const CellRange r = cells_of(centre - half, centre + half, grid.ns);
  const std::size_t i0 = std::max(r.lo, grid.columns.lo), i1 = std::min(r.hi, grid.columns.hi);
  if (i0 > i1) return;
  // exp(-d2) by recurrence: with step h, d2 changes by delta_i = a (2 x_i h + h^2) + 2 b h, and
  // delta by 2 a h^2 per step, so E_{i+1} = E_i exp(-delta_i) and exp(-delta_{i+1}) =
  // exp(-delta_i) exp(-2 a h^2). Inside the cut-off E stays in [1e-4, 1], so the products
  // neither under- nor overflow.
  const double h = 1.0 / grid.last_s;
  double x0 = static_cast<double>(i0) / grid.last_s - e.cs;
  double d2 = a * x0 * x0 + 2.0 * b * x0 + c;
  double delta = a * (2.0 * x0 * h + h * h) + 2.0 * b * h;
  const double step2 = 2.0 * a * h * h;
  double value = std::exp(-d2), ratio = std::exp(-delta);
  const double ratio_step = std::exp(-step2);
  for (std::size_t i = i0; i <= i1; ++i) {
    if (d2 <= widget_math::kGaussianCutoffDistance2) add(i, value);
    d2 += delta, delta += step2;
    value *= ratio, ratio *= ratio_step;
  }
}

}  // namespace tfwb
