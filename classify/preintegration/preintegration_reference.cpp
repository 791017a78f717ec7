// Reference pre-integration: the slab integrals of DESIGN.md (seed eqs. 19.1 and 19.3) by
// adaptive Gauss-Kronrod (7/15) quadrature in double precision, directly on the continuous TF
// (channels linear between nodes, tau = -ln(1 - min(alpha, 1 - 1e-6)) / l0 evaluated
// pointwise). It shares no formula with the Exact method beyond that definition.
//
// The segment w in [0, 1] is cut where s(w) crosses a node or a channel crosses the opacity
// clamp (the integrands' kinks). The pieces are integrated front to back; on each interval the
// outer integrand tau c exp(-D Phi(w)) needs Phi(w) = Phi(a) + int_a^w tau at the 15 Kronrod
// nodes, taken by 5-point Gauss-Legendre between consecutive nodes. An interval is accepted when the Kronrod
// and Gauss estimates of both int tau (weighted by the transmittance in front of it) and of the
// colour integral agree to 1e-12 per unit w (or 1e-13 of the interval's contribution) and its
// optical depth is at most 1; otherwise it
// is halved. Behind an optical depth of 40 the rest of the segment adds less than
// exp(-40) = 4e-18 to the colour and the opacity is 1 in double precision: it is skipped (this
// also keeps the arithmetic out of subnormal numbers, which are slow).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "classify/parallel.h"
#include "classify/preintegration/detail/preintegration_methods.h"
#include "classify/tf/optical_model.h"

namespace tfwb::preint {
namespace {

constexpr std::array<double, 8> kKronrodNode = {
    0.991455371120812639206854697526329, 0.949107912342758524526189684047851, 0.864864423359769072789712788640926,
    0.741531185599394439863864773280788, 0.586087235467691130294144845693013, 0.405845151377397166906606412076961,
    0.207784955007898467600689403773245, 0.0};
constexpr std::array<double, 8> kKronrodWeight = {
    0.022935322010529224963732008058970, 0.063092092629978553290700663189204, 0.104790010322250183839876322541518,
    0.140653259715525918745189590510238, 0.169004726639267902826583426598550, 0.190350578064785409913256402421014,
    0.204432940075298892414161999234649, 0.209482141084727828012999174891714};
// Gauss 7-point weights of the Kronrod nodes 1, 3, 5, 7.
constexpr std::array<double, 4> kGauss7Weight = {0.129484966168869693270611432679082, 0.279705391489276667901467771423780,
                                                 0.381830050505118944950369775488975, 0.417959183673469387755102040816327};
constexpr std::array<double, 3> kGauss5Node = {0.0, 0.5384693101056830910363144, 0.9061798459386639927976269};
constexpr std::array<double, 3> kGauss5Weight = {0.5688888888888888888888889, 0.4786286704993664680412915,
                                                 0.2369268850561890875142640};
constexpr double kTolerance = 1e-12;  // per unit of w
constexpr double kRelative = 1e-13;   // of an interval's own contribution (far above rounding)
constexpr int kMaxLevel = 60;
constexpr long kMaxIntervals = 1L << 20;  // per segment and channel: a safety net, never reached in the tests
// Node positions are rounded to double, so where the integrand is steep (1 - alpha near 1e-6)
// the Kronrod-Gauss difference cannot fall below about eps * (1 + 1/|du/dw|) times the
// integrand's variation over the interval; accepting at that floor costs at most
// kNoise * eps * (total variation) over the whole segment.
constexpr double kNoise = 1e3 * 2.220446049250313e-16;
constexpr double kOpaqueDepth = 40.0;  // what lies behind contributes < exp(-40) = 4e-18

// The continuous TF along one piece, which lies inside bin m: value(w) = (1 - t) v_m + t v_m+1.
struct Piece {
  const TfTable1D* tf;
  std::size_t m;
  double u_front, u_delta;  // u(w) = u_front + u_delta w, u = s (N - 1)

