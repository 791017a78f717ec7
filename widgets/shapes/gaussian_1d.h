#pragma once
// Gaussian1D: a bell over s, f = exp(-((s - center) / radius)^2), f = 1/e at |s - center| =
// radius (cut to 0 below 1e-4). Handles: its peak (centre and opacity) and its width.
#include <string>
#include <vector>

#include "widgets/shapes/shape_types.h"

namespace tfwb {

struct Gaussian1D {
  double center = 0.5;
  double radius = 0.05;
  bool operator==(const Gaussian1D&) const = default;
};

template <>
struct ShapeTraits<Gaussian1D> {
  static constexpr const char* name = "gaussian1d";
  static constexpr const char* label = "Gaussian";
  static constexpr int dimensions = 1;

  template <class Self, class V>
  static void fields(Self& x, V& v) {
    v.number("center", "centre", x.center, kUnitField);
    v.number("radius", "radius", x.radius, kExtentField);
  }
  static double value(const Gaussian1D& x, double s, double g);
  static DomainRect support(const Gaussian1D& x);
  static std::string problem(const Gaussian1D&) { return {}; }
  static void finish_sanitize(Gaussian1D&) {}
  static std::vector<Handle> handles(const Gaussian1D& x, double opacity);
  static Vec2 body(const Gaussian1D& x, double opacity) { return {x.center, 0.5 * opacity}; }
  static bool drag(Gaussian1D& x, HandleKind kind, Vec2 d, Vec2 p, double& opacity);
};

}  // namespace tfwb
