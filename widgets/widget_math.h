#pragma once
// The profiles behind the shapes' functions (widgets/shapes/), shared by their values and the
// rasterizer's row loops (which evaluate the same formulas). Internal to the widgets layer.
#include <algorithm>
#include <cmath>

namespace tfwb::widget_math {

// A Gaussian is cut to zero where it falls below 1e-4: beyond sqrt(ln 1e4) = 3.03 radii.
inline constexpr double kGaussianCutoff = 1e-4;
inline const double kGaussianCutoffRadius = std::sqrt(-std::log(kGaussianCutoff));
inline const double kGaussianCutoffDistance2 = -std::log(kGaussianCutoff);

// exp(-d2) for the squared normalized distance d2, 0 beyond the cut-off.
inline double gaussian_profile(double d2) { return d2 > kGaussianCutoffDistance2 ? 0.0 : std::exp(-d2); }

// 0 at or below `from`, 1 at or beyond `to`, linear in between; from > to ramps down.
// from == to: a step at that value (1 from there on).
inline double ramp(double x, double from, double to) {
  if (from == to) return x >= from ? 1.0 : 0.0;
  return std::clamp((x - from) / (to - from), 0.0, 1.0);
}

// 1 on [lo, hi], falling linearly to 0 at lo and hi over softness * (hi - lo) / 2 inside the
// interval; 0 outside. softness = 0: the closed interval's indicator.
inline double soft_interval(double x, double lo, double hi, double softness) {
  if (x < lo || x > hi) return 0.0;
  const double fall = softness * 0.5 * (hi - lo);
  if (!(fall > 0.0)) return 1.0;
  return std::min(1.0, std::min(x - lo, hi - x) / fall);
}

// (u, v) = R(-rotation) (p - center) / radii, so that u^2 + v^2 = 1 on the ellipse with those
// semi-axes.
struct EllipseFrame {
  double cs, sg;    // centre
  double us, ug;    // d u / d s, d u / d g
  double vs, vg;    // d v / d s, d v / d g
  double u(double s, double g) const { return us * (s - cs) + ug * (g - sg); }
  double v(double s, double g) const { return vs * (s - cs) + vg * (g - sg); }
  double distance2(double s, double g) const {
    const double a = u(s, g), b = v(s, g);
    return a * a + b * b;
  }
};
// For any shape with center_s, center_g, radius_s, radius_g and rotation_rad.
template <class E>
EllipseFrame ellipse_frame(const E& w) {
  const double c = std::cos(w.rotation_rad), sn = std::sin(w.rotation_rad);
  return {w.center_s, w.center_g, c / w.radius_s, sn / w.radius_s, -sn / w.radius_g, c / w.radius_g};
}

}  // namespace tfwb::widget_math
