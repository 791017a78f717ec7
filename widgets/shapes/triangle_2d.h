#pragma once
// Triangle2D, the inverted triangle for boundaries (Kniss et al.): apex at (apex_s, 0), half
// width 0.5 * top_width * g / g_hi at gradient g, clipped to [g_lo, g_hi]; g_lo is the cut-off
// that removes the low-gradient material interiors near the apex. Across the width f falls
// linearly to 0 at the edges over softness * half width. Handles: the top corners (width and
// g_hi), the cut-off and the apex.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "widgets/shapes/shape_raster.h"
#include "widgets/shapes/shape_types.h"

namespace tfwb {

struct Triangle2D {
  double apex_s = 0.5;
  double top_width = 0.2;  // full width in s at g = g_hi
  double g_lo = 0.1;       // cut-off
  double g_hi = 1.0;
  double softness = 0.5;
  bool operator==(const Triangle2D&) const = default;
};

template <>
struct ShapeTraits<Triangle2D> {
  static constexpr const char* name = "triangle";
  static constexpr const char* label = "Triangle";
  static constexpr int dimensions = 2;

  template <class Self, class V>
  static void fields(Self& x, V& v) {
    v.number("apex_s", "apex s", x.apex_s, kUnitField);
    v.number("top_width", "top width", x.top_width, kExtentField);
    v.number("g_lo", "g cut-off", x.g_lo, kUnitField);
    v.number("g_hi", "g top", x.g_hi, FieldRange{0.0, 1.0, 0.001, 1.0});
    v.number("softness", "softness", x.softness, kUnitField);
  }
  static double value(const Triangle2D& x, double s, double g) {  // inline: the row loop's per-cell call
    if (g < x.g_lo || g > x.g_hi) return 0.0;
    const double half = 0.5 * x.top_width * g / x.g_hi;
    const double d = std::abs(s - x.apex_s);
    if (d > half) return 0.0;
    const double fall = x.softness * half;
    if (!(fall > 0.0)) return 1.0;
    return std::min(1.0, (half - d) / fall);
  }
  static DomainRect support(const Triangle2D& x);
  static std::string problem(const Triangle2D& x);
  static void finish_sanitize(Triangle2D& x);
  static std::vector<Handle> handles(const Triangle2D& x, double opacity);
  static Vec2 body(const Triangle2D& x, double) { return {x.apex_s, 0.5 * (x.g_lo + x.g_hi)}; }
  static bool drag(Triangle2D& x, HandleKind kind, Vec2 d, Vec2 p, double& opacity);
  static bool contains(const Triangle2D& x, Vec2 p);
  static std::vector<ShapeOutline> outline(const Triangle2D& x, int segments);
  static Triangle2D from_drag(Vec2 a, Vec2 b);
  static void prepare_rows(const Triangle2D&, RowGrid&) {}
  template <class Add>
  static void add_row(const Triangle2D& x, const RowGrid& grid, double g, Add&& add) {
    if (g < x.g_lo || g > x.g_hi) return;
    const double half = 0.5 * x.top_width * g / x.g_hi;
    const CellRange r = cells_of(x.apex_s - half, x.apex_s + half, grid.ns);
    for (std::size_t i = std::max(r.lo, grid.columns.lo); i <= std::min(r.hi, grid.columns.hi); ++i)
      add(i, value(x, grid.s(i), g));
  }
};

}  // namespace tfwb
