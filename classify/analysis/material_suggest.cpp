// Materials as peaks of the low-gradient value histogram, and the suggestion as a whole
// (material_suggest.h); the arches between them are in material_arches.cpp.
#include "classify/analysis/material_suggest.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace tfwb {
namespace {

std::vector<double> smoothed(const std::vector<double>& counts, double sigma) {
  if (!(sigma > 0.0)) return counts;
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(static_cast<std::size_t>(2 * radius + 1));
  for (int k = -radius; k <= radius; ++k) kernel[static_cast<std::size_t>(k + radius)] = std::exp(-0.5 * k * k / (sigma * sigma));
  const int n = static_cast<int>(counts.size());
  std::vector<double> out(counts.size(), 0.0);
  for (int i = 0; i < n; ++i) {
    double sum = 0.0, weight = 0.0;  // the kernel's part inside the histogram, renormalized
    for (int k = -radius; k <= radius; ++k) {
      const int j = i + k;
      if (j < 0 || j >= n) continue;
      const double w = kernel[static_cast<std::size_t>(k + radius)];
      sum += w * counts[static_cast<std::size_t>(j)];
      weight += w;
    }
    out[static_cast<std::size_t>(i)] = sum / weight;
  }
  return out;
}

// The lowest value between peak i and the first higher value in direction `step` (or 0 beyond
// the end, where no voxels are), and where it is.
std::pair<double, int> side_base(const std::vector<double>& h, int i, int step) {
  const int n = static_cast<int>(h.size());
  double lowest = h[static_cast<std::size_t>(i)];
  int at = i;
  for (int j = i + step;; j += step) {
    if (j < 0 || j >= n) return {0.0, j - step};
    const double v = h[static_cast<std::size_t>(j)];
    if (v > h[static_cast<std::size_t>(i)]) return {lowest, at};
    if (v < lowest) lowest = v, at = j;
  }
}

// Where h falls to `level` walking from peak i in direction `step`, interpolated (bin units),
// not beyond `limit`.
double crossing(const std::vector<double>& h, int i, int step, double level, int limit) {
  int j = i;
  while (j != limit && h[static_cast<std::size_t>(j + step)] > level) j += step;
  if (j == limit) return j + 0.5 * step;
  const double a = h[static_cast<std::size_t>(j)], b = h[static_cast<std::size_t>(j + step)];
  const double f = a > b ? (a - level) / (a - b) : 0.5;
  return j + step * f;
}

// Every pair's arch alone, then, strongest first (most ridge segments, then ridge mass), each
// again against the arches accepted before it: an arch that only follows stronger ones is
// explained away.
std::vector<SuggestedBoundary> find_boundaries(const Histogram2D& histogram, const std::vector<SuggestedMaterial>& m,
                                               const SuggestOptions& options) {
  struct Candidate {
    std::size_t a, b;
    ArchFit alone;
  };
  std::vector<Candidate> candidates;
  for (std::size_t a = 0; a < m.size(); ++a)
    for (std::size_t b = a + 1; b < m.size(); ++b)
      if (const ArchFit fit = fit_arch(histogram, m[a].s, m[b].s, options); fit.present) candidates.push_back({a, b, fit});
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
    if (x.alone.ridge_segments != y.alone.ridge_segments) return x.alone.ridge_segments > y.alone.ridge_segments;
    return x.alone.score > y.alone.score;
  });
  std::vector<ArchCurve> accepted;
  std::vector<SuggestedBoundary> found;
  for (const Candidate& c : candidates) {
    const ArchFit fit = fit_arch(histogram, m[c.a].s, m[c.b].s, options, accepted);
    if (!fit.present) continue;
    accepted.push_back({m[c.a].s, m[c.b].s, fit.top_g});
    found.push_back({c.a, c.b, 0.5 * (m[c.a].s + m[c.b].s), fit.top_g, fit.ridge_segments, fit.open_segments});
  }
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
  return found;
}

}  // namespace

std::string suggest_options_problem(const SuggestOptions& o) {
  if (o.max_materials < 1 || o.max_materials > 32) return "the number of materials must be in [1, 32]";
  if (o.value_bins < 8 || o.value_bins > kMaxHistogram2DBins || o.gradient_bins < 8 || o.gradient_bins > kMaxHistogram2DBins)
    return "the histogram's bins must be in [8, " + std::to_string(kMaxHistogram2DBins) + "] per axis";
  if (!(o.low_gradient > 0.0 && o.low_gradient < 1.0)) return "the low-gradient fraction must be in (0, 1)";
  if (!(o.smoothing_bins >= 0.0 && o.smoothing_bins <= 16.0)) return "the smoothing must be in [0, 16] bins";
  if (!(o.min_prominence > 0.0 && o.min_prominence <= 1.0)) return "the minimum prominence must be in (0, 1]";
  if (!(o.min_material_fraction >= 0.0 && o.min_material_fraction < 1.0))
    return "the minimum material fraction must be in [0, 1)";
  if (o.arch_segments < 1 || o.min_ridge_segments < 1 || o.min_ridge_segments > o.arch_segments)
    return "the arch needs at least one segment and at most all of them with a ridge";
  return {};
}

