#include "render/reference/adaptive_ray.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <utility>

#include "classify/tf/optical_model.h"

namespace tfwb {
namespace {

// Per node i of one row of a TF (0 < i < n - 1): the part of the second difference of tau and of
// tau c along s that a smooth curvature does not explain (its second difference minus the mean
// of its neighbours'), where it is a large part of the curvature nearby: what a sampled rule
// cannot see (a one-node spike, a corner), not a smooth peak drawn on many nodes. Differences
// within float rounding of the entries are not counted.
struct NodeJumps {
  std::vector<double> all, isolated;
};
template <class Entry>
NodeJumps node_jumps(const Entry& entry, std::size_t n, double l0) {
  std::vector<std::array<double, 4>> d2(n, std::array<double, 4>{}), noise(n, std::array<double, 4>{});
  for (std::size_t i = 1; i + 1 < n; ++i)
    for (int k = -1; k <= 1; ++k) {
      const TfSample& e = entry(i + k);
      const double tau = extinction_from_alpha(e.alpha, l0);
      for (int c = 0; c < 4; ++c) {
        const double v = c == 3 ? tau : tau * e.color[c];
        d2[i][c] += (k == 0 ? -2.0 : 1.0) * v;
        noise[i][c] = std::max(noise[i][c], 1e-5 * std::abs(v));
      }
    }
  NodeJumps out{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  for (std::size_t i = 1; i + 1 < n; ++i) {
    double emission = 0.0, absorption = 0.0, all_emission = 0.0;
    for (int c = 0; c < 4; ++c) {
      const double r = std::abs(d2[i][c] - 0.5 * (d2[i - 1][c] + d2[i + 1][c]));
      double curvature = 0.0;  // the largest |second difference| nearby: a smooth curve's scale
      for (std::size_t j = i > 2 ? i - 2 : 0; j < std::min(n, i + 3); ++j) curvature = std::max(curvature, std::abs(d2[j][c]));
      const double v = r > 4.0 * noise[i][c] && r > 0.25 * curvature ? r : 0.0;
      if (c == 3) absorption = v;
      else emission = std::max(emission, v), all_emission = std::max(all_emission, std::abs(d2[i][c]));
    }
    out.isolated[i] = absorption + emission;
    out.all[i] = std::abs(d2[i][3]) + all_emission;
  }
  return out;
}

// The range of s over a half segment from its ends and midpoint (s0, s1, s2 at u = -1, 0, 1):
// their extremes and, where it lies inside, the extremum of the parabola through them.
std::pair<double, double> scalar_range(double s0, double s1, double s2) {
  double lo = std::min({s0, s1, s2}), hi = std::max({s0, s1, s2});
  const double q = 0.5 * (s0 - 2.0 * s1 + s2), p = 0.5 * (s2 - s0);
  if (q != 0.0) {
    const double u = -p / (2.0 * q);
    if (std::abs(u) < 1.0) {
      const double v = s1 + p * u + q * u * u;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  }
  return {lo, hi};
}

// Opacity and premultiplied colour of a segment by Simpson's rule on points f[0..2k] spaced d
// (k = 1: one panel, k = 2: two), every `stride`-th of the five samples: the optical depth to each
// point from the quadratic through its panel, the emission tau c exp(-depth) integrated likewise.
void simpson(const std::array<RaySample, 5>& f, int stride, double d, double& alpha, glm::dvec3& color) {
  double depth[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i + 2 * stride <= 4; i += 2 * stride) {
    const double t0 = f[i].tau, t1 = f[i + stride].tau, t2 = f[i + 2 * stride].tau;
    const double panel = std::max(0.0, d / 3.0 * (t0 + 4.0 * t1 + t2));
    depth[i + stride] = depth[i] + std::clamp(d / 12.0 * (5.0 * t0 + 8.0 * t1 - t2), 0.0, panel);
    depth[i + 2 * stride] = depth[i] + panel;
  }
  color = glm::dvec3(0.0);
  for (int i = 0; i <= 4; i += stride) {
    const bool end = i == 0 || i == 4;
    const double w = end ? 1.0 : ((i / stride) % 2 == 1 ? 4.0 : 2.0);
    color += w * f[i].tau * std::exp(-depth[i]) * f[i].color;
  }
  color *= d / 3.0;
  alpha = -std::expm1(-depth[4]);
}

struct Segment {
  double a = 0.0, b = 0.0;
  std::array<RaySample, 5> f;   // at a, the quarter points, the midpoint and b
  double local_error = 0.0;     // estimate of the result's error, before the transmittance in front
  double node_bias = 0.0;       // bound on what the TF's smooth curvature between its nodes adds (not refined)
  double alpha = 0.0;           // result: opacity and premultiplied colour
  glm::dvec3 color{0.0};
};

class Refiner {
 public:
  Refiner(const RaySampleAt& sample, const TfSlopeJumps& jumps, double tolerance)
      : sample_(sample), jumps_(jumps), floor_(tolerance) {}

  // [a, b] with its ends and midpoint sampled: samples the quarter points, integrates it by
  // Simpson's rule on two panels (the result) against one (the estimate, whose error is 16x the
  // result's), and bounds the TF's jumps the samples may straddle.
  Segment make(double a, double b, const RaySample& fa, const RaySample& fm, const RaySample& fb) const {
    Segment g;
    g.a = a, g.b = b;
    const double len = b - a;
    g.f = {fa, sample_(a + 0.25 * len), fm, sample_(a + 0.75 * len), fb};
    simpson(g.f, 1, 0.25 * len, g.alpha, g.color);
    double alpha_coarse = 0.0;
    glm::dvec3 color_coarse(0.0);
    simpson(g.f, 2, 0.5 * len, alpha_coarse, color_coarse);
    const glm::dvec3 dc = glm::abs(g.color - color_coarse);
    const double difference = std::max({dc.x, dc.y, dc.z}) + std::abs(g.alpha - alpha_coarse);
    g.local_error = std::max(difference / 15.0, jumps_.empty() ? 0.0 : unseen(g.f, len));
    if (!jumps_.empty()) g.node_bias = node_bias(g.f, len);
    return g;
  }

  // What the samples may not see, from the TF's jumps over the s range of each half (a jump J
  // inside a length h over which s spans ds makes a sampled rule err by up to h J ds / 8): the
  // isolated jumps always, and all of them while the quarters do not resolve the TF's curvature
  // (the TF over a quarter's s range departs from linear by more than a quarter of the largest
  // extinction sampled, or of what the tolerance allows: a narrow peak between the samples).
  double unseen(const std::array<RaySample, 5>& f, double len) const {
    double tau_max = 0.0, bound = 0.0;
    for (const RaySample& x : f) tau_max = std::max(tau_max, x.tau);
    for (int h = 0; h < 2; ++h) {
      const auto [lo, hi] = scalar_range(f[2 * h].s, f[2 * h + 1].s, f[2 * h + 2].s);
      bool resolved = true;
      for (int q = 2 * h; q < 2 * h + 2 && resolved; ++q) {
        const double q_lo = std::min(f[q].s, f[q + 1].s), q_hi = std::max(f[q].s, f[q + 1].s);
        resolved = jumps_.all_in(q_lo, q_hi) * (q_hi - q_lo) / 8.0 <= 0.25 * std::max(tau_max, floor_ / len);
      }
      bound += 0.5 * len * (hi - lo) / 8.0 * (resolved ? jumps_.isolated_in(lo, hi) : jumps_.all_in(lo, hi));
    }
    return bound;
  }

  // A TF drawn with curvature on many nodes (a smooth peak on 1024 nodes) is piecewise linear:
  // between samples that span several nodes the rule integrates a smooth curve through the
  // samples, not the chords, which differ by up to |second difference| / 8 of the TF per node
  // interval. Refining until the samples resolve every node would cost ~10x; this bounds it:
  // per quarter of length dt, dt / 8 times the mean |jump| of its nodes (isolated ones excepted,
  // which unseen() refines), times the share of a node interval it spans when under one.
  double node_bias(const std::array<RaySample, 5>& f, double len) const {
    double bound = 0.0;
    for (int q = 0; q < 4; ++q) {
      const double lo = std::min(f[q].s, f[q + 1].s), hi = std::max(f[q].s, f[q + 1].s);
      const double jumps = std::max(0.0, jumps_.all_in(lo, hi) - jumps_.isolated_in(lo, hi)) / jumps_.nodes_minus_1();
      if (jumps <= 0.0) continue;
      const double nodes = std::max(1.0, jumps_.nodes_in(lo, hi)), share = std::min(1.0, (hi - lo) * jumps_.nodes_minus_1());
      bound += 0.25 * len / 8.0 * jumps / nodes * share;
    }
    return bound;
  }

 private:
  const RaySampleAt& sample_;
  const TfSlopeJumps& jumps_;
  double floor_;  // an optical depth that does not matter
};

}  // namespace

TfSlopeJumps::TfSlopeJumps(const TfTable1D& tf) {
  const NodeJumps j = node_jumps([&](std::size_t k) -> const TfSample& { return tf.entries[k]; }, tf.size(), tf.l0);
  build(tf.size(), j.all, j.isolated);
}

TfSlopeJumps::TfSlopeJumps(const TfTable2D& tf) {
  NodeJumps jumps{std::vector<double>(tf.value_bins, 0.0), std::vector<double>(tf.value_bins, 0.0)};
  for (std::size_t j = 0; j < tf.gradient_bins; ++j) {
    const NodeJumps row = node_jumps([&](std::size_t k) -> const TfSample& { return tf.at(k, j); }, tf.value_bins, tf.l0);
    for (std::size_t i = 0; i < tf.value_bins; ++i)
      jumps.all[i] = std::max(jumps.all[i], row.all[i]), jumps.isolated[i] = std::max(jumps.isolated[i], row.isolated[i]);
  }
  build(tf.value_bins, jumps.all, jumps.isolated);
}

void TfSlopeJumps::build(std::size_t nodes, const std::vector<double>& all, const std::vector<double>& isolated) {
  if (nodes < 3) return;
  nodes_minus_1_ = static_cast<double>(nodes - 1);
  all_.assign(nodes + 1, 0.0);
  isolated_.assign(nodes + 1, 0.0);
  for (std::size_t i = 0; i < nodes; ++i) {
    all_[i + 1] = all_[i] + all[i] * nodes_minus_1_;
    isolated_[i + 1] = isolated_[i] + isolated[i] * nodes_minus_1_;
  }
  if (!(all_.back() > 0.0)) all_.clear(), isolated_.clear();  // a linear TF: no jumps, and no scalars to look at
}

double TfSlopeJumps::nodes_in(double lo, double hi) const {
  const double last = nodes_minus_1_;
  const double first_node = std::clamp(std::ceil(lo * last), 0.0, last), last_node = std::clamp(std::floor(hi * last), 0.0, last);
  return std::max(0.0, last_node - first_node + 1.0);
}

double TfSlopeJumps::sum(const std::vector<double>& prefix, double lo, double hi) const {
  if (prefix.empty()) return 0.0;
  const double last = nodes_minus_1_;
  const double first_node = std::clamp(std::ceil(lo * last), 0.0, last), last_node = std::clamp(std::floor(hi * last), 0.0, last);
  if (last_node < first_node) return 0.0;
  return prefix[static_cast<std::size_t>(last_node) + 1] - prefix[static_cast<std::size_t>(first_node)];
}

std::vector<double> cell_breaks(const Dims& dims, const glm::dvec3& spacing_mm, const glm::dvec3& origin,
                                const glm::dvec3& dir, double t0, double t1) {
  std::vector<double> breaks{t0};
  for (int a = 0; a < 3; ++a) {
    if (dir[a] == 0.0 || dims[a] < 2) continue;
    const double first = -0.5 * static_cast<double>(dims[a]) * spacing_mm[a] + 0.5 * spacing_mm[a];
    for (std::size_t i = 0; i < dims[a]; ++i) {
      const double t = (first + static_cast<double>(i) * spacing_mm[a] - origin[a]) / dir[a];
      if (t > t0 && t < t1) breaks.push_back(t);
    }
  }
  std::sort(breaks.begin(), breaks.end());
  breaks.push_back(t1);
  return breaks;
}

AdaptiveRayResult integrate_adaptive(const RaySampleAt& sample, const TfSlopeJumps& jumps, std::span<const double> breaks,
                                     double max_length_mm, const AdaptiveRayLimits& limits) {
  const Refiner refiner(sample, jumps, limits.tolerance);
  std::vector<Segment> segments;
  std::vector<double> front;  // transmittance in front of each segment, as first integrated
  segments.reserve(2 * breaks.size());
  // The starting segments, front to back, until the ray is opaque: each piece between breaks in
  // equal parts of at most max_length_mm (pieces shorter than a 1e-9 of it are skipped).
  double T = 1.0;
  RaySample end = sample(breaks.front());
  for (std::size_t k = 0; k + 1 < breaks.size() && T > 1e-9; ++k) {
    const double length = breaks[k + 1] - breaks[k];
    if (!(length > 1e-9 * max_length_mm)) continue;
    const auto n = static_cast<std::size_t>(std::ceil(length / max_length_mm));
    for (std::size_t i = 0; i < n && T > 1e-9; ++i) {
      const double a = breaks[k] + length * static_cast<double>(i) / static_cast<double>(n);
      const double b = i + 1 == n ? breaks[k + 1] : breaks[k] + length * static_cast<double>(i + 1) / static_cast<double>(n);
      const RaySample start = end;
      end = sample(b);
      segments.push_back(refiner.make(a, b, start, sample(0.5 * (a + b)), end));
      front.push_back(T);
      T *= 1.0 - segments.back().alpha;
    }
  }
  // Bisect the segment of the largest weighted estimate while the sum exceeds the tolerance; the
  // estimates of segments at the minimum length stay, and the others need only make up the rest.
  std::priority_queue<std::pair<double, std::size_t>> largest;
  double total = 0.0, frozen = 0.0;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const double e = front[i] * segments[i].local_error;
    total += e;
    largest.push({e, i});
  }
  while (total - frozen > std::max(0.95 * limits.tolerance - frozen, 0.1 * limits.tolerance) && !largest.empty() &&
         segments.size() < limits.max_segments) {
    const auto [e, i] = largest.top();  // (the loop ends a little under the tolerance: T is estimated)
    largest.pop();
    const Segment g = segments[i];
    if (g.b - g.a < 2.0 * limits.min_length_mm) {
      frozen += e;
      continue;
    }
    const double m = 0.5 * (g.a + g.b);
    segments[i] = refiner.make(g.a, m, g.f[0], g.f[1], g.f[2]);
    segments.push_back(refiner.make(m, g.b, g.f[2], g.f[3], g.f[4]));
    front.push_back(front[i] * (1.0 - segments[i].alpha));
    const double e1 = front[i] * segments[i].local_error, e2 = front.back() * segments.back().local_error;
    total += e1 + e2 - e;
    largest.push({e1, i});
    largest.push({e2, segments.size() - 1});
  }
  // Composite front to back (seed eqs. 2.12-2.13); the estimate with the transmittances found.
  std::sort(segments.begin(), segments.end(), [](const Segment& x, const Segment& y) { return x.a < y.a; });
  AdaptiveRayResult result;
  result.segments = segments.size();
  for (const Segment& g : segments) {
    result.error_estimate += result.transmittance * (g.local_error + g.node_bias);
    result.color += result.transmittance * g.color;
    result.transmittance *= 1.0 - g.alpha;
  }
  return result;
}

void summarize_pixel_errors(std::span<const float> errors, std::span<const std::size_t> segments, double& max_error,
                            double& rms_error, double& mean_segments) {
  double sum_sq = 0.0, sum_segments = 0.0, hit = 0.0;
  max_error = 0.0;
  for (std::size_t i = 0; i < errors.size(); ++i) {
    max_error = std::max(max_error, double(errors[i]));
    sum_sq += double(errors[i]) * errors[i];
    if (segments[i] > 0) sum_segments += double(segments[i]), hit += 1.0;
  }
  rms_error = errors.empty() ? 0.0 : std::sqrt(sum_sq / double(errors.size()));
  mean_segments = hit > 0.0 ? sum_segments / hit : 0.0;
}

}  // namespace tfwb
