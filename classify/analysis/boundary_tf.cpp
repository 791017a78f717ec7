#include "classify/analysis/boundary_tf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "classify/error.h"

namespace tfwb {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Where node i of n falls among `bins` bins: the bin below it and the weight of the one above.
struct NodeBins {
  std::size_t lo = 0, hi = 0;
  double t = 0.0;
};
NodeBins node_bins(std::size_t i, std::size_t n, std::size_t bins) {
  const double x = static_cast<double>(i) / static_cast<double>(n - 1) * static_cast<double>(bins) - 0.5;
  if (x <= 0.0) return {0, 0, 0.0};
  const double top = static_cast<double>(bins - 1);
  if (x >= top) return {bins - 1, bins - 1, 0.0};
  const auto lo = static_cast<std::size_t>(x);
  return {lo, lo + 1, x - static_cast<double>(lo)};
}

void check_opacity_args(const BoundaryEmphasis& emphasis, std::size_t a, std::size_t b) {
  if (a < 2 || b < 2) throw std::invalid_argument("boundary opacity needs at least 2 nodes per axis");
  if (const std::string problem = emphasis_problem(emphasis); !problem.empty()) throw std::invalid_argument(problem);
}

}  // namespace

std::string emphasis_problem(const BoundaryEmphasis& e) {
  if (!(std::isfinite(e.width_mm) && e.width_mm > 0.0))
    return "the emphasis width must be a finite number of mm > 0, got " + std::to_string(e.width_mm);
  if (!(std::isfinite(e.height) && e.height > 0.0 && e.height <= 1.0))
    return "the emphasis height must be an opacity in (0, 1], got " + std::to_string(e.height);
  if (!std::isfinite(e.offset_mm)) return "the emphasis offset must be a finite number of mm";
  return "";
}

double boundary_emphasis(const BoundaryEmphasis& e, double p) {
  if (!std::isfinite(p)) return 0.0;
  return e.height * std::max(0.0, 1.0 - std::fabs(p - e.offset_mm) / (0.5 * e.width_mm));
}

BoundaryProfile boundary_profile(const HistogramVolume& h, const std::string& source, double threshold_fraction) {
  BoundaryProfile r;
  r.window = h.window;
  const std::size_t nv = h.value_bins, ng = h.gradient_bins, nk = h.second_derivative.bins;
  r.value.resize(nv);
  r.count.assign(nv, 0.0);
  r.mean_gradient.assign(nv, kNaN);
  r.mean_second_derivative.assign(nv, kNaN);
  r.position.assign(nv, kNaN);
  std::vector<double> g_sum(nv, 0.0), h_sum(nv, 0.0);
  for (std::size_t k = 0; k < nk; ++k)
    for (std::size_t j = 0; j < ng; ++j)
      for (std::size_t i = 0; i < nv; ++i) {
        const double c = h.count(i, j, k);
        if (c == 0.0) continue;
        r.count[i] += c;
        g_sum[i] += c * h.gradient_centre(j);
        h_sum[i] += c * h.second_derivative.centre(k);
      }
  const double min_count = std::max(1.0, kMinBoundaryBinFraction * h.binned());
  double g_top = 0.0, h_hi = -std::numeric_limits<double>::infinity(), h_lo = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < nv; ++i) {
    r.value[i] = h.value_centre(i);
    if (r.count[i] == 0.0) continue;
    r.mean_gradient[i] = g_sum[i] / r.count[i];
    r.mean_second_derivative[i] = h_sum[i] / r.count[i];
    if (r.count[i] < min_count) continue;
    g_top = std::max(g_top, r.mean_gradient[i]);
    h_hi = std::max(h_hi, r.mean_second_derivative[i]);
    h_lo = std::min(h_lo, r.mean_second_derivative[i]);
  }
  if (!(g_top > 0.0) || !(h_hi > h_lo))
    throw Error(source, "",
                g_top > 0.0 ? "no boundary to find: the second derivative along the gradient does not vary in the value window"
                            : "no boundary to find: the gradient is zero everywhere in the value window");
  r.sigma_mm = 2.0 * g_top / (std::sqrt(std::exp(1.0)) * (h_hi - h_lo));
  r.gradient_threshold = threshold_fraction * g_top;
  const double sigma2 = r.sigma_mm * r.sigma_mm;
  for (std::size_t i = 0; i < nv; ++i)
    if (r.count[i] >= min_count && r.mean_gradient[i] > r.gradient_threshold)
      r.position[i] = -sigma2 * r.mean_second_derivative[i] / r.mean_gradient[i];
  // Between consecutive bins where p is defined: a sampled boundary leaves value bins empty.
  std::size_t last = nv;
  for (std::size_t i = 0; i < nv; ++i) {
    if (!std::isfinite(r.position[i])) continue;
    if (last < nv) {
      const double p0 = r.position[last], p1 = r.position[i];
      if (p0 < 0.0 && p1 >= 0.0) r.boundary_values.push_back(r.value[last] + (r.value[i] - r.value[last]) * (-p0) / (p1 - p0));
    }
    last = i;
  }
  return r;
}

