// Writing a preset's 1D part as a ParaView preset file (paraview_preset.h): colour and opacity
// in data units, the opacity converted to ParaView's unit distance, and notes on what ParaView
// cannot hold.
#include <algorithm>
#include <cmath>

#include "classify/error.h"
#include "classify/tf/optical_model.h"
#include "widgets/paraview_polyline.h"
#include "widgets/paraview_preset.h"
#include "widgets/paraview_text.h"
#include "widgets/rasterize.h"
#include "widgets/strict_json.h"

namespace tfwb {
namespace {

using ojson = nlohmann::ordered_json;
using namespace paraview_detail;

Polyline polyline_of(const std::vector<ControlPoint>& points, Channel c) {
  Polyline p;
  for (const ControlPoint& cp : points) p.push_back({cp.s, cp.value});
  if (p.empty()) {
    const Rgb d = channel_default(c);
    p = {{0.0, d}, {1.0, d}};
  }
  // Both functions must span exactly [0, 1]: ParaView rescales each to the data range on its own.
  if (p.front().x > 0.0) p.insert(p.begin(), {0.0, p.front().v});
  if (p.back().x < 1.0) p.push_back({1.0, p.back().v});
  return p;
}

}  // namespace

ParaViewExport export_paraview_preset(const Preset& preset, const ParaViewExportOptions& options) {
  if (const PresetProblem problem = preset_problem(preset)) throw Error("", problem.path, problem.message);
  if (!(options.l0_mm > 0.0) || !std::isfinite(options.l0_mm) || !(options.unit_distance_mm > 0.0) ||
      !std::isfinite(options.unit_distance_mm))
    throw Error("", "", "the reference length l0 and ParaView's unit distance must be positive");
  const TfDocument& doc = preset.document;
  ParaViewExport result;
  ValueWindow window{0.0, 1.0};
  if (doc.window) {
    window = *doc.window;
  } else if (options.window) {
    window = *options.window;
  } else {
    result.notes.push_back("the preset has no value window: positions are s in [0, 1] (ParaView rescales a preset "
                           "to the data range when it applies it)");
  }

  // The 1D part: the colour and opacity channels, or the rasterized 1D table when 1D widgets
  // or faux shading take part in it (tfwb's table is linear between its entries).
  const bool has_1d_widgets = std::any_of(doc.widgets.begin(), doc.widgets.end(), [](const Widget& w) { return is_1d(w.shape); });
  Polyline color, opacity;
  if (has_1d_widgets || doc.faux_shading) {
    const TfTable1D table = rasterize_1d(doc, doc.resolution.entries_1d);
    for (std::size_t i = 0; i < table.size(); ++i) {
      const double s = double(i) / double(table.size() - 1);
      const TfSample& e = table.entries[i];
      color.push_back({s, {e.color[0], e.color[1], e.color[2]}});
      opacity.push_back({s, grey(e.alpha)});
    }
    color = simplified(color, 1.0 / 1024.0);
    opacity = simplified(opacity, 0.5 * kPvOpacityTolerance);
    result.notes.push_back(std::string("the 1D table (") + (has_1d_widgets ? "1D widgets" : "") +
                           (has_1d_widgets && doc.faux_shading ? " and " : "") + (doc.faux_shading ? "faux shading" : "") +
                           " included) was sampled into " + std::to_string(color.size()) + " colour and " +
                           std::to_string(opacity.size()) + " opacity points");
  } else {
    color = polyline_of(doc.channels.color, Channel::Color);
    opacity = polyline_of(doc.channels.opacity, Channel::Opacity);
  }
  // ParaView's alpha is per unit distance: alpha_pv = 1 - (1 - alpha_tfwb)^(unit / l0); the curve
  // between two tfwb points is no longer straight, so it is refined like an import.
  const bool same_length = options.l0_mm == options.unit_distance_mm;
  auto to_pv = [&](double a) { return same_length ? a : corrected_alpha(a, options.l0_mm, options.unit_distance_mm); };
  Polyline pv_opacity{{opacity.front().x, grey(to_pv(opacity.front().v[0]))}};
  for (std::size_t k = 0; k + 1 < opacity.size(); ++k) {
    const Sample &a = opacity[k], &b = opacity[k + 1];
    const Rgb fb = grey(to_pv(b.v[0]));
    if (same_length || !(b.x > a.x)) {
      pv_opacity.push_back({b.x, fb});
    } else {
      auto f = [&](double s) { return grey(to_pv(a.v[0] + (s - a.x) / (b.x - a.x) * (b.v[0] - a.v[0]))); };
      append_refined(f, a.x, grey(to_pv(a.v[0])), b.x, fb, kPvOpacityTolerance, pv_opacity);
    }
  }
  if (!same_length)
    result.notes.push_back("opacity converted from tfwb's l0 = " + format_number(options.l0_mm) +
                           " mm to ParaView's unit distance " + format_number(options.unit_distance_mm) + " mm");

  auto data_x = [&](double s) { return s >= 1.0 ? window.hi : window.lo + s * (window.hi - window.lo); };
  ojson rgb_points = ojson::array(), points = ojson::array();
  for (const Sample& c : color) {
    rgb_points.push_back(data_x(c.x));
    for (int k = 0; k < 3; ++k) rgb_points.push_back(std::clamp(c.v[k], 0.0, 1.0));
  }
  for (const Sample& o : pv_opacity) {
    points.push_back(data_x(o.x));
    points.push_back(std::clamp(o.v[0], 0.0, 1.0));
    points.push_back(0.5);
    points.push_back(0.0);
  }

  // What ParaView cannot hold.
  std::vector<std::string> lost;
  const auto n2d = std::count_if(doc.widgets.begin(), doc.widgets.end(), [](const Widget& w) { return !is_1d(w.shape); });
  if (n2d > 0) lost.push_back(std::to_string(n2d) + " 2D widget" + (n2d > 1 ? "s" : ""));
  if (!doc.paint.empty()) lost.push_back("the paint layer");
  if (!doc.channels.indirect.empty()) lost.push_back("the indirect (transport colour) channel");
  if (!doc.channels.shading.empty()) lost.push_back("the shading-weight channel");
  if (has_1d_widgets) lost.push_back("the 1D widgets' indirect and shading weights");
  lost.push_back("the render settings (mode, sampling, shading, lighting)");
  std::string lost_text;
  for (std::size_t i = 0; i < lost.size(); ++i) lost_text += (i ? (i + 1 == lost.size() ? " and " : ", ") : "") + lost[i];
  result.notes.push_back("not carried over to ParaView: " + lost_text);

  ojson entry = ojson::object();
  entry["Name"] = preset.name;
  entry["Creator"] = "tfwb";
  entry["Comment"] = one_line(preset.description + (preset.description.empty() ? "" : " ") +
                                  "(exported by tfwb; not carried over: " + lost_text + ")",
                              2000);
  entry["ColorSpace"] = "RGB";
  entry["RGBPoints"] = rgb_points;
  entry["Points"] = points;
  ojson file = ojson::array();
  file.push_back(entry);
  result.text = format_json(file);
  return result;
}

}  // namespace tfwb