std::vector<SuggestedMaterial> find_material_peaks(const std::vector<double>& counts, const SuggestOptions& options) {
  const int n = static_cast<int>(counts.size());
  if (n < 2) return {};
  const std::vector<double> h = smoothed(counts, options.smoothing_bins);
  double total = 0.0;
  for (double c : counts) total += c;
  std::vector<SuggestedMaterial> found;
  for (int i = 0; i < n;) {
    // A run of equal values [i, end) that rises from the left and falls to the right is a peak.
    int end = i + 1;
    while (end < n && h[static_cast<std::size_t>(end)] == h[static_cast<std::size_t>(i)]) ++end;
    const bool rises = i == 0 || h[static_cast<std::size_t>(i - 1)] < h[static_cast<std::size_t>(i)];
    const bool falls = end == n || h[static_cast<std::size_t>(end)] < h[static_cast<std::size_t>(i)];
    const int peak = (i + end - 1) / 2;
    i = end;
    const double height = h[static_cast<std::size_t>(peak)];
    if (!rises || !falls || !(height > 0.0)) continue;
    const auto [left_min, left_at] = side_base(h, peak, -1);
    const auto [right_min, right_at] = side_base(h, peak, +1);
    const double prominence = height - std::max(left_min, right_min);
    if (prominence < options.min_prominence * height || prominence < 3.0 * std::sqrt(height)) continue;
    const double level = height - 0.5 * prominence;
    const double lo = crossing(h, peak, -1, level, left_at), hi = crossing(h, peak, +1, level, right_at);
    double mass = 0.0, sum = 0.0;
    for (int j = std::max(0, static_cast<int>(std::ceil(lo))); j <= std::min(n - 1, static_cast<int>(std::floor(hi))); ++j) {
      mass += counts[static_cast<std::size_t>(j)];
      sum += counts[static_cast<std::size_t>(j)] * (j + 0.5);
    }
    if (!(mass > 0.0) || mass < options.min_material_fraction * total) continue;
    // The width at half prominence is 2.3548 sigma of a Gaussian, widened by the smoothing.
    const double sigma_w = (hi - lo) / 2.3548;
    const double sigma_bins =
        std::max(0.5, std::sqrt(std::max(0.0, sigma_w * sigma_w - options.smoothing_bins * options.smoothing_bins)));
    SuggestedMaterial m;
    m.s = std::clamp(sum / mass / n, 0.0, 1.0);
    m.spread_s = sigma_bins / n;
    m.voxels = mass;
    m.prominence = prominence;
    found.push_back(m);
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.prominence > b.prominence; });
  if (found.size() > options.max_materials) found.resize(options.max_materials);
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.s < b.s; });
  return found;
}

MaterialSuggestion suggest_materials(const Histogram2D& histogram, const SuggestOptions& options) {
  if (const std::string problem = suggest_options_problem(options); !problem.empty())
    throw std::invalid_argument(problem);
  MaterialSuggestion result;
  result.window = histogram.window;
  result.gradient_max = histogram.gradient_max;
  const std::size_t nv = histogram.value_bins, ng = histogram.gradient_bins;
  const std::size_t low_bins = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(options.low_gradient * ng)));
  std::vector<double> low(nv, 0.0);
  for (std::size_t j = 0; j < std::min(low_bins, ng); ++j)
    for (std::size_t i = 0; i < nv; ++i) low[i] += histogram.count(i, j);
  for (double c : low) result.low_gradient_voxels += c;
  result.materials = find_material_peaks(low, options);
  const double span = histogram.window.hi - histogram.window.lo;
  for (SuggestedMaterial& m : result.materials) m.value = histogram.window.lo + m.s * span;
  result.boundaries = find_boundaries(histogram, result.materials, options);
  result.background = result.materials.size();
  if (!result.materials.empty()) {
    const auto most = std::max_element(result.materials.begin(), result.materials.end(),
                                       [](const auto& x, const auto& y) { return x.voxels < y.voxels; });
    if (most == result.materials.begin()) result.background = 0;
  }
  return result;
}

MaterialSuggestion suggest_materials(VolumeAnalysis& analysis, const SuggestOptions& options,
                                     const std::optional<ValueWindow>& window) {
  if (const std::string problem = suggest_options_problem(options); !problem.empty())
    throw std::invalid_argument(problem);
  Histogram2DParams params;
  params.value_bins = options.value_bins;
  params.gradient_bins = options.gradient_bins;
  params.window = window;
  return suggest_materials(analysis.histogram_2d(params), options);
}

}  // namespace tfwb
