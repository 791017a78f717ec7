#include "classify/preintegration/preintegration_bins.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "classify/parallel.h"
#include "classify/tf/optical_model.h"

namespace tfwb::preint {
namespace {

// 10-point Gauss-Legendre on [-1, 1] (symmetric pairs).
constexpr std::array<double, 5> kGaussNode = {0.1488743389816312108848260, 0.4333953941292471907992659,
                                              0.6794095682990244062343274, 0.8650633666889845107320967,
                                              0.9739065285171717200779640};
constexpr std::array<double, 5> kGaussWeight = {0.2955242247147528701738930, 0.2692667193099963550912269,
                                                0.2190863625159820439955349, 0.1494513491505805931457763,
                                                0.0666713443086881375935688};
constexpr int kMaxGrading = 45;  // finest panel 2^-45 of a bin
constexpr double kRuleLadderStep = 8.0;  // depth limits of the thick rules: 16, 128, 1024, ...

// Moments of phi(w) = w: int w^n dw / n! = 1 / (n + 1)!.
std::array<double, kSeriesTerms> constant_coefficients() {
  std::array<double, kSeriesTerms> c{};
  double factorial = 1.0;  // (n + 1)!
  for (int n = 1; n <= kSeriesTerms; ++n) {
    factorial *= static_cast<double>(n + 1);
    c[n - 1] = 1.0 / factorial;
  }
  return c;
}
const std::array<double, kSeriesTerms> kConstantCoefficients = constant_coefficients();

// kDegreeLimit[d - 1] is the largest z for which the terms beyond z^d are below 1e-17 z (the
// coefficients are at most 1/n!): z^d / (d + 1)! <= 1e-17.
std::array<double, kSeriesTerms> degree_limits() {
  std::array<double, kSeriesTerms> limit{};
  double factorial = 1.0;
  for (int d = 1; d <= kSeriesTerms; ++d) {
    factorial *= static_cast<double>(d + 1);
    limit[d - 1] = std::pow(1e-17 * factorial, 1.0 / d);
  }
  limit[kSeriesTerms - 1] = std::numeric_limits<double>::infinity();  // up to kThinDepth: 4e-14
  return limit;
}
const std::array<double, kSeriesTerms> kDegreeLimit = degree_limits();

// sum_{n=1}^{d} c_n z^n by Horner, d as small as the truncation allows for this z.
double series(const std::array<double, kSeriesTerms>& c, double z) {
  int d = 1;
  while (z > kDegreeLimit[d - 1]) ++d;
  double s = c[d - 1];
  for (int n = d - 2; n >= 0; --n) s = s * z + c[n];
  return s * z;
}

// Number of geometric halvings toward one end of [p, q] so that the panel touching that end
// (width (q - p) 2^-J) is no wider than the distance `sing_scale` over which 1 - alpha doubles
// (the near-logarithmic extinction close to alpha = 1) and, for bins that can be thick, carries
// at most unit optical depth at the largest length (the boundary layer of e^{-z phi}).
int grading(const OpacityRamp& ramp, double p, double q, bool low_end, double sing_scale,
            double depth_scale) {
  const double width = q - p;
  int j = 1;
  for (; j < kMaxGrading; ++j) {
    const double h = std::ldexp(width, -j);
    if (h > sing_scale) continue;
    if (depth_scale > 0.0) {
      const double d = low_end ? ramp.depth(p, p + h) : ramp.depth(q - h, q);
      if (depth_scale * d > 1.0) continue;
    }
    break;
  }
  return j;
}

}  // namespace

double mean_neg_log1m(double aa, double ab) {
  const double m = 0.5 * (aa + ab);
  const double e = 0.5 * (ab - aa) / (1.0 - m);  // half-width relative to the mid value of 1 - a
  if (std::abs(e) < 0.05) {
    // -ln(x_m + y) averaged over |y| <= h: -ln x_m + sum_n e^{2n} / (2n (2n + 1)), e = h / x_m.
    const double e2 = e * e;
    const double tail =
        e2 * (1.0 / 6 + e2 * (1.0 / 20 + e2 * (1.0 / 42 + e2 * (1.0 / 72 + e2 * (1.0 / 110 +
                                                                                 e2 * (1.0 / 156 + e2 * (1.0 / 210)))))));
    return -std::log1p(-m) + tail;
  }
  // int -ln x dx = x - x ln x: mean = 1 - (xb ln xb - xa ln xa) / (xb - xa), x = 1 - a.
  const double xa = 1.0 - aa, xb = 1.0 - ab;
  return 1.0 - (xb * std::log1p(-ab) - xa * std::log1p(-aa)) / (aa - ab);
}

// int_0^1 t psi'(t) dt where alpha runs linearly from aa to ab (both at most 1 - 1e-6) and
// m0 = int_0^1 psi' dt = mean_neg_log1m(aa, ab). With u = 1 - alpha = u_m (1 + e z), z = 2t - 1,
// e = (u_b - u_a) / (u_a + u_b) in (-1, 1): the moment is m0 / 2 - J / 4 with
//   J = int_-1^1 z ln(1 + e z) dz = atanh(e) (1 - 1 / e^2) + 1 / e = 2 sum_{n odd} e^n / (n (n + 2)),
// the series where |e| is small (the closed form cancels there).
double first_moment(double aa, double ab, double m0) {
  const double ua = 1.0 - aa, ub = 1.0 - ab;
  const double e = (ub - ua) / (ua + ub);
  double j;
  if (std::abs(e) < 0.05) {
    const double e2 = e * e;
    j = 2.0 * e * (1.0 / 3 + e2 * (1.0 / 15 + e2 * (1.0 / 35 + e2 * (1.0 / 63 + e2 * (1.0 / 99 + e2 * (1.0 / 143))))));
  } else {
    j = std::atanh(e) * (1.0 - 1.0 / (e * e)) + 1.0 / e;
  }
  return 0.5 * m0 - 0.25 * j;
}

// int psi' dw and int w psi' dw over [wa, wb] of one TF bin (w in [0, 1] from node to node):
// the bin's optical depth there and its first moment, exact (closed forms) on each piece where
// alpha is below the clamp or at it.
DepthMoments depth_moments(const preint::OpacityRamp& ramp, double wa, double wb) {
  DepthMoments m;
  const auto constant = [&](double p, double q, double rate) {
    if (!(q > p)) return;
    m.depth += (q - p) * rate;
    m.first += 0.5 * rate * (q * q - p * p);
  };
  if (ramp.constant()) {
    constant(wa, wb, ramp.total());
    return m;
  }
  const double clamp_rate = -std::log1p(-kMaxOpacity);
  constant(wa, std::min(wb, ramp.unclamped_lo()), clamp_rate);
  constant(std::max(wa, ramp.unclamped_hi()), wb, clamp_rate);
  const double p = std::max(wa, ramp.unclamped_lo()), q = std::min(wb, ramp.unclamped_hi());
  if (q > p) {
    const double ap = ramp.alpha(p), aq = ramp.alpha(q);
    const double m0 = preint::mean_neg_log1m(ap, aq);
    m.depth += (q - p) * m0;
    m.first += (q - p) * (p * m0 + (q - p) * first_moment(ap, aq, m0));
  }
  return m;
}

OpacityRamp::OpacityRamp(double a0, double a1)
    : a0_(a0), a1_(a1), tau_clamp_(-std::log1p(-kMaxOpacity)) {
  if (a0 == a1 || (a0 >= kMaxOpacity && a1 >= kMaxOpacity)) {
    constant_ = true;
    tau_const_ = -std::log1p(-std::min(a0, kMaxOpacity));  // == extinction_from_alpha(a0, 1)
    total_ = tau_const_;
    return;
  }
  if (a1 > a0 && a1 > kMaxOpacity) u1_ = (kMaxOpacity - a0) / (a1 - a0);
  if (a0 > a1 && a0 > kMaxOpacity) u0_ = (kMaxOpacity - a0) / (a1 - a0);
  total_ = depth(0.0, 1.0);
}

double OpacityRamp::alpha(double w) const {
  return std::clamp(a0_ + (a1_ - a0_) * w, 0.0, kMaxOpacity);
}

double OpacityRamp::depth(double wa, double wb) const {
  if (!(wb > wa)) return 0.0;
  if (constant_) return (wb - wa) * tau_const_;
  double d = 0.0;
  const double lo = std::max(wa, u0_), hi = std::min(wb, u1_);
  if (hi > lo) d += (hi - lo) * mean_neg_log1m(alpha(lo), alpha(hi));
  if (wa < u0_) d += (std::min(wb, u0_) - wa) * tau_clamp_;
  if (wb > u1_) d += (wb - std::max(wa, u1_)) * tau_clamp_;
  return d;
}

namespace {

// The bin's quadrature rule: 10-point Gauss-Legendre panels, graded geometrically toward the
// ends of the unclamped and the clamped part; depth_scale = z_limit / psi (0: no thick slabs).
std::vector<RuleNode> make_rule(const OpacityRamp& ramp, double depth_scale) {
  const double psi = ramp.total();
  std::vector<double> breaks = {0.0};
  if (ramp.unclamped_lo() > 0.0 && ramp.unclamped_lo() < 1.0) breaks.push_back(ramp.unclamped_lo());
  if (ramp.unclamped_hi() > 0.0 && ramp.unclamped_hi() < 1.0) breaks.push_back(ramp.unclamped_hi());
  breaks.push_back(1.0);

  std::vector<RuleNode> rule;
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s + 1 < breaks.size(); ++s) {
    const double p = breaks[s], q = breaks[s + 1];
    const bool unclamped = p >= ramp.unclamped_lo() && q <= ramp.unclamped_hi();
    double sing_low = inf, sing_high = inf;
    if (unclamped) {
      const bool rising = ramp.slope() > 0.0;
      const double x_end = 1.0 - ramp.alpha(rising ? q : p);
      (rising ? sing_high : sing_low) = x_end / std::abs(ramp.slope());
    }
    const int j_low = grading(ramp, p, q, true, sing_low, depth_scale);
    const int j_high = grading(ramp, p, q, false, sing_high, depth_scale);
    std::vector<double> points = {p};
    for (int j = j_low; j >= 1; --j) points.push_back(p + std::ldexp(q - p, -j));
    for (int j = 2; j <= j_high; ++j) points.push_back(q - std::ldexp(q - p, -j));
    points.push_back(q);
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const double mid = 0.5 * (points[k] + points[k + 1]), half = 0.5 * (points[k + 1] - points[k]);
      for (int g = 0; g < 5; ++g) {
        for (const double w : {mid - half * kGaussNode[g], mid + half * kGaussNode[g]})
          rule.push_back({half * kGaussWeight[g], ramp.depth(0.0, w) / psi, ramp.depth(w, 1.0) / psi});
      }
    }
  }
  // Ascending phi (= ascending w): a thick slab's sums stop where exp(-z phi) < 4e-18.
  std::sort(rule.begin(), rule.end(), [](const RuleNode& a, const RuleNode& b) { return a.phi < b.phi; });
  return rule;
}

}  // namespace