  double t(double w) const { return u_front + u_delta * w - static_cast<double>(m); }
  double lerp(float a, float b, double t) const { return (1.0 - t) * a + t * b; }
  double tau(double w) const {
    const double tt = t(w);
    return extinction_from_alpha(lerp(tf->entries[m].alpha, tf->entries[m + 1].alpha, tt), tf->l0);
  }
  double tau_indirect(double w, int c) const {
    const double tt = t(w);
    return extinction_from_alpha(lerp(tf->entries[m].indirect[c], tf->entries[m + 1].indirect[c], tt), tf->l0);
  }
  double color(double w, int c) const {
    return lerp(tf->entries[m].color[c], tf->entries[m + 1].color[c], t(w));
  }
};

struct DirectState {
  double length;
  long intervals = 0;
  double phi = 0.0;  // int_0^w tau dw (optical depth / length)
  std::array<double, 3> color{0.0, 0.0, 0.0};
};

double gauss5(const Piece& p, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double s = kGauss5Weight[0] * p.tau(mid);
  for (int g = 1; g < 3; ++g)
    s += kGauss5Weight[g] * (p.tau(mid - half * kGauss5Node[g]) + p.tau(mid + half * kGauss5Node[g]));
  return s * half;
}

void integrate_direct(const Piece& p, double a, double b, DirectState& st, int level) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double k_tau = 0.0, g_tau = 0.0, tau_lo = 1e300, tau_hi = 0.0;
  std::array<double, 3> k_col{0.0, 0.0, 0.0}, g_col{0.0, 0.0, 0.0};
  std::array<double, 3> f_lo{1e300, 1e300, 1e300}, f_hi{0.0, 0.0, 0.0};
  double phi = st.phi, x_previous = a;
  for (int j = 0; j < 15; ++j) {  // the nodes in increasing order
    const int i = j < 8 ? j : 14 - j;  // node index into the symmetric tables
    const double x = j < 8 ? mid - half * kKronrodNode[i] : mid + half * kKronrodNode[i];
    const double tau = p.tau(x);
    phi += gauss5(p, x_previous, x);  // Phi(x) = Phi(a) + int_a^x tau, node gap by node gap
    x_previous = x;
    const double weight = tau * std::exp(-st.length * phi);
    // Kronrod nodes 1, 3, 5, 7 (7 is the centre) are the Gauss nodes.
    const double wk = kKronrodWeight[i], wg = i % 2 == 1 ? kGauss7Weight[i / 2] : 0.0;
    k_tau += wk * tau;
    g_tau += wg * tau;
    tau_lo = std::min(tau_lo, tau);
    tau_hi = std::max(tau_hi, tau);
    for (int c = 0; c < 3; ++c) {
      const double f = weight * p.color(x, c);
      k_col[c] += wk * f;
      g_col[c] += wg * f;
      f_lo[c] = std::min(f_lo[c], f);
      f_hi[c] = std::max(f_hi[c], f);
    }
  }
  k_tau *= half;
  g_tau *= half;
  // Errors of this interval's contributions to the opacity and the colour, and what is allowed:
  // kTolerance per unit w, kRelative of the contribution itself, or the rounding floor.
  const double noise = kNoise * (1.0 + 1.0 / std::abs(p.u_delta)) * st.length;
  const double transmittance = std::exp(-st.length * st.phi);
  bool accept = std::abs(k_tau - g_tau) * st.length * transmittance <=
                std::max({kTolerance * (b - a), kRelative * st.length * k_tau * transmittance,
                          noise * (tau_hi - tau_lo) * transmittance});
  for (int c = 0; c < 3; ++c)
    accept = accept && std::abs(k_col[c] - g_col[c]) * half * st.length <=
                           std::max({kTolerance * (b - a), kRelative * std::abs(k_col[c]) * half * st.length,
                                     noise * (f_hi[c] - f_lo[c])});
  // At most unit optical depth per accepted interval: otherwise all 15 nodes can fall behind a
  // boundary layer of exp(-D Phi) (tau D huge) and agree on a colour of 0.
  accept = accept && st.length * k_tau <= 1.0;
  if (accept || level >= kMaxLevel || ++st.intervals > kMaxIntervals) {
    st.phi += k_tau;
    for (int c = 0; c < 3; ++c) st.color[c] += st.length * half * k_col[c];
    return;
  }
  integrate_direct(p, a, mid, st, level + 1);
  if (st.length * st.phi > kOpaqueDepth) return;
  integrate_direct(p, mid, b, st, level + 1);
}

double integrate_indirect(const Piece& p, int c, double a, double b, double length, int level, long& intervals) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double k = 0.0, g = 0.0, lo = 1e300, hi = 0.0;
  for (int j = 0; j < 15; ++j) {
    const int i = j < 8 ? j : 14 - j;
    const double x = j < 8 ? mid - half * kKronrodNode[i] : mid + half * kKronrodNode[i];
    const double tau = p.tau_indirect(x, c);
    k += kKronrodWeight[i] * tau;
    if (i % 2 == 1) g += kGauss7Weight[i / 2] * tau;
    lo = std::min(lo, tau);
    hi = std::max(hi, tau);
  }
  k *= half;
  g *= half;
  const double noise = kNoise * (1.0 + 1.0 / std::abs(p.u_delta)) * (hi - lo);
  if (std::abs(k - g) * length <= std::max({kTolerance * (b - a), kRelative * k * length, noise * length}) ||
      level >= kMaxLevel ||
      ++intervals > kMaxIntervals)
    return k;
  return integrate_indirect(p, c, a, mid, length, level + 1, intervals) +
         integrate_indirect(p, c, mid, b, length, level + 1, intervals);
}

