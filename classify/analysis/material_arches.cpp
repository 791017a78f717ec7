// The arch between two materials in the 2D histogram and the test whether the histogram holds it
// (material_suggest.h: fit_arch).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "classify/analysis/material_suggest.h"

namespace tfwb {
namespace {

// The highest arch top scanned: g_max is the 99.9th percentile of |grad f|, so a boundary's top
// lies near 1 at most; beyond, the band would run along the row of clamped voxels.
constexpr double kMaxTop = 1.25;
constexpr double kArchEnd = 0.1;  // the arch is tested for t in [kArchEnd, 1 - kArchEnd]
constexpr double kBandWidthShare = 0.06;       // the band's half width: 1 bin + this share of g_c
constexpr double kMinSegmentBandShare = 0.35;  // of the segments' mean band
constexpr double kMinSegmentFraction = 5e-5;   // of the binned voxels

// Phi^-1(t) by bisection of the normal CDF (t in (0, 1)); 60 halvings of [-10, 10] reach double precision.
double inverse_normal_cdf(double t) {
  double lo = -10.0, hi = 10.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (0.5 * std::erfc(-mid / std::numbers::sqrt2) < t ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// Per value column, cumulative counts along g: sum(j0, j1) is the count of bins j0..j1 (clipped).
struct ColumnSums {
  std::vector<double> prefix;  // (gradient_bins + 1) per column
  std::size_t ng = 0;
  double sum(std::size_t column, long j0, long j1) const {
    j0 = std::max(j0, 0L);
    j1 = std::min(j1, static_cast<long>(ng) - 1);
    if (j1 < j0) return 0.0;
    const double* p = &prefix[column * (ng + 1)];
    return p[j1 + 1] - p[j0];
  }
};

ColumnSums column_sums(const Histogram2D& h, const std::vector<std::size_t>& columns) {
  ColumnSums c;
  c.ng = h.gradient_bins;
  c.prefix.assign(columns.size() * (c.ng + 1), 0.0);
  for (std::size_t k = 0; k < columns.size(); ++k)
    for (std::size_t j = 0; j < c.ng; ++j)
      c.prefix[k * (c.ng + 1) + j + 1] = c.prefix[k * (c.ng + 1) + j] + h.count(columns[k], j);
  return c;
}

struct BandMass {
  double band = 0.0;  // counts in the band around the arch
  double below = 0.0, above = 0.0;  // in the bands of the same width just below and above it
};

struct BinRange {
  long lo = 0, hi = -1;
  bool overlaps(const BinRange& o) const { return lo <= o.hi && o.lo <= hi; }
};

// The band around g_c = min(top h, 1), in gradient bins of `ng`.
BinRange band_bins(std::size_t ng, double top, double shape) {
  const double centre = std::min(top * shape, 1.0) * static_cast<double>(ng) - 0.5;  // in bin-centre coordinates
  const double w = 1.0 + kBandWidthShare * (centre + 0.5);
  return {std::max(0L, std::lround(centre - w)), std::min(std::lround(centre + w), static_cast<long>(ng) - 1)};
}

// The band of column k and its side bands.
BandMass band_mass(const ColumnSums& sums, std::size_t k, double top, double shape) {
  const auto [lo, hi] = band_bins(sums.ng, top, shape);
  const long width = hi - lo + 1;
  BandMass m;
  m.band = sums.sum(k, lo, hi);
  const long below_lo = std::max(0L, lo - width), above_hi = std::min(static_cast<long>(sums.ng) - 1, hi + width);
  // A side band cut by the histogram's edge counts per bin of what is there (none beyond g = 1).
  m.below = m.above = -1.0;
  if (lo > below_lo) m.below = sums.sum(k, below_lo, lo - 1) * static_cast<double>(width) / static_cast<double>(lo - below_lo);
  if (above_hi > hi) m.above = sums.sum(k, hi + 1, above_hi) * static_cast<double>(width) / static_cast<double>(above_hi - hi);
  if (m.below < 0.0) m.below = std::max(m.above, 0.0);
  if (m.above < 0.0) m.above = m.below;
  return m;
}

struct ArchQuality {
  std::size_t open = 0;    // segments no accepted arch crosses
  std::size_t ridges = 0;  // open segments with a ridge
  double score = -1.0;     // ridge mass: band minus side over all columns
};

// A segment holds a ridge when its band has at least twice the counts of the emptier side band
// (a neighbouring arch may fill the other), clearly more than counting noise, at least
// kMinSegmentBandShare of the segments' mean band (a real arch is populated along all of its
// length: the voxels per value bin grow only as 1 / g toward its feet) and at least `min_mass`.
// A segment where the band meets the band of an arch already accepted (`taken`, per column) is
// not open: its counts are explained by that arch.
ArchQuality arch_quality(const ColumnSums& sums, const std::vector<double>& shapes,
                         const std::vector<std::vector<BinRange>>& taken, std::size_t segments, double top,
                         double min_mass) {
  const std::size_t n = shapes.size();
  std::vector<double> band(segments, 0.0), side(segments, 0.0);
  std::vector<bool> open(segments, true);
  ArchQuality q;
  q.score = 0.0;
  for (std::size_t seg = 0; seg < segments; ++seg)
    for (std::size_t k = seg * n / segments; k < (seg + 1) * n / segments; ++k) {
      const BinRange bins = band_bins(sums.ng, top, shapes[k]);
      for (const BinRange& t : taken[k])
        if (bins.overlaps(t)) open[seg] = false;
      const BandMass m = band_mass(sums, k, top, shapes[k]);
      band[seg] += m.band;
      side[seg] += std::min(m.below, m.above);
      q.score += m.band - std::min(m.below, m.above);
    }
  double mean_band = 0.0;
  for (std::size_t seg = 0; seg < segments; ++seg)
    if (open[seg]) ++q.open, mean_band += band[seg];
  if (q.open == 0) return q;
  mean_band /= static_cast<double>(q.open);
  for (std::size_t seg = 0; seg < segments; ++seg)
    if (open[seg] && band[seg] >= 2.0 * side[seg] && band[seg] - side[seg] >= 3.0 * std::sqrt(side[seg] + 1.0) &&
        band[seg] >= kMinSegmentBandShare * mean_band && band[seg] >= min_mass)
      ++q.ridges;
  return q;
}

}  // namespace

double arch_shape(double t) {
  const double z = inverse_normal_cdf(std::clamp(t, 1e-12, 1.0 - 1e-12));
  return std::exp(-0.5 * z * z);
}

ArchFit fit_arch(const Histogram2D& histogram, double s_a, double s_b, const SuggestOptions& options,
                 const std::vector<ArchCurve>& accepted) {
  ArchFit fit;
  const std::size_t nv = histogram.value_bins;
  if (!(s_b > s_a) || nv < 2 || histogram.gradient_bins < 4) return fit;
  std::vector<std::size_t> columns;
  std::vector<double> shapes;
  for (std::size_t i = 0; i < nv; ++i) {
    const double t = ((static_cast<double>(i) + 0.5) / static_cast<double>(nv) - s_a) / (s_b - s_a);
    if (t < kArchEnd || t > 1.0 - kArchEnd) continue;
    columns.push_back(i);
    shapes.push_back(arch_shape(t));
  }
  if (columns.size() < 3) return fit;
  const ColumnSums sums = column_sums(histogram, columns);
  std::vector<std::vector<BinRange>> taken(columns.size());
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const double s = (static_cast<double>(columns[k]) + 0.5) / static_cast<double>(nv);
    for (const ArchCurve& c : accepted)
      if (s > c.s_a && s < c.s_b) taken[k].push_back(band_bins(sums.ng, c.top_g, arch_shape((s - c.s_a) / (c.s_b - c.s_a))));
  }
  const std::size_t segments = std::min(options.arch_segments, columns.size());
  // Of the open segments, the share min_ridge_segments / arch_segments must hold a ridge, and at
  // least half of all must be open.
  const double share = static_cast<double>(options.min_ridge_segments) / static_cast<double>(options.arch_segments);
  auto margin = [&](const ArchQuality& q) {
    if (2 * q.open < segments) return -static_cast<double>(segments);
    return static_cast<double>(q.ridges) - std::ceil(share * static_cast<double>(q.open) - 1e-9);
  };
  const double min_mass = kMinSegmentFraction * histogram.binned();
  // The top with the largest margin (then: the most ridge mass), scanned in gradient bins.
  const double ng = static_cast<double>(histogram.gradient_bins);
  ArchQuality best;
  double best_margin = -static_cast<double>(segments) - 1.0;
  for (double top = std::max(2.0 / ng, options.low_gradient); top <= kMaxTop; top += 1.0 / ng) {
    const ArchQuality q = arch_quality(sums, shapes, taken, segments, top, min_mass);
    const double m = margin(q);
    if (m > best_margin || (m == best_margin && q.score > best.score)) best = q, best_margin = m, fit.top_g = top;
  }
  fit.ridge_segments = best.ridges;
  fit.open_segments = best.open;
  fit.score = best.score;
  fit.present = best_margin >= 0.0;
  return fit;
}

}  // namespace tfwb
