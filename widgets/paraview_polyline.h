#pragma once
// The piecewise-linear functions that ParaView presets are exchanged through: sampling a curve
// within a tolerance, evaluating, simplifying, and placing one onto tfwb's control points over
// a value window. Used by the paraview_preset*.cpp files only.
#include <algorithm>
#include <cmath>
#include <vector>

#include "classify/volume.h"
#include "widgets/control_points.h"
#include "widgets/widget.h"

namespace tfwb::paraview_detail {

// A piecewise-linear function as (position, value) samples, positions non-decreasing; scalar
// functions keep their number in v[0].
struct Sample {
  double x = 0.0;
  Rgb v{0.0, 0.0, 0.0};
};
using Polyline = std::vector<Sample>;

inline Rgb lerp(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}
inline double max_difference(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}
inline Rgb grey(double v) { return {v, v, v}; }

// Appends samples of f on (a, b] so that the polyline through them stays within `tolerance` of f:
// bisects while f deviates from the chord by more than half the tolerance at any of 16 probes
// (the other half is margin for between the probes), down to 2^-16 of the segment.
template <class F>
void append_refined(const F& f, double a, const Rgb& fa, double b, const Rgb& fb, double tolerance, Polyline& out,
                    int depth = 16) {
  constexpr int kProbes = 16;
  double worst = 0.0;
  for (int k = 1; k < kProbes && worst <= 0.5 * tolerance; ++k) {
    const double t = double(k) / kProbes;
    worst = std::max(worst, max_difference(f(a + t * (b - a)), lerp(fa, fb, t)));
  }
  if (worst <= 0.5 * tolerance || depth == 0) {
    out.push_back({b, fb});
    return;
  }
  const double m = 0.5 * (a + b);
  const Rgb fm = f(m);
  append_refined(f, a, fa, m, fm, tolerance, out, depth - 1);
  append_refined(f, m, fm, b, fb, tolerance, out, depth - 1);
}

// Value of a polyline at x; beyond its ends constant; at a step (equal positions) the later wins,
// like tfwb's channels.
Rgb value_at(const Polyline& p, double x);

// The polyline (positions in data units) as control points over the window: s = (x - lo) / (hi -
// lo), cut at s = 0 and 1 where it reaches beyond them.
std::vector<ControlPoint> to_control_points(const Polyline& data, const ValueWindow& w, bool scalar);

// Drops samples while the polyline without them stays within `tolerance` of every dropped one.
Polyline simplified(const Polyline& p, double tolerance);

}  // namespace tfwb::paraview_detail
