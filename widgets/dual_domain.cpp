// Dual-domain placement: shapes over a probed ray's features (dual_domain.h).
#include "widgets/dual_domain.h"

#include <algorithm>
#include <cmath>

namespace tfwb {
namespace {

// Where the transition around the boundary's peak ends on one side (step -1: towards the ray's
// entry, +1: away from it): walking out from the peak, the first sample whose g is below
// `foot_g`, or the lowest one so far once g rises again by more than `rise` (the valley in front
// of a neighbouring boundary). Its s is the material's value on that side. nullopt when the ray
// ends (or meets a NaN) while g is still above `half_g`: the ray holds no material on that side.
std::optional<std::size_t> transition_end(const std::vector<ProbeSample>& smp, std::size_t peak, int step,
                                          double foot_g, double rise, double half_g) {
  std::size_t lowest = peak, i = peak;
  while (step < 0 ? i > 0 : i + 1 < smp.size()) {
    i = step < 0 ? i - 1 : i + 1;
    const double g = smp[i].g;
    if (!std::isfinite(g) || !std::isfinite(smp[i].s)) break;
    if (g < smp[lowest].g) lowest = i;
    if (g < foot_g) return i;
    if (g > smp[lowest].g + rise) return lowest;
  }
  if (smp[lowest].g >= half_g) return std::nullopt;
  return lowest;
}

// Half the top width: each corner as far from the apex as the nearer material (the one found
// where the ray holds only one), or, with neither, as far as the boundary's farthest sample.
double top_half_width(const ProbeResult& probe, double apex, double g_peak, const PlacementOptions& o) {
  const auto& smp = probe.samples;
  const ProbeFeature& b = probe.boundary;
  const double foot_g = o.foot_relative * g_peak, rise = o.valley_rise * g_peak, half_g = 0.5 * g_peak;
  double half = 2.0;
  bool found = false;
  for (const int step : {-1, +1})
    if (const auto end = transition_end(smp, b.index, step, foot_g, rise, half_g)) {
      half = std::min(half, std::abs(smp[*end].s - apex));
      found = true;
    }
  if (found) return half;
  half = 0.0;
  for (std::size_t i = b.begin; i < b.end; ++i) half = std::max(half, std::abs(smp[i].s - apex));
  return half;
}

// The inverted triangle over a boundary: apex at its mid value, top corners at the values of the
// two materials it separates (as far from the apex as the nearer of them, so both corners stay
// over the boundary's arch), g range from the boundary samples' g.
Triangle2D triangle_for(const ProbeResult& probe, const PlacementOptions& o) {
  const auto& smp = probe.samples;
  const ProbeFeature& b = probe.boundary;
  Triangle2D t;
  t.apex_s = b.s;  // the refined peak of g: the boundary's mid value
  double g_min = 1.0, g_max = 0.0;
  for (std::size_t i = b.begin; i < b.end; ++i) g_min = std::min(g_min, double(smp[i].g)), g_max = std::max(g_max, double(smp[i].g));
  t.g_lo = std::clamp(o.g_margin * g_min, 0.0, 1.0);
  t.g_hi = std::clamp(g_max / o.g_margin, std::max(t.g_lo, kMinWidgetExtent), 1.0);
  t.top_width = std::clamp(2.0 * top_half_width(probe, t.apex_s, g_max, o), o.min_top_width, 2.0);
  t.softness = 0.5;
  return t;
}

Gaussian2D gaussian_for(const ProbeResult& probe, const ProbeFeature& m, const PlacementOptions& o) {
  const auto& smp = probe.samples;
  double n = 0, ms = 0, mg = 0;
  for (std::size_t i = m.begin; i < m.end; ++i)
    if (std::isfinite(smp[i].s)) n += 1, ms += smp[i].s, mg += smp[i].g;
  Gaussian2D g;
  if (n == 0) {
    g.center_s = m.s, g.center_g = m.g;
    g.radius_s = o.min_radius_s, g.radius_g = o.min_radius_g;
    return g;
  }
  ms /= n, mg /= n;
  double vs = 0, vg = 0;
  for (std::size_t i = m.begin; i < m.end; ++i)
    if (std::isfinite(smp[i].s)) vs += (smp[i].s - ms) * (smp[i].s - ms), vg += (smp[i].g - mg) * (smp[i].g - mg);
  g.center_s = ms, g.center_g = mg;
  g.radius_s = std::max(o.min_radius_s, o.spread * std::sqrt(vs / n));
  g.radius_g = std::max(o.min_radius_g, o.spread * std::sqrt(vg / n));
  g.rotation_rad = 0.0;
  return g;
}

}  // namespace

std::optional<WidgetShape> shape_for_feature(const ProbeResult& probe, FeatureChoice choice, const PlacementOptions& o) {
  const bool boundary = probe.boundary.found() && (choice == FeatureChoice::Boundary || choice == FeatureChoice::First);
  if (boundary) return triangle_for(probe, o);
  if (choice == FeatureChoice::Boundary) return std::nullopt;
  if (probe.material.found()) return gaussian_for(probe, probe.material, o);
  return std::nullopt;
}

std::optional<EditAction> dual_domain_edit(const TfDocument& doc, const ProbeResult& probe, FeatureChoice choice,
                                           std::optional<WidgetId> target, const WidgetStyle& style,
                                           const PlacementOptions& o) {
  auto shape = shape_for_feature(probe, choice, o);
  if (!shape) return std::nullopt;
  if (target) {
    const Widget* w = doc.find(*target);
    if (!w) throw std::invalid_argument("dual_domain_edit: no widget with id " + std::to_string(*target));
    Widget moved = *w;
    // Moving a triangle onto a boundary keeps its edge softness.
    if (const auto* old = std::get_if<Triangle2D>(&w->shape))
      if (auto* t = std::get_if<Triangle2D>(&*shape)) t->softness = old->softness;
    moved.shape = *shape;
    return SetWidget{sanitized(moved)};
  }
  return AddWidget{sanitized(Widget{0, *shape, style})};
}

}  // namespace tfwb
