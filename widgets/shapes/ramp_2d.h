#pragma once
// Ramp2D: a linear ramp inside a rectangle: f rises from 0 at the low side to 1 at the high side
// along `axis` (the other way when `descending`), 0 outside the rectangle. Handles: corners and
// edge midpoints.
#include <array>
#include <string>
#include <vector>

#include "widgets/shapes/shape_raster.h"
#include "widgets/shapes/shape_types.h"
#include "widgets/widget_math.h"

namespace tfwb {

enum class RampAxis { Value, Gradient };
inline constexpr std::array<const char*, 2> kRampAxisNames{"value", "gradient"};  // RampAxis's order

struct Ramp2D {
  double s_lo = 0.4, s_hi = 0.6;
  double g_lo = 0.3, g_hi = 0.7;
  RampAxis axis = RampAxis::Gradient;
  bool descending = false;
  bool operator==(const Ramp2D&) const = default;
};

template <>
struct ShapeTraits<Ramp2D> {
  static constexpr const char* name = "ramp";
  static constexpr const char* label = "Ramp";
  static constexpr int dimensions = 2;

  template <class Self, class V>
  static void fields(Self& x, V& v) {
    v.number("s_lo", "s lo", x.s_lo, kUnitField);
    v.number("s_hi", "s hi", x.s_hi, kUnitField);
    v.number("g_lo", "g lo", x.g_lo, kUnitField);
    v.number("g_hi", "g hi", x.g_hi, kUnitField);
    v.choice("axis", "rises along", x.axis, kRampAxisNames);
    v.flag("descending", "descending", x.descending);
  }
  static double value(const Ramp2D& x, double s, double g);
  static DomainRect support(const Ramp2D& x) { return {x.s_lo, x.s_hi, x.g_lo, x.g_hi}; }
  static std::string problem(const Ramp2D& x);
  static void finish_sanitize(Ramp2D& x);
  static std::vector<Handle> handles(const Ramp2D& x, double opacity);
  static Vec2 body(const Ramp2D& x, double opacity);
  static bool drag(Ramp2D& x, HandleKind kind, Vec2 d, Vec2 p, double& opacity);
  static bool contains(const Ramp2D& x, Vec2 p);
  static std::vector<ShapeOutline> outline(const Ramp2D& x, int segments);  // the rectangle and an arrow up its slope
  static Ramp2D from_drag(Vec2 a, Vec2 b);

  // f = f_s(s) f_g(g): f_s tabulated per column.
  static void prepare_rows(const Ramp2D& x, RowGrid& grid);
  template <class Add>
  static void add_row(const Ramp2D& x, const RowGrid& grid, double g, Add&& add) {
    if (g < x.g_lo || g > x.g_hi) return;
    double fg = 1.0;
    if (x.axis == RampAxis::Gradient) {
      fg = widget_math::ramp(g, x.g_lo, x.g_hi);
      if (x.descending) fg = 1.0 - fg;
    }
    if (fg > 0.0)
      for (std::size_t i = grid.columns.lo; i <= grid.columns.hi; ++i) add(i, grid.per_column[i - grid.columns.lo] * fg);
  }
};

}  // namespace tfwb
