#pragma once
// Adaptive emission-absorption quadrature along one ray of the CPU reference (docs/rendering.md
// "The reference integrator"). The ray is cut at the planes of voxel centres (the field is smooth
// inside a cell) and into segments; each segment is integrated by Simpson's rule on two panels
// (ends, quarter points, midpoint): the optical depth to each point from the quadratic through
// its panel, the emission tau c exp(-depth) likewise, composited front to back (C += T E,
// T *= 1 - alpha, seed eqs. 2.12-2.13). Its error is estimated against one panel over the whole
// segment (|two - one| / 15: Simpson's error falls 16x per halving) or, where larger, bounded by
// what the samples cannot see: the TF is piecewise linear in s, and a slope jump J of tau (or
// tau c) inside a segment of length h over which s spans ds makes a sampled rule err by up to
// h J ds / 8, however narrow the TF's feature (a one-node spike). The segment whose estimate,
// times the transmittance in front of it, is largest is bisected (its halves' midpoints are
// already sampled) until the ray's estimates sum to at most the tolerance, a segment reaches the
// minimum length, or the ray its segment limit. A TF's curvature between its nodes (a smooth
// peak drawn on many nodes) is bounded and reported, not refined (node_bias in the source).
#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <utility>
#include <vector>

#include "classify/tf/tf_table.h"
#include "classify/volume.h"

namespace tfwb {

// The optics at one point of a ray: emission (non-associated colour after shading and light),
// extinction per mm, and the scalar s that the TF was looked up at.
struct RaySample {
  glm::dvec3 color{0.0};
  double tau = 0.0;
  double s = 0.0;
};

// The slope jumps of a TF's extinction and emission (tau c) at its nodes, summed over s ranges:
// all of them (the curvature of the TF, drawn on its nodes) and the isolated ones (a one-node
// spike, a corner: what no smooth curve explains).
class TfSlopeJumps {
 public:
  TfSlopeJumps() = default;  // no TF (pre-classified field): no jumps
  TfSlopeJumps(const TfTable1D& tf);
  TfSlopeJumps(const TfTable2D& tf);  // the largest jumps over the gradient rows, per value node
  static TfSlopeJumps of(const TfTable1D* tf_1d, const TfTable2D* tf_2d) { return tf_2d ? TfSlopeJumps(*tf_2d) : TfSlopeJumps(*tf_1d); }
  // The sum of |slope jump| (per mm per unit s) over the nodes s_i in [lo, hi]: all, isolated.
  double all_in(double lo, double hi) const { return sum(all_, lo, hi); }
  double isolated_in(double lo, double hi) const { return sum(isolated_, lo, hi); }
  bool empty() const { return all_.empty(); }
  double nodes_in(double lo, double hi) const;  // how many nodes s_i lie in [lo, hi]
  double nodes_minus_1() const { return nodes_minus_1_; }

 private:
  void build(std::size_t nodes, const std::vector<double>& all, const std::vector<double>& isolated);
  double sum(const std::vector<double>& prefix, double lo, double hi) const;
  // prefix[i + 1] = sum of |jump| / node spacing over nodes 0..i
  std::vector<double> all_, isolated_;
  double nodes_minus_1_ = 1.0;
};

struct AdaptiveRayLimits {
  double tolerance = 1e-6;      // on the sum of the segments' estimates (premultiplied colour and opacity)
  double min_length_mm = 0.0;   // no segment is bisected below twice this
  std::size_t max_segments = 1u << 16;
};

struct AdaptiveRayResult {
  glm::dvec3 color{0.0};  // premultiplied
  double transmittance = 1.0;
  double error_estimate = 0.0;
  std::size_t segments = 0;
};

using RaySampleAt = std::function<RaySample(double)>;  // the optics at ray parameter t (mm)

// The ray parameters in (t0, t1) where origin + t dir crosses a plane of voxel centres of a grid
// of `dims` (box centred at the origin), sorted, between t0 and t1: where the trilinear field's
// derivative jumps (and the cubic filters' pieces meet), which no smooth rule should straddle.
std::vector<double> cell_breaks(const Dims& dims, const glm::dvec3& spacing_mm, const glm::dvec3& origin,
                                const glm::dvec3& dir, double t0, double t1);

// Integrates the ray from breaks.front() to breaks.back(), each piece between two breaks cut into
// equal starting segments of at most max_length_mm.
AdaptiveRayResult integrate_adaptive(const RaySampleAt& sample, const TfSlopeJumps& jumps, std::span<const double> breaks,
                                     double max_length_mm, const AdaptiveRayLimits& limits);

// The largest and RMS of the per-pixel estimates, and the mean sub-step count over the pixels
// whose count is not 0 (whose rays meet the box).
void summarize_pixel_errors(std::span<const float> errors, std::span<const std::size_t> segments, double& max_error,
                            double& rms_error, double& mean_segments);

// A shadow ray's midpoint sub-steps over `length`: `count` equal ones of at most max_step, or
// (anchored) steps of max_step from the far end, the first the remainder (possibly empty), so that
// the light is continuous in the ray's start, as adaptive eye rays need.
struct ShadowSteps {
  std::size_t count = 0;
  double h = 0.0, first = 0.0;
  bool anchored = false;
  ShadowSteps(double length, double max_step, bool anchor) : anchored(anchor) {
    const double full = std::floor(length / max_step);
    count = anchored ? static_cast<std::size_t>(full) + 1 : static_cast<std::size_t>(std::ceil(length / max_step));
    h = anchored ? max_step : count > 0 ? length / static_cast<double>(count) : 0.0;
    first = anchored ? length - full * max_step : h;
  }
  // Step i's start (from the ray's start) and length.
  std::pair<double, double> step(std::size_t i) const {
    if (!anchored) return {static_cast<double>(i) * h, h};
    return i == 0 ? std::pair{0.0, first} : std::pair{first + static_cast<double>(i - 1) * h, h};
  }
};

}  // namespace tfwb
