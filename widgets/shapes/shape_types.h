#pragma once
// The vocabulary every shape's own file (widgets/shapes/<shape>.h) speaks: points of the TF
// domain, the support rectangle, handles, outlines, parameter ranges, and ShapeTraits, the
// template each shape specializes with everything the rest of tfwb knows of it. The registry
// (shape_registry.h) lists the shapes; a shape whose traits lack a piece does not compile.
#include <array>
#include <limits>
#include <string>
#include <vector>

namespace tfwb {

// A point in an editor's domain: x = s; y = g in the (s, g) editor, opacity in the 1D (s, alpha) editor.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Vec2&) const = default;
};

// Smallest radius / width / extent the editing model keeps, so that no shape degenerates.
inline constexpr double kMinWidgetExtent = 1e-3;

// The axis-aligned part of the TF domain outside which f is (below 1e-4 for a Gaussian, else
// exactly) zero. 1D shapes span all of g.
struct DomainRect {
  double s_lo = 0.0, s_hi = 1.0, g_lo = 0.0, g_hi = 1.0;
};

enum class HandleKind {
  Body,       // anywhere on the widget: drag moves it
  Center,     // Gaussian / ellipse centre (1D: also its peak opacity)
  Width,      // 1D Gaussian: radius, at (center + radius, opacity / e)
  RadiusS,   // 2D Gaussian / ellipse semi-axes, at centre + radius along the rotated axes
  RadiusG,
  Rotation,   // 2D Gaussian / ellipse: on the ellipse at 45 degrees between the axes
  Opacity,    // peak opacity: 1D box top centre; 2D widgets a vertical slider beside the centre
  Apex,       // triangle apex (apex_s, 0)
  TopLeft,   // triangle top corners: top width and g_hi
  TopRight,
  Cutoff,     // triangle cut-off line centre (apex_s, g_lo)
  EdgeSLo,  // box / ramp edge midpoints (1D box: its edges at half height)
  EdgeSHi,
  EdgeGLo,
  EdgeGHi,
  CornerLoLo,  // box / ramp corners (s_lo, g_lo), (s_hi, g_lo), (s_lo, g_hi), (s_hi, g_hi)
  CornerHiLo,
  CornerLoHi,
  CornerHiHi,
  RampStart,  // 1D ramp: (start, 0) and (end, opacity)
  RampEnd,
};

struct Handle {
  HandleKind kind;
  Vec2 position;
};

// What an editor draws of a widget: a polyline in domain coordinates.
struct ShapeOutline {
  std::vector<Vec2> points;
  bool closed = false;
  bool faint = false;  // construction lines (the triangle's apex lines, the ramp's arrow)
};

// A numeric parameter's valid range (what loaders accept and sanitized() clamps to) and the
// range the inspector's slider offers.
struct FieldRange {
  double lo, hi;
  double slider_lo, slider_hi;
};
inline constexpr FieldRange kUnitField{0.0, 1.0, 0.0, 1.0};                        // positions, softness
inline constexpr FieldRange kExtentField{kMinWidgetExtent, 2.0, 0.001, 1.0};       // radii, widths
inline constexpr FieldRange kAngleField{-std::numeric_limits<double>::infinity(),  // any finite angle
                                        std::numeric_limits<double>::infinity(), -3.1416, 3.1416};

// A shape's parameters are listed by ShapeTraits<T>::fields(x, v), which calls, in file order,
//   v.number(key, label, double& value, FieldRange)
//   v.flag(key, label, bool& value)
//   v.choice(key, label, Enum& value, std::array<const char*, N> names)   (Enum's values 0..N-1)
// with `key` the preset's JSON name (also the name in validation messages) and `label` the
// inspector's. x may be const (then so are the references).
//
// ShapeTraits<T> holds (see gaussian_2d.h for a complete 2D shape, gaussian_1d.h for a 1D one):
//   name, label, dimensions (1 or 2)
//   value(x, s, g), support(x), fields(x, v), problem(x), finish_sanitize(x)
//   handles(x, opacity), body(x, opacity), drag(x, kind, delta, pointer, opacity)
//   2D only: contains(x, p), outline(x, segments), from_drag(a, b), prepare_rows(x, grid),
//            add_row(x, grid, g, add)
// T's default member values are the shape's one default (the GUI's "add" uses T{}).
template <class T>
struct ShapeTraits;

}  // namespace tfwb
