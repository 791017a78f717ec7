#pragma once
// Classification widgets (seed 17.3, Fig. 17.6): plain parameter structs, one per shape, and
// the shape function f in [0, 1] each defines over the TF domain. A widget's contribution at
// (s, g) is opacity * f, indirect * f and its colour and shading weight (see rasterize.h for
// how widgets combine). Coordinates are normalized: s in [0, 1] (value through the window),
// g in [0, 1] (gradient magnitude / g_max).
//
// 1D widgets depend on s only (in the 2D table they are constant along g); 2D widgets on (s, g).
#include <array>
#include <cstdint>
#include <string>
#include <variant>

namespace tfwb {

// Visits a shape variant with one lambda per alternative: std::visit(Overloaded{...}, shape).
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

using Rgb = std::array<double, 3>;
using WidgetId = std::uint32_t;  // 0 = "not assigned yet" (AddWidget assigns one)

// A point in an editor's domain: x = s; y = g in the (s, g) editor, opacity in the 1D (s, alpha) editor.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  bool operator==(const Vec2&) const = default;
};

// Smallest radius / width / extent the editing model keeps, so that no shape degenerates.
inline constexpr double kMinWidgetExtent = 1e-3;

// ---- 1D shapes (over s) --------------------------------------------------------------------
struct Gaussian1D {  // f = exp(-((s - center) / radius)^2): f = 1/e at |s - center| = radius
  double center = 0.5;
  double radius = 0.05;
  bool operator==(const Gaussian1D&) const = default;
};
struct Box1D {  // f = 1 on [lo, hi], falling linearly to 0 at the edges over softness * half width
  double lo = 0.4;
  double hi = 0.6;
  double softness = 0.0;  // in [0, 1]: 0 hard edges, 1 a tent
  bool operator==(const Box1D&) const = default;
};
struct Ramp1D {  // f = 0 up to `start`, linear to 1 at `end`, 1 beyond; start > end ramps down
  double start = 0.4;
  double end = 0.6;
  bool operator==(const Ramp1D&) const = default;
};

// ---- 2D shapes (over (s, g)) ---------------------------------------------------------------
struct Gaussian2D {  // ellipsoid: f = exp(-(u^2 + v^2)), (u, v) = R(-rotation) (p - center) / radii
  double center_s = 0.5;
  double center_g = 0.5;
  double radius_s = 0.05;  // f = 1/e on the ellipse with these semi-axes
  double radius_g = 0.1;
  double rotation_rad = 0.0;  // counter-clockwise angle of the s semi-axis, in (s, g) units
  bool operator==(const Gaussian2D&) const = default;
};
// Inverted triangle for boundaries (Kniss et al.): apex at (apex_s, 0), half width
// 0.5 * top_width * g / g_hi at gradient g, clipped to [g_lo, g_hi]; g_lo is the cut-off that
// removes the low-gradient material interiors near the apex. Across the width f falls
// linearly to 0 at the edges over softness * half width.
struct Triangle2D {
  double apex_s = 0.5;
  double top_width = 0.2;  // full width in s at g = g_hi
  double g_lo = 0.1;       // cut-off
  double g_hi = 1.0;
  double softness = 0.5;
  bool operator==(const Triangle2D&) const = default;
};
enum class RampAxis { value, gradient };
// Linear ramp inside a rectangle: f rises from 0 at the low side to 1 at the high side along
// `axis` (the other way when `descending`), 0 outside the rectangle.
struct Ramp2D {
  double s_lo = 0.0, s_hi = 1.0;
  double g_lo = 0.0, g_hi = 1.0;
  RampAxis axis = RampAxis::gradient;
  bool descending = false;
  bool operator==(const Ramp2D&) const = default;
};
// Box with soft edges: f = f_s * f_g, each 1 inside and falling linearly to 0 at its edges over
// softness * half extent (0: hard edges, f = 1 on the closed rectangle).
struct Box2D {
  double s_lo = 0.4, s_hi = 0.6;
  double g_lo = 0.2, g_hi = 0.6;
  double softness = 0.2;
  bool operator==(const Box2D&) const = default;
};

using WidgetShape = std::variant<Gaussian1D, Box1D, Ramp1D, Gaussian2D, Triangle2D, Ramp2D, Box2D>;

// Optical properties every widget carries (DESIGN.md's TF channels).
struct WidgetStyle {
  Rgb color{1.0, 1.0, 1.0};  // reflective colour, non-associated RGB in [0, 1]
  double opacity = 0.5;      // peak opacity for l0 (where f = 1)
  Rgb indirect{0.25, 0.25, 0.25};  // peak indirect attenuation; the transport colour is 1 - indirect
  double shading = 1.0;      // shading weight in [0, 1]
  bool use_color_map = false;  // colour taken from the document's 1D colour channel at s, not `color`
  bool operator==(const WidgetStyle&) const = default;
};

struct Widget {
  WidgetId id = 0;
  WidgetShape shape;
  WidgetStyle style;
  bool operator==(const Widget&) const = default;
};

// Stable names of the shape kinds ("gaussian1d", "box1d", "ramp1d", "gaussian", "triangle",
// "ramp", "box"), e.g. for file formats and the GUI.
const char* shape_name(const WidgetShape& shape);
bool is_1d(const WidgetShape& shape);

// f at (s, g) in [0, 1]; 1D shapes ignore g.
double shape_value(const WidgetShape& shape, double s, double g);

// The axis-aligned part of the TF domain outside which f is (below 1e-4 for a Gaussian, else
// exactly) zero, clipped to [0, 1]^2. 1D shapes span all of g.
struct DomainRect {
  double s_lo = 0.0, s_hi = 1.0, g_lo = 0.0, g_hi = 1.0;
};
DomainRect support(const WidgetShape& shape);

// Brings a widget into the valid parameter range: positions and colours to [0, 1], extents to
// at least kMinWidgetExtent, lo <= hi (swapped), g_hi > 0. Throws std::invalid_argument
// naming the parameter when one is not finite.
Widget sanitized(const Widget& widget);

// "" when every parameter is finite and inside the range sanitized() would keep it in, else a
// sentence naming the first parameter that is not (for loaders that want to reject, not fix).
std::string widget_problem(const Widget& widget);

}  // namespace tfwb
