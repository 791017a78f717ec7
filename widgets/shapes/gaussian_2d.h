#pragma once
// Gaussian2D: an ellipsoid over (s, g), f = exp(-(u^2 + v^2)) with (u, v) = R(-rotation)
// (p - center) / radii, cut to 0 below 1e-4. Handles: centre, both semi-axes and the rotation,
// on its 1/e ellipse (the outline). The complete example of a 2D shape's traits.
#include <string>
#include <vector>

#include "widgets/shapes/shape_raster.h"
#include "widgets/shapes/shape_types.h"

namespace tfwb {

struct Gaussian2D {
  double center_s = 0.5;
  double center_g = 0.5;
  double radius_s = 0.05;  // f = 1/e on the ellipse with these semi-axes
  double radius_g = 0.1;
  double rotation_rad = 0.0;  // counter-clockwise angle of the s semi-axis, in (s, g) units
  bool operator==(const Gaussian2D&) const = default;
};

template <>
struct ShapeTraits<Gaussian2D> {
  static constexpr const char* name = "gaussian";  // presets' "kind", scripts' and tools' name
  static constexpr const char* label = "Gaussian";  // what the GUI shows
  static constexpr int dimensions = 2;

  template <class Self, class V>
  static void fields(Self& x, V& v) {
    v.number("center_s", "centre s", x.center_s, kUnitField);
    v.number("center_g", "centre g", x.center_g, kUnitField);
    v.number("radius_s", "radius s", x.radius_s, kExtentField);
    v.number("radius_g", "radius g", x.radius_g, kExtentField);
    v.number("rotation_rad", "rotation (rad)", x.rotation_rad, kAngleField);
  }
  static double value(const Gaussian2D& x, double s, double g);
  static DomainRect support(const Gaussian2D& x);  // clipped to [0, 1]^2 by the caller
  static std::string problem(const Gaussian2D&) { return {}; }  // beyond the fields' ranges
  static void finish_sanitize(Gaussian2D&) {}                    // after clamping to them

  // Handles and drags (handles.h). The 2D opacity slider is added by handles.cpp.
  static std::vector<Handle> handles(const Gaussian2D& x, double opacity);
  static Vec2 body(const Gaussian2D& x, double) { return {x.center_s, x.center_g}; }
  static bool drag(Gaussian2D& x, HandleKind kind, Vec2 d, Vec2 p, double& opacity);  // false: no such handle
  static bool contains(const Gaussian2D& x, Vec2 p);  // inside the 1/e ellipse
  static std::vector<ShapeOutline> outline(const Gaussian2D& x, int segments);
  static Gaussian2D from_drag(Vec2 a, Vec2 b);  // a create drag from a to b (centre a)

  // Rasterization by rows (rasterize.cpp).
  static void prepare_rows(const Gaussian2D&, RowGrid&) {}
  template <class Add>
  static void add_row(const Gaussian2D& x, const RowGrid& grid, double g, Add&& add);
};

}  // namespace tfwb

#include "widgets/shapes/gaussian_2d_rows.h"
