#include "classify/tf/corrected_tf_table.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "classify/tf/optical_model.h"

namespace tfwb {
namespace {

// The subdivision one bin with (clamped) end opacities a0, a1 needs for f(a) = 1 - (1 - a)^r
// to interpolate within `tol` (see the header), or +inf.
double linear_bin_subdivisions(double a0, double a1, double r, double tol) {
  const double step = std::abs(a1 - a0);
  if (step == 0.0) return 1.0;
  const auto f2 = [r](double a) { return r * std::abs(r - 1.0) * std::pow(1.0 - a, r - 2.0); };
  const double curvature = std::max(f2(a0), f2(a1));  // |f''| is monotone in a
  // A ramp into the clamp: f is constant beyond it, a kink of slope f'(clamp) that interpolation
  // over a sub-bin of width x misses by at most x f' / 4, and by no more than f's smooth
  // continuation rises beyond the clamp, (1 - clamp)^r.
  double kink = 0.0;
  if (std::max(a0, a1) >= kMaxOpacity) {
    if (std::pow(1.0 - kMaxOpacity, r) <= 0.5 * tol)
      tol *= 0.5;
    else
      kink = r * std::pow(1.0 - kMaxOpacity, r - 1.0);
  }
  if (curvature == 0.0 && kink == 0.0) return 1.0;
  // The widest sub-bin x (in opacity) with curvature x^2 / 8 + kink x / 4 <= tol.
  const double x = curvature > 0.0 ? (std::sqrt(kink * kink / 16.0 + curvature * tol / 2.0) - kink / 4.0) / (curvature / 4.0)
                                   : 4.0 * tol / kink;
  if (!(x > 0.0)) return std::numeric_limits<double>::infinity();
  return std::max(1.0, std::ceil(step / x));
}

// The subdivision R one bin needs to be read at its nearest entry within `tol` (see the
// header): its (clamped) end opacities a0, a1, its largest colour step, r = D / l0; +inf where
// no R bounds it.
double nearest_bin_subdivisions(double a0, double a1, double colour_step, double r, double tol) {
  double subdivisions = 1.0;
  if (a0 != a1) {
    // delta: the widest opacity interval at the steeper end over which f changes by <= tol.
    double delta = tol;  // r = 1: f(a) = a
    if (r < 1.0) {
      const double q = 1.0 - std::max(a0, a1);  // f(1 - q) - f(1 - q - delta) = (q + delta)^r - q^r
      delta = std::pow(std::pow(q, r) + tol, 1.0 / r) - q;
    } else if (r > 1.0) {
      // f(1 - q + delta) - f(1 - q) = q^r - (q - delta)^r
      const double q = 1.0 - std::min(a0, a1), rest = std::pow(q, r) - tol;
      delta = rest > 0.0 ? q - std::pow(rest, 1.0 / r) : q;
    }
    if (!(delta > 0.0)) return std::numeric_limits<double>::infinity();
    subdivisions = std::ceil(std::abs(a1 - a0) / (2.0 * delta));
  }
  const double largest_alpha = 1.0 - std::pow(1.0 - std::max(a0, a1), r);
  return std::max({1.0, subdivisions, std::ceil(colour_step * largest_alpha / (2.0 * tol))});
}

}  // namespace

std::optional<CorrectedTfTable> corrected_tf_table(const TfTable1D& tf, double length, double max_error,
                                                   std::size_t max_entries, TableRead read) {
  const std::size_t n = tf.size();
  if (n < 2) throw std::invalid_argument("corrected_tf_table: the TF needs at least 2 entries");
  if (!(length > 0.0 && std::isfinite(length)) || !(tf.l0 > 0.0 && std::isfinite(tf.l0)))
    throw std::invalid_argument("corrected_tf_table: the sample length and the TF's l0 must be positive");
  if (!(max_error > 0.0)) throw std::invalid_argument("corrected_tf_table: the tolerance must be positive");
  const double r = length / tf.l0;
  const auto clamped = [](float a) { return std::clamp(static_cast<double>(a), 0.0, kMaxOpacity); };
  double subdivisions = 1.0;
  for (std::size_t m = 0; m + 1 < n; ++m) {
    const TfSample& a = tf.entries[m];
    const TfSample& b = tf.entries[m + 1];
    double bin = 0.0;
    if (read == TableRead::Nearest) {
      double colour_step = 0.0;
      for (int c = 0; c < 3; ++c) colour_step = std::max(colour_step, std::abs(static_cast<double>(b.color[c]) - a.color[c]));
      bin = nearest_bin_subdivisions(clamped(a.alpha), clamped(b.alpha), colour_step, r, max_error);
    } else {
      bin = linear_bin_subdivisions(clamped(a.alpha), clamped(b.alpha), r, max_error);
    }
    subdivisions = std::max(subdivisions, bin);
  }
  if (!(subdivisions * static_cast<double>(n - 1) + 1.0 <= static_cast<double>(max_entries))) return std::nullopt;

  CorrectedTfTable table;
  table.subdivisions = static_cast<std::size_t>(subdivisions);
  table.length = length;
  table.read = read;
  const std::size_t R = table.subdivisions, entries = R * (n - 1) + 1;
  table.rgba.resize(4 * entries);
  for (std::size_t j = 0; j < entries; ++j) {
    const std::size_t m = std::min(j / R, n - 2);
    const double w = static_cast<double>(j - m * R) / static_cast<double>(R);
    const TfSample& a = tf.entries[m];
    const TfSample& b = tf.entries[m + 1];
    float* out = &table.rgba[4 * j];
    for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(a.color[c] + (b.color[c] - a.color[c]) * w);
    const double alpha = a.alpha + (static_cast<double>(b.alpha) - a.alpha) * w;
    out[3] = static_cast<float>(corrected_alpha(alpha, tf.l0, length));
  }
  return table;
}

std::optional<CorrectedTfTable> slab_corrected_tf_table(const TfTable1D& tf, double length) {
  constexpr double kNearestTolerance = 1e-3, kLinearTolerance = 1e-5;
  constexpr std::size_t kNearestMaxEntries = 16384, kLinearMaxEntries = 4096;
  const double r = length / tf.l0;
  std::optional<CorrectedTfTable> t =
      corrected_tf_table(tf, length, kNearestTolerance * std::min(1.0, r * r * r), kNearestMaxEntries, TableRead::Nearest);
  if (!t) t = corrected_tf_table(tf, length, kLinearTolerance, kLinearMaxEntries, TableRead::Linear);
  return t;
}

}  // namespace tfwb
