// The suggested materials and boundaries as Gaussians and inverted triangles (material_suggest_tf.h).
#include "widgets/material_suggest_tf.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "widgets/paraview_interpolation.h"

namespace tfwb {
namespace {

constexpr std::size_t kNameBytes = 200, kDescriptionBytes = 1000;  // presets/README.md

std::string two_decimals(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  return text;
}

WidgetStyle style(double hue, double opacity) {
  WidgetStyle st;
  st.color = hsv_to_rgb({hue, 0.75, 1.0});
  st.opacity = opacity;
  st.indirect = {0.5 * opacity, 0.5 * opacity, 0.5 * opacity};
  st.shading = 1.0;
  return st;
}

// Per material, its opacity: by rank of the low-g voxel count among the materials other than
// the background, geometrically from kCommonMaterialOpacity (the most common) to
// kRareMaterialOpacity (the rarest); the background 0.
std::vector<double> material_opacities(const MaterialSuggestion& s) {
  const std::size_t k = s.materials.size();
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < k; ++i)
    if (i != s.background) order.push_back(i);
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return s.materials[a].voxels > s.materials[b].voxels; });
  std::vector<double> opacity(k, 0.0);
  for (std::size_t r = 0; r < order.size(); ++r) {
    const double f = order.size() > 1 ? static_cast<double>(r) / static_cast<double>(order.size() - 1) : 1.0;
    opacity[order[r]] = kCommonMaterialOpacity * std::pow(kRareMaterialOpacity / kCommonMaterialOpacity, f);
  }
  return opacity;
}

}  // namespace

std::string material_name(const MaterialSuggestion& suggestion, std::size_t material) {
  return "material " + std::to_string(material + 1) + " (s " + two_decimals(suggestion.materials.at(material).s) + ")";
}

std::string boundary_name(const MaterialSuggestion& suggestion, const SuggestedBoundary& boundary) {
  return "boundary between " + material_name(suggestion, boundary.a) + " and " + material_name(suggestion, boundary.b);
}

SuggestedTf suggested_tf(const MaterialSuggestion& suggestion, const SuggestOptions& options) {
  SuggestedTf tf;
  tf.suggestion = suggestion;
  const std::size_t count = suggestion.materials.size() + suggestion.boundaries.size();
  // The next widget: id and hue from its position.
  auto add = [&](const WidgetShape& shape, double opacity, std::string name) {
    const std::size_t i = tf.widgets.size();
    const double hue = 0.85 * static_cast<double>(i) / static_cast<double>(std::max<std::size_t>(count, 1));
    Widget w = sanitized(Widget{static_cast<WidgetId>(i + 1), shape, style(hue, opacity)});
    w.name = name.substr(0, kMaxWidgetNameBytes);
    tf.widgets.push_back(std::move(w));
    tf.names.push_back(std::move(name));
  };
  const std::vector<double> opacity = material_opacities(suggestion);
  for (std::size_t i = 0; i < suggestion.materials.size(); ++i) {
    const SuggestedMaterial& m = suggestion.materials[i];
    Gaussian2D g;
    g.center_s = m.s;
    g.center_g = 0.0;
    g.radius_s = std::max(std::sqrt(2.0) * m.spread_s, 2.0 * kMinWidgetExtent);
    g.radius_g = options.low_gradient;
    add(g, opacity[i], material_name(suggestion, i));
  }
  for (const SuggestedBoundary& b : suggestion.boundaries) {
    const double s_a = suggestion.materials[b.a].s, s_b = suggestion.materials[b.b].s;
    Triangle2D t;
    t.apex_s = b.apex_s;
    t.top_width = std::max(s_b - s_a, kMinWidgetExtent);
    t.g_hi = std::clamp(b.top_g, kMinWidgetExtent, 1.0);
    t.g_lo = std::min(options.low_gradient, 0.5 * t.g_hi);
    t.softness = 0.5;
    const bool with_background = b.a == suggestion.background || b.b == suggestion.background;
    add(t, with_background ? kBackgroundBoundaryOpacity : kBoundaryOpacity, boundary_name(suggestion, b));
  }
  return tf;
}

SuggestedTf suggest_transfer_function(VolumeAnalysis& analysis, const SuggestOptions& options,
                                      const std::optional<ValueWindow>& window) {
  return suggested_tf(suggest_materials(analysis, options, window), options);
}

TfDocument suggested_document(const SuggestedTf& tf) {
  TfDocument doc;
  doc.window = tf.suggestion.window;
  doc.widgets = tf.widgets;
  return doc;
}

Preset suggested_preset(const SuggestedTf& tf, const std::string& volume_name) {
  std::string description = "materials and boundaries from the 2D histogram:";
  for (std::size_t i = 0; i < tf.names.size(); ++i) {
    const std::string item = (i ? "; " : " ") + tf.names[i];
    if (description.size() + item.size() + 4 > kDescriptionBytes) {
      description += " ...";
      break;
    }
    description += item;
  }
  std::string name = "suggested for " + volume_name;
  if (name.size() > kNameBytes) {  // cut on a UTF-8 character's first byte
    std::size_t cut = kNameBytes;
    while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
    name.resize(cut);
  }
  return {name, description, suggested_document(tf)};
}

ReplaceDocument suggest_edit(const TfDocument& current, const SuggestedTf& tf) {
  TfDocument doc = current;
  doc.window = tf.suggestion.window;
  doc.channels = TfChannels1D{};
  doc.widgets = tf.widgets;
  doc.paint = PaintLayer{};
  doc.selection.clear();
  return ReplaceDocument{doc};
}

}  // namespace tfwb
