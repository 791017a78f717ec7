#pragma once
// Box1D: f = 1 on [lo, hi] of s, falling linearly to 0 at the edges over softness * half width.
// Handles: both edges (at half height) and the opacity at its top centre.
#include <string>
#include <vector>

#include "widgets/shapes/shape_types.h"

namespace tfwb {

struct Box1D {
  double lo = 0.45;
  double hi = 0.55;
  double softness = 0.2;  // in [0, 1]: 0 hard edges, 1 a tent
  bool operator==(const Box1D&) const = default;
};

template <>
struct ShapeTraits<Box1D> {
  static constexpr const char* name = "box1d";
  static constexpr const char* label = "Box";
  static constexpr int dimensions = 1;

  template <class Self, class V>
  static void fields(Self& x, V& v) {
    v.number("lo", "lo", x.lo, kUnitField);
    v.number("hi", "hi", x.hi, kUnitField);
    v.number("softness", "softness", x.softness, kUnitField);
  }
  static double value(const Box1D& x, double s, double g);
  static DomainRect support(const Box1D& x) { return {x.lo, x.hi, 0.0, 1.0}; }
  static std::string problem(const Box1D& x);
  static void finish_sanitize(Box1D& x);
  static std::vector<Handle> handles(const Box1D& x, double opacity);
  static Vec2 body(const Box1D& x, double opacity) { return {0.5 * (x.lo + x.hi), 0.5 * opacity}; }
  static bool drag(Box1D& x, HandleKind kind, Vec2 d, Vec2 p, double& opacity);
};

}  // namespace tfwb