// Adds the w where channel value (1 - t) v0 + t v1 crosses the clamp inside (w0, w1).
void add_clamp_crossing(const Piece& p, float v0, float v1, double w0, double w1, std::vector<double>& cuts) {
  if (v0 == v1) return;
  const double t_cross = (kMaxOpacity - v0) / (static_cast<double>(v1) - v0);  // t where the value is the clamp
  const double w = (static_cast<double>(p.m) + t_cross - p.u_front) / p.u_delta;
  if (w > w0 && w < w1) cuts.push_back(w);
}

}  // namespace

PreintegratedSample reference_segment(const TfTable1D& tf, double u_front, double u_back, double length) {
  const std::size_t n = tf.size();
  if (u_front == u_back) {
    const std::size_t m = std::min(static_cast<std::size_t>(u_front), n - 2);
    const Piece p{&tf, m, u_front, 0.0};
    PreintegratedSample v;
    const double alpha_l0 = p.lerp(tf.entries[m].alpha, tf.entries[m + 1].alpha, p.t(0.0));
    v.alpha = corrected_alpha(alpha_l0, tf.l0, length);
    v.depth = extinction_from_alpha(alpha_l0, tf.l0) * length;
    for (int c = 0; c < 3; ++c) {
      v.color[c] = p.color(0.0, c) * v.alpha;
      v.indirect[c] =
          corrected_alpha(p.lerp(tf.entries[m].indirect[c], tf.entries[m + 1].indirect[c], p.t(0.0)), tf.l0, length);
    }
    return v;
  }
  const double u_delta = u_back - u_front;
  // Cuts at the nodes strictly between the ends, then per bin at the clamp crossings.
  std::vector<double> cuts = {0.0};
  const double u_lo = std::min(u_front, u_back), u_hi = std::max(u_front, u_back);
  for (double node = std::floor(u_lo) + 1.0; node < u_hi; node += 1.0) cuts.push_back((node - u_front) / u_delta);
  cuts.push_back(1.0);
  std::sort(cuts.begin(), cuts.end());
  std::vector<Piece> pieces;
  std::vector<double> piece_cuts = {0.0};
  for (std::size_t s = 0; s + 1 < cuts.size(); ++s) {
    const double w0 = cuts[s], w1 = cuts[s + 1];
    if (!(w1 > w0)) continue;
    const double u_mid = u_front + u_delta * 0.5 * (w0 + w1);
    const Piece p{&tf, std::min(static_cast<std::size_t>(u_mid), n - 2), u_front, u_delta};
    std::vector<double> inner;
    const TfSample &e0 = tf.entries[p.m], &e1 = tf.entries[p.m + 1];
    add_clamp_crossing(p, e0.alpha, e1.alpha, w0, w1, inner);
    for (int c = 0; c < 3; ++c) add_clamp_crossing(p, e0.indirect[c], e1.indirect[c], w0, w1, inner);
    std::sort(inner.begin(), inner.end());
    for (const double w : inner) {
      pieces.push_back(p);
      piece_cuts.push_back(w);
    }
    pieces.push_back(p);
    piece_cuts.push_back(w1);
  }

  PreintegratedSample v;
  DirectState st;
  st.length = length;
  std::array<double, 3> tau_indirect{0.0, 0.0, 0.0};
  std::array<long, 3> intervals{0, 0, 0};
  for (std::size_t s = 0; s < pieces.size(); ++s) {
    const double w0 = piece_cuts[s], w1 = piece_cuts[s + 1];
    if (!(w1 > w0)) continue;
    if (st.length * st.phi <= kOpaqueDepth) integrate_direct(pieces[s], w0, w1, st, 0);
    for (int c = 0; c < 3; ++c) tau_indirect[c] += integrate_indirect(pieces[s], c, w0, w1, length, 0, intervals[c]);
  }
  v.alpha = -std::expm1(-length * st.phi);
  v.depth = length * st.phi;  // past kOpaqueDepth no longer accumulated, as the colour
  for (int c = 0; c < 3; ++c) {
    v.color[c] = st.color[c];
    v.indirect[c] = -std::expm1(-length * tau_indirect[c]);
  }
  return v;
}

void fill_reference(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel) {
  if (sel.bin_lo > sel.bin_hi) return;
  const std::size_t n = table.size;
  parallel_for(0, n, [&](std::size_t row_lo, std::size_t row_hi) {
    for (std::size_t back = row_lo; back < row_hi; ++back) {
      for (std::size_t front = 0; front < n; ++front) {
        if (front == back || !sel.segment(std::min(front, back), std::max(front, back))) continue;
        store(table, front, back,
              reference_segment(tf, static_cast<double>(front), static_cast<double>(back), table.length));
      }
    }
  });
}

}  // namespace tfwb::preint
