#pragma once
// Ellipse2D: a hard-edged ellipse over (s, g) with a soft band inside its edge, rotated like
// Gaussian2D. With r^2 = u^2 + v^2, (u, v) = R(-rotation) (p - center) / radii (r = 1 on the
// edge): f = 1 for r <= 1 - softness, falling linearly to 0 at r = 1, 0 outside (softness 0:
// f = 1 on the closed ellipse). Handles: centre, both semi-axes and the rotation, on its edge.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "widgets/shapes/shape_raster.h"
#include "widgets/shapes/shape_types.h"
#include "widgets/widget_math.h"

namespace tfwb {

struct Ellipse2D {
  double center_s = 0.5;
  double center_g = 0.5;
  double radius_s = 0.08;  // semi-axes of the edge (f = 0 beyond)
  double radius_g = 0.15;
  double rotation_rad = 0.0;  // counter-clockwise angle of the s semi-axis, in (s, g) units
  double softness = 0.2;      // in [0, 1]: the band's width as a fraction of the radius
  bool operator==(const Ellipse2D&) const = default;
};

template <>
struct ShapeTraits<Ellipse2D> {
  static constexpr const char* name = "ellipse";
  static constexpr const char* label = "Ellipse";
  static constexpr int dimensions = 2;

  template <class Self, class V>
  static void fields(Self& x, V& v) {
    v.number("center_s", "centre s", x.center_s, kUnitField);
    v.number("center_g", "centre g", x.center_g, kUnitField);
    v.number("radius_s", "radius s", x.radius_s, kExtentField);
    v.number("radius_g", "radius g", x.radius_g, kExtentField);
    v.number("rotation_rad", "rotation (rad)", x.rotation_rad, kAngleField);
    v.number("softness", "softness", x.softness, kUnitField);
  }
  // f from the squared normalized radius r^2.
  static double profile(double r2, double softness) {
    if (r2 > 1.0) return 0.0;
    if (!(softness > 0.0)) return 1.0;
    return std::min(1.0, (1.0 - std::sqrt(r2)) / softness);
  }
  static double value(const Ellipse2D& x, double s, double g) {
    return profile(widget_math::ellipse_frame(x).distance2(s, g), x.softness);
  }
  static DomainRect support(const Ellipse2D& x);
  static std::string problem(const Ellipse2D&) { return {}; }
  static void finish_sanitize(Ellipse2D&) {}
  static std::vector<Handle> handles(const Ellipse2D& x, double opacity);
  static Vec2 body(const Ellipse2D& x, double) { return {x.center_s, x.center_g}; }
  static bool drag(Ellipse2D& x, HandleKind kind, Vec2 d, Vec2 p, double& opacity);
  static bool contains(const Ellipse2D& x, Vec2 p);
  static std::vector<ShapeOutline> outline(const Ellipse2D& x, int segments);  // the edge; faint: the band's inner edge
  static Ellipse2D from_drag(Vec2 a, Vec2 b);

  static void prepare_rows(const Ellipse2D&, RowGrid&) {}
  template <class Add>
  static void add_row(const Ellipse2D& x, const RowGrid& grid, double g, Add&& add) {
    // Along the row, r^2(s) = a (s - s*)^2 + m: only the chord where r^2 <= 1 is evaluated.
    const widget_math::EllipseFrame e = widget_math::ellipse_frame(x);
    const double dg = g - e.sg;
    const double a = e.us * e.us + e.vs * e.vs;
    const double b = (e.us * e.ug + e.vs * e.vg) * dg;
    const double m = (e.ug * e.ug + e.vg * e.vg) * dg * dg - b * b / a;
    if (m > 1.0) return;
    const double centre = e.cs - b / a, half = std::sqrt((1.0 - m) / a);
    const CellRange r = cells_of(centre - half, centre + half, grid.ns);
    for (std::size_t i = std::max(r.lo, grid.columns.lo); i <= std::min(r.hi, grid.columns.hi); ++i)
      add(i, profile(e.distance2(grid.s(i), g), x.softness));
  }
};

}  // namespace tfwb
