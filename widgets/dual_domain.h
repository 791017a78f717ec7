#pragma once
// Dual-domain interaction (seed 17.2, Fig. 17.5; Kniss et al.): point at a feature in the
// rendering, probe the ray there (classify/analysis/probe.h), and let the TF follow: a widget is created
// on, or moved to, the feature the ray hit.
//   boundary -> inverted triangle: apex at the boundary's mid value (the s where g peaks, which
//               for a blurred step lies halfway between the two materials), g range from the
//               boundary samples' g, top corners at the values of the two materials the
//               boundary separates, read along the ray where the transition around the g peak
//               ends on either side (g below foot_relative of the peak, or a valley), each
//               corner as far from the apex as the nearer material (the one material where
//               the ray ends inside the transition on the other side; the boundary's farthest
//               sample where it does on both): the triangle stays over the boundary's arch in
//               the 2D histogram instead of spilling over its neighbours;
//   material -> 2D Gaussian at the mean (s, g) of the material samples, radii from their
//               standard deviations.
#include <optional>

#include "classify/analysis/probe.h"
#include "widgets/edit_action.h"

namespace tfwb {

enum class FeatureChoice {
  First,     // the first feature along the ray (its first boundary, else a material change)
  Boundary,  // the first boundary
  Material,  // the material behind the first boundary
};

struct PlacementOptions {
  double spread = 2.0;           // Gaussian radii = spread * standard deviation
  double min_radius_s = 0.02;    // smallest Gaussian radii
  double min_radius_g = 0.04;
  double min_top_width = 0.04;   // smallest triangle top width
  double foot_relative = 0.25;   // the transition ends where g falls below this fraction of its peak
  double valley_rise = 0.1;      // ... or where g rises again by this fraction of the peak (a valley)
  double g_margin = 0.8;         // g_lo = g_margin * lowest boundary sample g, g_hi = highest / g_margin
};

// The shape covering the chosen feature, or nullopt when the probe found none.
std::optional<WidgetShape> shape_for_feature(const ProbeResult& probe, FeatureChoice choice,
                                             const PlacementOptions& options = {});

// The edit that makes the TF cover the feature: with `target` (an existing widget id), a
// SetWidget moving that widget onto it (kind adapted, id and style kept); without, an AddWidget
// of a new widget with `style`. nullopt when the probe found no such feature.
std::optional<EditAction> dual_domain_edit(const TfDocument& doc, const ProbeResult& probe, FeatureChoice choice,
                                           std::optional<WidgetId> target = std::nullopt,
                                           const WidgetStyle& style = {}, const PlacementOptions& options = {});

}  // namespace tfwb
