#include "classify/preintegration/preintegration_integrals.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "classify/error.h"
#include "classify/parallel.h"
#include "classify/preintegration/detail/preintegration_methods.h"
#include "classify/preintegration/preintegration_bins.h"
#include "classify/tf/optical_model.h"

namespace tfwb {
namespace {

constexpr std::size_t kMaxSubdivision = 64;

// The same over [wa, wb] of a bin whose alpha stays below the clamp, running linearly from aa to
// ab there, given la = ln(1 - aa) and lb = ln(1 - ab), which neighbouring fine bins share: the
// closed forms of mean_neg_log1m and first_moment in la and lb (atanh(e) = (lb - la) / 2), and
// their series (one logarithm) where the interval is narrow in 1 - alpha.
preint::DepthMoments unclamped_moments(double aa, double ab, double la, double lb, double wa, double wb) {
  const double ua = 1.0 - aa, ub = 1.0 - ab;
  const double e = (ub - ua) / (ua + ub);
  double m0, m1;
  if (std::abs(e) < 0.05) {
    // mean_neg_log1m's series about the mid value u_m of 1 - alpha, with
    // -ln u_m = -(la + lb) / 2 + ln(1 - e^2) / 2 (u_a u_b = u_m^2 (1 - e^2)), also a series.
    const double e2 = e * e;
    const double neg_log_mid =
        -0.5 * (la + lb) - 0.5 * e2 * (1.0 + e2 * (1.0 / 2 + e2 * (1.0 / 3 + e2 * (1.0 / 4 + e2 * (1.0 / 5 + e2 / 6)))));
    const double tail =
        e2 * (1.0 / 6 + e2 * (1.0 / 20 + e2 * (1.0 / 42 + e2 * (1.0 / 72 + e2 * (1.0 / 110 + e2 * (1.0 / 156 + e2 * (1.0 / 210)))))));
    m0 = neg_log_mid + tail;
    m1 = preint::first_moment(aa, ab, m0);
  } else {
    m0 = 1.0 - (ub * lb - ua * la) / (aa - ab);
    m1 = 0.5 * m0 - 0.25 * (0.5 * (lb - la) * (1.0 - 1.0 / (e * e)) + 1.0 / e);
  }
  const double w = wb - wa;
  return {.depth = w * m0, .first = w * (wa * m0 + w * m1)};
}

std::size_t resolve_subdivision(std::size_t subdivision, std::size_t nodes) {
  return subdivision == kAutomaticIntegralSubdivision ? integral_subdivision(nodes) : subdivision;
}

void check_subdivision(std::size_t subdivision) {
  if (subdivision < 1 || subdivision > kMaxSubdivision)
    throw Error("pre-integration integrals", "subdivision",
                "is " + std::to_string(subdivision) + "; it must be 1 to " + std::to_string(kMaxSubdivision));
}

bool in_unit(float v) { return (v >= 0.0f) & (v <= 1.0f); }  // false for NaN
bool valid_node(const TfSample& e) {
  return in_unit(e.alpha) & in_unit(e.color[0]) & in_unit(e.color[1]) & in_unit(e.color[2]) & in_unit(e.indirect[0]) &
         in_unit(e.indirect[1]) & in_unit(e.indirect[2]);
}

// Values per fine bin in PreintegrationIntegrals::contributions.
std::size_t contribution_channels(bool indirect) { return indirect ? 7 : 4; }

// The contributions of TF bins bin_lo .. bin_hi of row `row` (nodes[0 .. n-1] its TF nodes),
// checking the nodes they read (preint::check_tf's message for a bad one). Each fine bin adds its
// exact optical depth to T and its depth times the colour at its psi'-weighted centroid to K (c
// is linear in the bin, so that is its exact psi'-weighted mean): K / T is a mean colour in [0, 1].
void compute_bins(PreintegrationIntegrals& out, std::size_t row, const TfSample* nodes, std::size_t n, std::size_t bin_lo,
                  std::size_t bin_hi, bool indirect) {
  const std::size_t k = out.subdivision;
  const std::size_t channels = contribution_channels(indirect);
  const double bin_width = static_cast<double>(k) * out.node_spacing();  // a TF bin in s
  double* row_values = &out.contributions[channels * (out.size - 1) * row];
  bool valid = true;
  for (std::size_t i = bin_lo; i <= bin_hi + 1; ++i) valid &= valid_node(nodes[i]);
  if (!valid) preint::check_tf(TfTable1D{.entries = {nodes, nodes + n}, .l0 = out.l0});
  constexpr std::array<float, 3> kNone{0.0f, 0.0f, 0.0f};
  for (std::size_t m = bin_lo; m <= bin_hi; ++m) {
    const TfSample& a = nodes[m];
    const TfSample& b = nodes[m + 1];
    double* v = &row_values[channels * m * k];
    if (a.alpha == 0.0f && b.alpha == 0.0f && (!indirect || (a.indirect == kNone && b.indirect == kNone))) {
      std::fill(v, v + channels * k, 0.0);  // transparent: nothing to add
      continue;
    }
    // Below the clamp and not constant (the common case): the fine nodes' logarithms, shared.
    const bool unclamped = a.alpha != b.alpha && a.alpha <= kMaxOpacity && b.alpha <= kMaxOpacity;
    std::optional<preint::OpacityRamp> ramp;
    if (!unclamped) ramp.emplace(a.alpha, b.alpha);
    std::optional<preint::OpacityRamp> ramps_indirect[3];
    if (indirect)
      for (int c = 0; c < 3; ++c) ramps_indirect[c].emplace(a.indirect[c], b.indirect[c]);
    const double a0 = a.alpha, a1 = b.alpha;
    double alpha_lo = a0, log_lo = unclamped ? std::log1p(-a0) : 0.0;
    for (std::size_t q = 0; q < k; ++q, v += channels) {
      const double w0 = static_cast<double>(q) / static_cast<double>(k);
      const double w1 = static_cast<double>(q + 1) / static_cast<double>(k);
      preint::DepthMoments mom;
      if (unclamped) {
        const double alpha_hi = q + 1 == k ? a1 : a0 + (a1 - a0) * w1;
        const double log_hi = std::log1p(-alpha_hi);
        mom = unclamped_moments(alpha_lo, alpha_hi, log_lo, log_hi, w0, w1);
        alpha_lo = alpha_hi;
        log_lo = log_hi;
      } else {
        mom = preint::depth_moments(*ramp, w0, w1);
      }
      std::fill(v, v + 4, 0.0);
      if (mom.depth > 0.0) {
        const double centroid = std::clamp(mom.first / mom.depth, w0, w1);
        const double depth = mom.depth * bin_width;
        v[0] = depth;
        for (int c = 0; c < 3; ++c) v[1 + c] = depth * std::clamp(a.color[c] + (b.color[c] - a.color[c]) * centroid, 0.0, 1.0);
      }
      if (indirect)
        for (int c = 0; c < 3; ++c) v[4 + c] = ramps_indirect[c]->depth(w0, w1) * bin_width;
    }
  }
}

// Row `row`'s integrals: the prefix sums of its contributions (in double, in order: the same
// sums whichever bins were recomputed), stored as float.
void accumulate_row(PreintegrationIntegrals& out, std::size_t row, bool indirect) {
  const std::size_t channels = contribution_channels(indirect);
  const double* v = &out.contributions[channels * (out.size - 1) * row];
  float* rgba = &out.rgba[4 * out.size * row];
  float* ind = indirect ? &out.indirect[4 * out.size * row] : nullptr;
  double T = 0.0, K[3] = {0.0, 0.0, 0.0}, TI[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0;; ++i, v += channels) {
    rgba[4 * i] = static_cast<float>(T);
    for (int c = 0; c < 3; ++c) rgba[4 * i + 1 + c] = static_cast<float>(K[c]);
    if (ind) {
      for (int c = 0; c < 3; ++c) ind[4 * i + c] = static_cast<float>(TI[c]);
      ind[4 * i + 3] = 0.0f;
    }
    if (i + 1 == out.size) break;
    T += v[0];
    for (int c = 0; c < 3; ++c) K[c] += v[1 + c];
    if (ind)
      for (int c = 0; c < 3; ++c) TI[c] += v[4 + c];
  }
}

// Which TF bins of a row to recompute: first .. last of its nodes changed.
struct BinRange {
  std::size_t row, lo, hi;
};

void fill_ranges(PreintegrationIntegrals& out, const TfSample* entries, std::size_t nodes, const std::vector<BinRange>& ranges,
                 bool indirect) {
  parallel_for(0, ranges.size(), [&](std::size_t lo, std::size_t hi) {
    for (std::size_t r = lo; r < hi; ++r) {
      const BinRange& b = ranges[r];
      compute_bins(out, b.row, entries + b.row * nodes, nodes, b.lo, b.hi, indirect);
      accumulate_row(out, b.row, indirect);
    }
  }, 8);
}

PreintegrationIntegrals empty_integrals(std::size_t nodes, std::size_t rows, double l0, bool indirect,
                                        std::size_t subdivision) {
  check_subdivision(subdivision);
  PreintegrationIntegrals out;
  out.subdivision = subdivision;
  out.size = (nodes - 1) * subdivision + 1;
  out.rows = rows;
  out.l0 = l0;
  out.rgba.assign(4 * out.size * rows, 0.0f);
  if (indirect) out.indirect.assign(4 * out.size * rows, 0.0f);
  out.contributions.assign(contribution_channels(indirect) * (out.size - 1) * rows, 0.0);
  return out;
}

void check_2d_shape(const TfTable2D& tf) {
  if (tf.value_bins < 2 || tf.gradient_bins < 2 || tf.entries.size() != tf.value_bins * tf.gradient_bins)
    throw Error("2D transfer function", "",
                "has " + std::to_string(tf.entries.size()) + " entries for " + std::to_string(tf.value_bins) + " x " +
                    std::to_string(tf.gradient_bins) + " bins; pre-integration needs at least 2 x 2 and a full table");
  if (!(std::isfinite(tf.l0) && tf.l0 > 0.0))
    throw Error("2D transfer function", "l0", "reference length is " + std::to_string(tf.l0) + "; it must be positive and finite");
}

// Linear interpolation between nodes as GL_LINEAR does between texel centres, clamped at the ends.
struct Lerp {
  std::size_t i0, i1;
  double f;
};
Lerp lerp_at(double x, std::size_t n) {
  const double u = std::clamp(x, 0.0, 1.0) * static_cast<double>(n - 1);
  const std::size_t i0 = std::min(static_cast<std::size_t>(u), n - 1);
  return {i0, std::min(i0 + 1, n - 1), u - static_cast<double>(i0)};
}

}  // namespace

std::size_t integral_subdivision(std::size_t nodes) {
  constexpr std::size_t kFineBins = 510;  // 255 bins, twice
  if (nodes < 2) return 1;
  return std::clamp<std::size_t>((kFineBins + nodes - 2) / (nodes - 1), 1, kMaxSubdivision);
}

bool is_sharp_for_a_table(const TfTable1D& tf) {
  const auto psi = [](float alpha) { return -std::log1p(-std::min(static_cast<double>(alpha), 1.0 - 1e-6)); };
  for (std::size_t i = 1; i < tf.size(); ++i)
    if (std::abs(psi(tf.entries[i].alpha) - psi(tf.entries[i - 1].alpha)) > std::log(10.0)) return true;
  return false;
}

std::size_t sharp_integral_subdivision(std::size_t nodes) {
  if (nodes < 2) return 1;
  return std::clamp<std::size_t>((kMaxSharpIntegralNodes - 1) / (nodes - 1), 1, kMaxSubdivision);
}

PreintegrationIntegrals build_preintegration_integrals(const TfTable1D& tf, bool indirect, std::size_t subdivision) {
  preint::check_tf(tf);
  if (subdivision == kAutomaticIntegralSubdivision && is_sharp_for_a_table(tf))
    subdivision = sharp_integral_subdivision(tf.size());
  PreintegrationIntegrals out = empty_integrals(tf.size(), 1, tf.l0, indirect, resolve_subdivision(subdivision, tf.size()));
  fill_ranges(out, tf.entries.data(), tf.size(), {{0, 0, tf.size() - 2}}, indirect);
  return out;
}

PreintegrationIntegrals build_preintegration_integrals(const TfTable2D& tf, bool indirect, std::size_t subdivision) {
  check_2d_shape(tf);
  PreintegrationIntegrals out =
      empty_integrals(tf.value_bins, tf.gradient_bins, tf.l0, indirect, resolve_subdivision(subdivision, tf.value_bins));
  std::vector<BinRange> ranges;
  for (std::size_t j = 0; j < tf.gradient_bins; ++j) ranges.push_back({j, 0, tf.value_bins - 2});
  fill_ranges(out, tf.entries.data(), tf.value_bins, ranges, indirect);
  return out;
}

std::size_t update_preintegration_integrals(PreintegrationIntegrals& integrals, const TfTable2D& before,
                                            const TfTable2D& after, bool indirect) {
  check_2d_shape(after);
  const bool same_shape = before.value_bins == after.value_bins && before.gradient_bins == after.gradient_bins &&
                          before.entries.size() == after.entries.size() && before.l0 == after.l0 &&
                          integrals.rows == after.gradient_bins &&
                          integrals.size == (after.value_bins - 1) * integrals.subdivision + 1 &&
                          integrals.l0 == after.l0 && integrals.indirect.empty() != indirect &&
                          integrals.contributions.size() ==
                              contribution_channels(indirect) * (integrals.size - 1) * integrals.rows;
  if (!same_shape) {
    integrals = build_preintegration_integrals(after, indirect, integrals.subdivision);
    return after.gradient_bins;
  }
  // A row's bins change where its nodes changed in a pre-integrated channel (not shading):
  // nodes first .. last reach bins first - 1 .. last.
  const auto same = [&](const TfSample& x, const TfSample& y) {
    return x.alpha == y.alpha && x.color == y.color && (!indirect || x.indirect == y.indirect);
  };
  const std::size_t n = after.value_bins;
  std::vector<BinRange> ranges;
  for (std::size_t j = 0; j < after.gradient_bins; ++j) {
    std::size_t first = n, last = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (!same(before.at(i, j), after.at(i, j))) {
        first = std::min(first, i);
        last = i;
      }
    if (first < n) ranges.push_back({j, first == 0 ? 0 : first - 1, std::min(last, n - 2)});
  }
  fill_ranges(integrals, after.entries.data(), n, ranges, indirect);
  return ranges.size();
}

namespace {

// A narrow slab: the TF sample at its mean s, opacity-corrected to its length.
PreintegratedSample midpoint_slab(const TfSample& e, double l0, double length, bool indirect) {
  PreintegratedSample out;
  out.depth = extinction_from_alpha(e.alpha, l0) * length;
  out.alpha = preint::opacity_from_depth(out.depth);
  for (int c = 0; c < 3; ++c) {
    out.color[c] = static_cast<double>(e.color[c]) * out.alpha;
    if (indirect) out.indirect[c] = preint::opacity_from_depth(extinction_from_alpha(e.indirect[c], l0) * length);
  }
  return out;
}

bool narrow(const PreintegrationIntegrals& t, double s_front, double s_back) {
  return std::abs(s_back - s_front) < t.node_spacing();
}

}  // namespace

PreintegratedSample preintegrated_slab(const PreintegrationIntegrals& t, const TfTable2D& tf, double s_front,
                                       double s_back, double g, double length) {
  if (!narrow(t, s_front, s_back)) return integral_slab(t, s_front, s_back, g, length);
  return midpoint_slab(tf.lookup(0.5 * (s_front + s_back), g), t.l0, length, !t.indirect.empty());
}

PreintegratedSample preintegrated_slab(const PreintegrationIntegrals& t, const TfTable1D& tf, double s_front,
                                       double s_back, double length) {
  if (!narrow(t, s_front, s_back)) return integral_slab(t, s_front, s_back, 0.0, length);
  return midpoint_slab(tf.lookup(0.5 * (s_front + s_back)), t.l0, length, !t.indirect.empty());
}

PreintegratedSample integral_slab(const PreintegrationIntegrals& t, double s_front, double s_back, double g,
                                  double length) {
  // The window: [s_f, s_b] ordered, at least one node spacing wide, inside [0, 1].
  const double h = t.node_spacing();
  const double lo = std::clamp(std::min(s_front, s_back), 0.0, 1.0), hi = std::clamp(std::max(s_front, s_back), 0.0, 1.0);
  const double width = std::max(hi - lo, h);
  const double a = std::clamp(0.5 * (lo + hi) - 0.5 * width, 0.0, 1.0 - width), b = a + width;
  const Lerp row = lerp_at(g, t.rows);
  const auto value = [&](const std::vector<float>& v, double s, int channel) {
    const Lerp x = lerp_at(s, t.size);
    const auto at = [&](std::size_t i, std::size_t j) { return static_cast<double>(v[4 * (i + t.size * j) + channel]); };
    const double r0 = at(x.i0, row.i0) + x.f * (at(x.i1, row.i0) - at(x.i0, row.i0));
    const double r1 = at(x.i0, row.i1) + x.f * (at(x.i1, row.i1) - at(x.i0, row.i1));
    return r0 + row.f * (r1 - r0);
  };
  PreintegratedSample out;
  const double dT = value(t.rgba, b, 0) - value(t.rgba, a, 0);
  const double scale = length / (t.l0 * width);
  out.alpha = preint::opacity_from_depth(std::max(dT, 0.0) * scale);
  for (int c = 0; c < 3; ++c) {
    const double dK = value(t.rgba, b, 1 + c) - value(t.rgba, a, 1 + c);
    out.color[c] = dT > 0.0 ? std::clamp(dK / dT, 0.0, 1.0) * out.alpha : 0.0;
    if (!t.indirect.empty())
      out.indirect[c] = preint::opacity_from_depth(std::max(value(t.indirect, b, c) - value(t.indirect, a, c), 0.0) * scale);
  }
  return out;
}

}  // namespace tfwb
