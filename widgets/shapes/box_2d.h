#pragma once
// Box2D: a box with soft edges, f = f_s * f_g, each 1 inside and falling linearly to 0 at its
// edges over softness * half extent (0: hard edges, f = 1 on the closed rectangle). Handles:
// corners and edge midpoints.
#include <string>
#include <vector>

#include "widgets/shapes/shape_raster.h"
#include "widgets/shapes/shape_types.h"
#include "widgets/widget_math.h"

namespace tfwb {

struct Box2D {
  double s_lo = 0.45, s_hi = 0.55;
  double g_lo = 0.4, g_hi = 0.6;
  double softness = 0.2;
  bool operator==(const Box2D&) const = default;
};

template <>
struct ShapeTraits<Box2D> {
  static constexpr const char* name = "box";
  static constexpr const char* label = "Box";
  static constexpr int dimensions = 2;

  template <class Self, class V>
  static void fields(Self& x, V& v) {
    v.number("s_lo", "s lo", x.s_lo, kUnitField);
    v.number("s_hi", "s hi", x.s_hi, kUnitField);
    v.number("g_lo", "g lo", x.g_lo, kUnitField);
    v.number("g_hi", "g hi", x.g_hi, kUnitField);
    v.number("softness", "softness", x.softness, kUnitField);
  }
  static double value(const Box2D& x, double s, double g) {
    return widget_math::soft_interval(s, x.s_lo, x.s_hi, x.softness) * widget_math::soft_interval(g, x.g_lo, x.g_hi, x.softness);
  }
  static DomainRect support(const Box2D& x) { return {x.s_lo, x.s_hi, x.g_lo, x.g_hi}; }
  static std::string problem(const Box2D& x);
  static void finish_sanitize(Box2D& x);
  static std::vector<Handle> handles(const Box2D& x, double opacity);
  static Vec2 body(const Box2D& x, double opacity);
  static bool drag(Box2D& x, HandleKind kind, Vec2 d, Vec2 p, double& opacity);
  static bool contains(const Box2D& x, Vec2 p);
  static std::vector<ShapeOutline> outline(const Box2D& x, int segments);
  static Box2D from_drag(Vec2 a, Vec2 b);

  // f = f_s(s) f_g(g): f_s tabulated per column.
  static void prepare_rows(const Box2D& x, RowGrid& grid) {
    grid.tabulate([&](double s) { return widget_math::soft_interval(s, x.s_lo, x.s_hi, x.softness); });
  }
  template <class Add>
  static void add_row(const Box2D& x, const RowGrid& grid, double g, Add&& add) {
    const double fg = widget_math::soft_interval(g, x.g_lo, x.g_hi, x.softness);
    if (fg > 0.0)
      for (std::size_t i = grid.columns.lo; i <= grid.columns.hi; ++i) add(i, grid.per_column[i - grid.columns.lo] * fg);
  }
};

}  // namespace tfwb
