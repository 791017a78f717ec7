#pragma once
// Ramp1D: f = 0 up to `start`, linear to 1 at `end`, 1 beyond; start > end ramps down.
// Handles: (start, 0) and (end, opacity).
#include <string>
#include <vector>

#include "widgets/shapes/shape_types.h"

namespace tfwb {

struct Ramp1D {
  double start = 0.45;
  double end = 0.55;
  bool operator==(const Ramp1D&) const = default;
};

template <>
struct ShapeTraits<Ramp1D> {
  static constexpr const char* name = "ramp1d";
  static constexpr const char* label = "Ramp";
  static constexpr int dimensions = 1;

  template <class Self, class V>
  static void fields(Self& x, V& v) {
    v.number("start", "start", x.start, kUnitField);
    v.number("end", "end", x.end, kUnitField);
  }
  static double value(const Ramp1D& x, double s, double g);
  static DomainRect support(const Ramp1D& x);
  static std::string problem(const Ramp1D&) { return {}; }
  static void finish_sanitize(Ramp1D&) {}
  static std::vector<Handle> handles(const Ramp1D& x, double opacity);
  static Vec2 body(const Ramp1D& x, double opacity) { return {0.5 * (x.start + x.end), 0.5 * opacity}; }
  static bool drag(Ramp1D& x, HandleKind kind, Vec2 d, Vec2 p, double& opacity);
};

}  // namespace tfwb
