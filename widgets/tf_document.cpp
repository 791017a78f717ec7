#include "widgets/tf_document.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "classify/tf/tf_builders.h"

namespace tfwb {

const Widget* TfDocument::find(WidgetId id) const {
  for (const Widget& w : widgets)
    if (w.id == id) return &w;
  return nullptr;
}

Widget* TfDocument::find(WidgetId id) { return const_cast<Widget*>(std::as_const(*this).find(id)); }

std::optional<std::size_t> TfDocument::z_index(WidgetId id) const {
  for (std::size_t i = 0; i < widgets.size(); ++i)
    if (widgets[i].id == id) return i;
  return std::nullopt;
}

WidgetId TfDocument::next_widget_id() const {
  WidgetId m = 0;
  for (const Widget& w : widgets) m = std::max(m, w.id);
  return m + 1;
}

bool TfDocument::is_selected(WidgetId id) const {
  return std::find(selection.begin(), selection.end(), id) != selection.end();
}

bool TfDocument::operator==(const TfDocument& o) const {
  const bool same_window = window.has_value() == o.window.has_value() &&
                           (!window || (window->lo == o.window->lo && window->hi == o.window->hi));
  return same_window && channels == o.channels && widgets == o.widgets && paint == o.paint &&
         resolution == o.resolution && faux_shading == o.faux_shading && render == o.render && y_axis == o.y_axis &&
         selection == o.selection;
}

std::string document_problem(const TfDocument& doc) {
  if (doc.window && !(std::isfinite(doc.window->lo) && std::isfinite(doc.window->hi) && doc.window->hi > doc.window->lo))
    return "value window must be finite with hi > lo";
  for (Channel c : kAllChannels)
    if (std::string p = channel_problem(doc.channels.points(c), c); !p.empty()) return p;
  std::set<WidgetId> ids;
  for (std::size_t i = 0; i < doc.widgets.size(); ++i) {
    const Widget& w = doc.widgets[i];
    const std::string where = "widget " + std::to_string(i) + ": ";
    if (w.id == 0) return where + "id 0 is reserved";
    if (!ids.insert(w.id).second) return where + "id " + std::to_string(w.id) + " is used twice";
    if (std::string p = widget_problem(w); !p.empty()) return where + p;
  }
  for (WidgetId id : doc.selection)
    if (!ids.count(id)) return "selection names widget id " + std::to_string(id) + ", which does not exist";
  const TableResolution& r = doc.resolution;
  for (std::size_t n : {r.entries_1d, r.value_bins, r.gradient_bins})
    if (n < kMinTableSize || n > kMaxTableSize) return "table resolution " + std::to_string(n) + " is outside [2, 4096]";
  const PaintLayer& p = doc.paint;
  if (p.cells.size() != p.width * p.height || (!p.cells.empty() && (p.width < 2 || p.height < 2)))
    return "paint layer size " + std::to_string(p.width) + " x " + std::to_string(p.height) + " does not match its " +
           std::to_string(p.cells.size()) + " cells";
  return {};
}

TfDocument default_document() {
  const DefaultTfParams p;  // the parameters make_default_tf_2d() uses by default
  TfDocument doc;
  // Colour channel: the colour map t = lo + (hi - lo) s at s = 0, at each node of the map
  // inside (lo, hi) and at s = 1; piecewise linear, as the map itself.
  auto add_color = [&](double s) {
    const auto c = perceptual_color(p.color_lo + (p.color_hi - p.color_lo) * s);
    doc.channels.color.push_back({s, {c[0], c[1], c[2]}});
  };
  add_color(0.0);
  constexpr int kNodes = 16;  // perceptual_color's node spacing is 1 / 16
  for (int k = 0; k <= kNodes; ++k) {
    const double t = static_cast<double>(k) / kNodes;
    if (t > p.color_lo && t < p.color_hi) add_color((t - p.color_lo) / (p.color_hi - p.color_lo));
  }
  add_color(1.0);
  // Opacity rising with g: a gradient ramp over all of s, coloured by the map.
  Widget ramp;
  ramp.id = 1;
  ramp.shape = Ramp2D{0.0, 1.0, p.g_start, 1.0, RampAxis::Gradient, false};
  ramp.style.opacity = p.peak_opacity;
  const double ind = p.indirect_fraction * p.peak_opacity;
  ramp.style.indirect = {ind, ind, ind};
  ramp.style.shading = 1.0;
  ramp.style.use_color_map = true;
  doc.widgets.push_back(ramp);
  return doc;
}

}  // namespace tfwb
