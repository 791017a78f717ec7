#pragma once
// The optical model of DESIGN.md, in one place. Opacities are defined for a reference
// length l0; a sample of length D uses the corrected opacity alpha_D.
#include <cmath>

namespace tfwb {

// Opacity is clamped below 1 before the logarithm so that tau stays finite.
inline constexpr double kMaxOpacity = 1.0 - 1e-6;

// tau = -ln(1 - min(alpha, 1 - 1e-6)) / l0   (extinction per unit length)
inline double extinction_from_alpha(double alpha_l0, double l0) {
  const double a = alpha_l0 < 0.0 ? 0.0 : (alpha_l0 > kMaxOpacity ? kMaxOpacity : alpha_l0);
  return -std::log1p(-a) / l0;
}

// alpha_D = 1 - exp(-tau D)   (the opacity A_i of a ray segment, seed eq. 2.7, from the discretised
// volume rendering integral, eqs. 2.3-2.10; opacity correction, seed sec. 5.2, for slice spacings
// other than l0)
inline double alpha_from_extinction(double tau, double length) { return -std::expm1(-tau * length); }

// Opacity for a step of `length` from the opacity for l0.
inline double corrected_alpha(double alpha_l0, double l0, double length) {
  return alpha_from_extinction(extinction_from_alpha(alpha_l0, l0), length);
}

// Surface scalar S = 1 - (1 - g)^2 for normalized gradient magnitude g in [0, 1].
inline double surface_scalar(double g) {
  const double c = g < 0.0 ? 0.0 : (g > 1.0 ? 1.0 : g);
  return 1.0 - (1.0 - c) * (1.0 - c);
}

}  // namespace tfwb