BinSlab make_bin_slab(const TfSample& front, const TfSample& back, double l0, double max_length) {
  BinSlab bin;
  for (int c = 0; c < 3; ++c) {
    bin.c0[c] = front.color[c];
    bin.c1[c] = back.color[c];
    bin.tau_indirect[c] = OpacityRamp(front.indirect[c], back.indirect[c]).total() / l0;
  }
  const OpacityRamp ramp(front.alpha, back.alpha);
  const double psi = ramp.total();
  bin.tau = psi / l0;
  bin.constant = ramp.constant() || psi == 0.0;
  if (bin.constant) {
    bin.fwd = bin.bwd = kConstantCoefficients;
    return bin;
  }

  // Moments int phi^n, int (1 - phi)^n (seed eq. 19.3 is integrated through them).
  std::array<double, kSeriesTerms> m_fwd{}, m_bwd{};
  for (const RuleNode& node : make_rule(ramp, 0.0)) {
    double p = node.weight, pb = node.weight;
    for (int n = 0; n < kSeriesTerms; ++n) {
      p *= node.phi;
      pb *= node.phi_bar;
      m_bwd[n] += p;
      m_fwd[n] += pb;
    }
  }
  double factorial = 1.0;
  for (int n = 0; n < kSeriesTerms; ++n) {
    factorial *= static_cast<double>(n + 1);
    bin.fwd[n] = m_fwd[n] / factorial;
    bin.bwd[n] = m_bwd[n] / factorial;
  }

  // Thick slabs: a ladder of rules, each graded just enough for depths up to its limit, so a
  // slab of depth z sums over no more nodes than its boundary layer needs.
  const double z_max = bin.tau * max_length;  // the same product slab_weights forms, so z <= z_max
  for (double limit = kThinDepth * kRuleLadderStep; z_max > kThinDepth; limit *= kRuleLadderStep) {
    const double z = std::min(limit, z_max);
    bin.thick.push_back({z, make_rule(ramp, z / psi)});
    if (z == z_max) break;
  }
  return bin;
}