BoundaryPositions2D boundary_positions_2d(const HistogramVolume& h, const BoundaryProfile& profile) {
  BoundaryPositions2D r;
  r.value_bins = h.value_bins;
  r.gradient_bins = h.gradient_bins;
  const std::size_t cells = h.value_bins * h.gradient_bins;
  std::vector<double> count(cells, 0.0), h_sum(cells, 0.0);
  for (std::size_t k = 0; k < h.second_derivative.bins; ++k) {
    const double centre = h.second_derivative.centre(k);
    const double* c = h.counts.data() + cells * k;
    for (std::size_t cell = 0; cell < cells; ++cell)
      if (c[cell] != 0.0) count[cell] += c[cell], h_sum[cell] += c[cell] * centre;
  }
  r.position.assign(cells, kNaN);
  const double sigma2 = profile.sigma_mm * profile.sigma_mm;
  for (std::size_t j = 0; j < h.gradient_bins; ++j) {
    const double g = h.gradient_centre(j);
    if (!(g > profile.gradient_threshold)) continue;
    for (std::size_t i = 0; i < h.value_bins; ++i) {
      const std::size_t cell = i + h.value_bins * j;
      if (count[cell] > 0.0) r.position[cell] = -sigma2 * (h_sum[cell] / count[cell]) / g;
    }
  }
  r.count = std::move(count);
  return r;
}

std::vector<BoundaryCrossing> boundary_crossings_2d(const BoundaryPositions2D& positions, const BoundaryProfile& profile,
                                                    double merge_fraction) {
  std::vector<BoundaryCrossing> found;
  const std::size_t nv = positions.value_bins;
  for (std::size_t j = 0; j < positions.gradient_bins; ++j) {
    const double* p = positions.position.data() + nv * j;
    const double* c = positions.count.data() + nv * j;
    std::size_t last = nv;
    for (std::size_t i = 0; i < nv; ++i) {
      if (!std::isfinite(p[i])) continue;
      if (last < nv && p[last] < 0.0 && p[i] >= 0.0) {
        const double v = profile.value[last] + (profile.value[i] - profile.value[last]) * (-p[last]) / (p[i] - p[last]);
        found.push_back({v, c[last] + c[i]});
      }
      last = i;
    }
  }
  std::sort(found.begin(), found.end(), [](const BoundaryCrossing& a, const BoundaryCrossing& b) { return a.value < b.value; });
  const double merge = merge_fraction * (profile.window.hi - profile.window.lo);
  std::vector<BoundaryCrossing> merged;
  double first = 0.0;  // the lowest value of the group being merged
  for (const BoundaryCrossing& x : found) {
    if (merged.empty() || x.value - first > merge) {
      merged.push_back(x);
      first = x.value;
      continue;
    }
    BoundaryCrossing& m = merged.back();
    m.value = (m.value * m.voxels + x.value * x.voxels) / (m.voxels + x.voxels);
    m.voxels += x.voxels;
  }
  return merged;
}

std::vector<float> boundary_opacity_1d(const BoundaryProfile& profile, const BoundaryEmphasis& emphasis,
                                       std::size_t nodes) {
  check_opacity_args(emphasis, nodes, 2);
  const std::size_t bins = profile.position.size();
  std::vector<double> alpha(bins);
  for (std::size_t i = 0; i < bins; ++i) alpha[i] = boundary_emphasis(emphasis, profile.position[i]);
  std::vector<float> out(nodes);
  for (std::size_t n = 0; n < nodes; ++n) {
    const NodeBins b = node_bins(n, nodes, bins);
    out[n] = static_cast<float>(alpha[b.lo] + b.t * (alpha[b.hi] - alpha[b.lo]));
  }
  return out;
}

std::vector<float> boundary_opacity_2d(const BoundaryPositions2D& positions, const BoundaryEmphasis& emphasis,
                                       std::size_t value_nodes, std::size_t gradient_nodes) {
  check_opacity_args(emphasis, value_nodes, gradient_nodes);
  const std::size_t nv = positions.value_bins;
  std::vector<double> alpha(positions.position.size());
  for (std::size_t c = 0; c < alpha.size(); ++c) alpha[c] = boundary_emphasis(emphasis, positions.position[c]);
  std::vector<float> out(value_nodes * gradient_nodes);
  for (std::size_t m = 0; m < gradient_nodes; ++m) {
    const NodeBins bg = node_bins(m, gradient_nodes, positions.gradient_bins);
    for (std::size_t n = 0; n < value_nodes; ++n) {
      const NodeBins bv = node_bins(n, value_nodes, nv);
      auto at = [&](std::size_t i, std::size_t j) { return alpha[i + nv * j]; };
      const double lo = at(bv.lo, bg.lo) + bv.t * (at(bv.hi, bg.lo) - at(bv.lo, bg.lo));
      const double hi = at(bv.lo, bg.hi) + bv.t * (at(bv.hi, bg.hi) - at(bv.lo, bg.hi));
      out[n + value_nodes * m] = static_cast<float>(lo + bg.t * (hi - lo));
    }
  }
  return out;
}

}  // namespace tfwb
