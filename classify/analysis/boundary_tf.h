#pragma once
// Opacity for boundaries, from the first and second derivatives along the gradient
// (Kindlmann and Durkin 1998, "Semi-automatic generation of transfer functions for direct
// volume rendering"), read off the histogram volume (derivative_histograms.h).
//
// The model: across a boundary between values v1 < v2 blurred by a Gaussian of sigma (mm), with
// x the signed distance from the boundary (mm, growing toward v2),
//   f(x)   = v1 + (v2 - v1) Phi(x / sigma)                 Phi: the normal CDF (an erf step)
//   f'(x)  = g_peak exp(-x^2 / (2 sigma^2)),  g_peak = (v2 - v1) / (sigma sqrt(2 pi))
//   f''(x) = -x / sigma^2 f'(x)
// so x = -sigma^2 f'' / f': every voxel knows its distance from the boundary it lies on. f'' has
// its extremes at x = -+sigma, f''(-+sigma) = +-g_peak / (sigma sqrt(e)), hence
//   sigma = 2 g_peak / (sqrt(e) (f''_max - f''_min)).
// In the TF domain the histogram volume gives, per value bin v, the mean |grad f| g(v) and the
// mean f'' h(v), and per (value, g) bin the mean f'' h(v, g). Then
//   sigma   = 2 max_v g(v) / (sqrt(e) (max_v h(v) - min_v h(v)))   (over the bins with enough voxels)
//   p(v)    = -sigma^2 h(v) / g(v)                                  (1D)
//   p(v, g) = -sigma^2 h(v, g) / g,  g the bin's middle |grad f|    (2D)
// p is undefined (no boundary: opacity 0) where a bin is empty or its g is at most the gradient
// threshold, a fraction of max_v g(v) that keeps homogeneous regions, whose h / g is noise, out.
// The boundary values are where p(v) crosses 0 from below (h from + to -), linearly
// interpolated between the middles of consecutive value bins where p is defined (bins between
// them may be empty: a sampled boundary does not reach every value bin).
//
// The emphasis b(p) says how much opacity a position gets: a tent of the given height (opacity
// for l0), its base `width` mm wide, centred `offset` mm from the boundary (offset > 0: toward
// the higher values, < 0: toward the lower):
//   b(p) = height max(0, 1 - |p - offset| / (width / 2)),  alpha(v) = b(p(v)), alpha(v, g) = b(p(v, g)).
#include <cstddef>
#include <string>
#include <vector>

#include "classify/analysis/derivative_histograms.h"

namespace tfwb {

inline constexpr double kDefaultGradientThresholdFraction = 0.05;
// A value bin enters sigma and p(v) only with at least this fraction of the binned voxels.
inline constexpr double kMinBoundaryBinFraction = 1e-5;

struct BoundaryEmphasis {
  double width_mm = 1.0;   // > 0
  double height = 0.1;     // in (0, 1]
  double offset_mm = 0.0;  // finite
};
// "" when the emphasis is usable, else a sentence naming the bad parameter.
std::string emphasis_problem(const BoundaryEmphasis& emphasis);
// b(p); 0 for an undefined (NaN) p.
double boundary_emphasis(const BoundaryEmphasis& emphasis, double p);

// The 1D form, per value bin.
struct BoundaryProfile {
  ValueWindow window;
  std::vector<double> value;                   // the bin's middle value
  std::vector<double> count;                   // voxels binned
  std::vector<double> mean_gradient;           // g(v), |grad f| per mm; NaN where empty
  std::vector<double> mean_second_derivative;  // h(v), per mm^2; NaN where empty
  std::vector<double> position;                // p(v) in mm; NaN where undefined
  double sigma_mm = 0.0;
  double gradient_threshold = 0.0;  // |grad f| per mm
  std::vector<double> boundary_values;  // ascending
};

// Throws Error(source, "", ...) when the histogram volume shows no boundary (no gradient, or no
// variation of f''), since then sigma is undefined.
BoundaryProfile boundary_profile(const HistogramVolume& histogram, const std::string& source,
                                 double gradient_threshold_fraction = kDefaultGradientThresholdFraction);

// The 2D form: p(v, g) per (value bin, g bin), value bin fastest; NaN where undefined. Uses the
// profile's sigma and gradient threshold.
struct BoundaryPositions2D {
  std::size_t value_bins = 0, gradient_bins = 0;
  std::vector<double> position;
  std::vector<double> count;  // voxels per (value bin, g bin)
};
BoundaryPositions2D boundary_positions_2d(const HistogramVolume& histogram, const BoundaryProfile& profile);

// The 2D form's boundary values: in each g bin where p is defined, where p(v, g) crosses 0 from
// below along v (interpolated as in the 1D form), weighted by the voxels of the two bins around
// it; crossings closer than `merge_fraction` of the value window are merged into their weighted
// mean, ascending. Unlike p(v), which averages every boundary that passes through a value, p(v, g)
// keeps apart boundaries that share values at different gradients: the phantom's tissue/vessel
// boundary (170 HU, a step of 260) lies inside its tissue/bone transition (40 to 1000), where
// the 1D form sees only the larger step. `voxels`: the support of each, to tell boundaries from
// noise (a few voxels).
struct BoundaryCrossing {
  double value = 0.0;
  double voxels = 0.0;
};
std::vector<BoundaryCrossing> boundary_crossings_2d(const BoundaryPositions2D& positions, const BoundaryProfile& profile,
                                                    double merge_fraction = 0.01);

// Opacity at TF nodes: node i of n at s = i / (n - 1) (tf_table.h), from the bins' b(p) linearly
// interpolated between bin middles (clamped at the ends). Throws std::invalid_argument for fewer
// than 2 nodes or an emphasis with a problem.
std::vector<float> boundary_opacity_1d(const BoundaryProfile& profile, const BoundaryEmphasis& emphasis,
                                       std::size_t nodes);
// Nodes (s_i, g_j) = (i / (ns - 1), j / (ng - 1)), value index fastest, bilinear between bins.
std::vector<float> boundary_opacity_2d(const BoundaryPositions2D& positions, const BoundaryEmphasis& emphasis,
                                       std::size_t value_nodes, std::size_t gradient_nodes);

}  // namespace tfwb
