#pragma once
// Internal to pre-integration: the slab of ONE TF bin (node m to node m+1) at any length,
// which the Exact and Approximate methods compose. Not part of the renderer's API.
//
// Inside a bin, w in [0, 1] runs from node m to node m+1 and alpha(w) = a0 + (a1 - a0) w is
// linear, so with psi'(w) = -ln(1 - min(alpha(w), 1 - 1e-6)) (extinction times l0) and the
// normalized optical depth phi(w) = psi(w) / psi(1), a traversal of length L has the total
// depth z = L psi(1) / l0 and (substituting t = 1 - exp(-z phi), integrating by parts)
//   A = 1 - e^-z,   C_forward = c0 A + (c1 - c0) R_f,   C_backward = c1 A + (c0 - c1) R_b,
//   R_f = int_0^1 (e^{-z phi} - e^-z) dw = e^-z sum_n z^n/n! int (1 - phi)^n dw,
//   R_b = int_0^1 (e^{-z (1 - phi)} - e^-z) dw = e^-z sum_n z^n/n! int phi^n dw,
// with 0 <= R <= A: the colour is a convex blend of the node colours weighted by where the
// light is absorbed. The moments int phi^n are computed once per bin (graded Gauss-Legendre),
// so a slab costs one exp and a degree-20 polynomial when z <= kThinDepth; thicker slabs sum
// e^{-z phi_q} over the bin's quadrature rule.
#include <array>
#include <cstddef>
#include <vector>

#include "classify/tf/tf_table.h"

namespace tfwb::preint {

inline constexpr int kSeriesTerms = 20;     // z^1 .. z^20
inline constexpr double kThinDepth = 2.0;   // series truncation error <= 2^21/21! = 4e-14

// Mean of -ln(1 - a) over a in [aa, ab] (either order), both in [0, 1 - 1e-6]. Exact for
// aa == ab (-log1p(-aa)), accurate to a few ulp elsewhere (midpoint series when narrow).
double mean_neg_log1m(double aa, double ab);

// One channel's opacity inside a bin and the extinction it implies (clamp included).
class OpacityRamp {
 public:
  OpacityRamp(double a0, double a1);  // node opacities, in [0, 1]
  bool constant() const { return constant_; }
  double alpha(double w) const;       // min(a0 + (a1 - a0) w, 1 - 1e-6)
  // int_wa^wb -ln(1 - alpha(w)) dw for 0 <= wa <= wb <= 1.
  double depth(double wa, double wb) const;
  double total() const { return total_; }  // depth(0, 1)
  // The interval [lo, hi] where alpha is below the clamp (the rest has constant extinction).
  double unclamped_lo() const { return u0_; }
  double unclamped_hi() const { return u1_; }
  double slope() const { return a1_ - a0_; }

 private:
  double a0_, a1_, u0_ = 0.0, u1_ = 1.0, tau_clamp_, tau_const_ = 0.0, total_ = 0.0;
  bool constant_ = false;
};

// int_wa^wb psi'(w) dw and int_wa^wb w psi'(w) dw of one bin (0 <= wa <= wb <= 1): its optical
// depth there (times l0) and the first moment, in closed form on the pieces below and at the clamp.
struct DepthMoments {
  double depth = 0.0, first = 0.0;
};
DepthMoments depth_moments(const OpacityRamp& ramp, double wa, double wb);
// int_0^1 t psi'(t) dt where alpha runs linearly from aa to ab (both at most 1 - 1e-6) and
// m0 = mean_neg_log1m(aa, ab).
double first_moment(double aa, double ab, double m0);

struct RuleNode {
  double weight, phi, phi_bar;  // phi_bar = 1 - phi, computed from the far end
};

// Everything about bin m that does not depend on the slab length.
struct BinSlab {
  double tau = 0.0;                             // mean extinction psi(1) / l0
  bool constant = true;                         // alpha constant over the bin: phi(w) = w
  std::array<double, kSeriesTerms> fwd{};       // int (1 - phi)^n dw / n!, n = 1..20
  std::array<double, kSeriesTerms> bwd{};       // int phi^n dw / n!
  std::array<double, 3> c0{}, c1{};             // node colours
  std::array<double, 3> tau_indirect{};         // mean extinction of the indirect channels
  struct ThickRule {
    double z_limit;               // for slabs of depth z <= z_limit (and above the previous limit)
    std::vector<RuleNode> rule;   // ascending phi
  };
  std::vector<ThickRule> thick;   // only for bins that can be thicker than kThinDepth
};

// Bins 0..N-2 of `tf` for slabs no longer than max_length (parallel; deterministic).
std::vector<BinSlab> make_bin_slabs(const TfTable1D& tf, double max_length);
// Only bins lo .. hi (of N-1); the others are left default (transparent), for callers that read
// only these.
std::vector<BinSlab> make_bin_slabs(const TfTable1D& tf, double max_length, std::size_t lo, std::size_t hi);
BinSlab make_bin_slab(const TfSample& front, const TfSample& back, double l0, double max_length);

// The slab of one bin at length L: transmittance, opacity and the back-node colour weights.
struct SlabWeights {
  double transmittance = 1.0, alpha = 0.0, r_forward = 0.0, r_backward = 0.0;
};
SlabWeights slab_weights(const BinSlab& bin, double length);

}  // namespace tfwb::preint
