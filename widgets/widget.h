#pragma once
// Classification widgets (seed 17.3, Fig. 17.6): a shape (one of the registered ones,
// widgets/shapes/shape_registry.h, each a plain parameter struct in its own file) with the
// shape function f in [0, 1] it defines over the TF domain, and the widget's style. A widget's
// contribution at (s, g) is opacity * f, indirect * f and its colour and shading weight (see
// rasterize.h for how widgets combine). Coordinates are normalized: s in [0, 1] (value through the window),
// g in [0, 1] (gradient magnitude / g_max).
//
// 1D widgets depend on s only (in the 2D table they are constant along g); 2D widgets on (s, g).
#include <array>
#include <cstdint>
#include <string>
#include <variant>

#include "widgets/shapes/shape_registry.h"

namespace tfwb {

// (A shape is visited through its traits: visit_shape / visit_fields, shape_registry.h.)

using Rgb = std::array<double, 3>;
using WidgetId = std::uint32_t;  // 0 = "not assigned yet" (AddWidget assigns one)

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
  // What the widget shows, for people ("boundary between material 1 (s 0.02) and material 3
  // (s 0.55)"); "" when unnamed. One line of at most kMaxWidgetNameBytes (presets/README.md).
  std::string name{};
  bool operator==(const Widget&) const = default;
};
inline constexpr std::size_t kMaxWidgetNameBytes = 200;

// The shape's registered name ("gaussian1d", "box1d", "ramp1d", "gaussian", "triangle", "ramp",
// "box", ...: file formats, scripts), its label (what the GUI shows) and whether it is 1D.
const char* shape_name(const WidgetShape& shape);
const char* shape_label(const WidgetShape& shape);
bool is_1d(const WidgetShape& shape);

// f at (s, g) in [0, 1]; 1D shapes ignore g.
double shape_value(const WidgetShape& shape, double s, double g);

// The axis-aligned part of the TF domain outside which f is (below 1e-4 for a Gaussian, else
// exactly) zero, clipped to [0, 1]^2. 1D shapes span all of g.
DomainRect support(const WidgetShape& shape);

// Brings a widget into the valid parameter range: positions and colours to [0, 1], extents to
// at least kMinWidgetExtent, lo <= hi (swapped), g_hi > 0. Throws std::invalid_argument
// naming the parameter when one is not finite.
Widget sanitized(const Widget& widget);

// "" when every parameter is finite and inside the range sanitized() would keep it in, else a
// sentence naming the first parameter that is not (for loaders that want to reject, not fix).
std::string widget_problem(const Widget& widget);

}  // namespace tfwb