std::vector<BinSlab> make_bin_slabs(const TfTable1D& tf, double max_length, std::size_t lo, std::size_t hi) {
  std::vector<BinSlab> bins(tf.size() - 1);
  parallel_for(
      lo, std::min(hi + 1, bins.size()),
      [&](std::size_t a, std::size_t b) {
        for (std::size_t m = a; m < b; ++m) bins[m] = make_bin_slab(tf.entries[m], tf.entries[m + 1], tf.l0, max_length);
      },
      64);
  return bins;
}

std::vector<BinSlab> make_bin_slabs(const TfTable1D& tf, double max_length) {
  return make_bin_slabs(tf, max_length, 0, tf.size() - 2);
}

SlabWeights slab_weights(const BinSlab& bin, double length) {
  const double z = bin.tau * length;
  if (!(z > 0.0)) return {};
  SlabWeights s;
  s.alpha = -std::expm1(-z);
  // 1 - A is exact to an ulp of 1: enough, since T only ever multiplies what lies behind.
  s.transmittance = z <= kThinDepth ? 1.0 - s.alpha : std::exp(-z);
  if (z <= kThinDepth || (!bin.constant && bin.thick.empty())) {
    s.r_forward = s.transmittance * series(bin.fwd, z);
    s.r_backward = bin.constant ? s.r_forward : s.transmittance * series(bin.bwd, z);
  } else if (bin.constant) {
    s.r_forward = s.r_backward = s.alpha / z - s.transmittance;  // (1 - e^-z) / z - e^-z
  } else {
    // Terms behind optical depth 40 weigh < exp(-40) = 4e-18 in all: skipped.
    std::size_t r = 0;
    while (r + 1 < bin.thick.size() && z > bin.thick[r].z_limit) ++r;
    const std::vector<RuleNode>& rule = bin.thick[r].rule;
    double sum_f = 0.0, sum_b = 0.0;
    for (auto q = rule.begin(); q != rule.end() && z * q->phi <= 40.0; ++q) sum_f += q->weight * std::exp(-z * q->phi);
    for (auto q = rule.rbegin(); q != rule.rend() && z * q->phi_bar <= 40.0; ++q)
      sum_b += q->weight * std::exp(-z * q->phi_bar);
    s.r_forward = sum_f - s.transmittance;
    s.r_backward = sum_b - s.transmittance;
  }
  s.r_forward = std::clamp(s.r_forward, 0.0, s.alpha);
  s.r_backward = std::clamp(s.r_backward, 0.0, s.alpha);
  return s;
}

}  // namespace tfwb::preint
