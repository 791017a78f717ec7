// Importing ParaView presets (paraview_preset.h): the file's list of presets, the chosen one read
// and sampled into tfwb's channels over the value window, with notes on what was approximated.
// Export is in paraview_preset_export.cpp.
#include "widgets/paraview_preset.h"

#include <algorithm>
#include <cmath>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/tf/optical_model.h"
#include "widgets/paraview_interpolation.h"
#include "widgets/paraview_polyline.h"
#include "widgets/paraview_preset_read.h"
#include "widgets/paraview_text.h"
#include "widgets/rasterize.h"
#include "widgets/strict_json.h"

namespace tfwb {

using json = nlohmann::json;
using namespace paraview_detail;

bool looks_like_paraview_preset(const json& root) {
  auto one = [](const json& o) {
    return o.is_object() && (o.contains("RGBPoints") || o.contains("Points") || o.contains("IndexedColors"));
  };
  if (root.is_array()) return !root.empty() && std::all_of(root.begin(), root.end(), one);
  return one(root);
}

namespace {

// The window: the user's, else the preset's range over both functions (finite and not one value).
ValueWindow preset_window(const PvPreset& pv, const ParaViewImportOptions& options, const std::string& source,
                          const std::string& position) {
  if (options.window) return *options.window;
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL;
  for (const auto& c : pv.colors) x_lo = std::min(x_lo, c.x), x_hi = std::max(x_hi, c.x);
  for (const auto& o : pv.opacities) x_lo = std::min(x_lo, o.x), x_hi = std::max(x_hi, o.x);
  if (!(x_hi > x_lo))
    throw Error(source, position, "the preset spans the single value " + format_number(x_lo) + "; give a value window for it");
  if (!std::isfinite(x_hi - x_lo))
    throw Error(source, position,
                "the preset's range " + format_number(x_lo) + " to " + format_number(x_hi) +
                    " is too wide: its width overflows a double; give a value window for it");
  return {x_lo, x_hi};
}

}  // namespace

ParaViewImport import_paraview_preset(const std::string& text, const std::string& source,
                                      const ParaViewImportOptions& options) {
  if (!(options.l0_mm > 0.0) || !std::isfinite(options.l0_mm) || !(options.unit_distance_mm > 0.0) ||
      !std::isfinite(options.unit_distance_mm))
    throw Error(source, "", "the reference length l0 and ParaView's unit distance must be positive");
  if (options.window && !(options.window->hi > options.window->lo && std::isfinite(options.window->lo) &&
                          std::isfinite(options.window->hi)))
    throw Error(source, "", "the value window must be finite with hi > lo");
  if (options.rescale && !options.window) throw Error(source, "", "rescaling a ParaView preset needs a value window");

  const json root = parse_strict_json(text, source);
  const JsonNode top(root, "", source);
  std::vector<JsonNode> entries;
  if (root.is_array()) {
    if (root.empty()) top.fail("the file holds an empty list of presets");
    for (std::size_t i = 0; i < root.size(); ++i) entries.push_back(top.at(i));
  } else if (root.is_object()) {
    entries.push_back(top);
  } else {
    top.fail("a ParaView preset file is a JSON array of presets or one preset object, got " + json_type_phrase(root));
  }
  ParaViewImport result;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const json& e = entries[i].value();
    result.available.push_back(e.is_object() && e.contains("Name") && e["Name"].is_string()
                                   ? e["Name"].get<std::string>()
                                   : "(preset " + std::to_string(i + 1) + ")");
  }
  if (!options.name.empty()) {
    const auto it = std::find(result.available.begin(), result.available.end(), options.name);
    if (it == result.available.end()) {
      std::string list;
      for (std::size_t i = 0; i < result.available.size() && i < 20; ++i)
        list += (i ? ", '" : "'") + result.available[i] + "'";
      if (result.available.size() > 20) list += ", ...";
      throw Error(source, "", "no preset named '" + options.name + "' in this file; it holds " + list);
    }
    result.index = static_cast<std::size_t>(it - result.available.begin());
  }
  PvPreset pv = read_pv_preset(entries[result.index], result.notes);
  const std::string display_name = pv.name.empty() ? result.available[result.index] : pv.name;

  const ValueWindow window = preset_window(pv, options, source, entries[result.index].position());
  if (options.rescale) {
    pv.colors = rescaled(pv.colors, pv.log_scale, window);
    pv.opacities = rescaled(pv.opacities, pv.log_scale, window);
    pv.log_scale = false;
  }

  TfDocument doc;
  doc.window = window;
  // The largest difference between tfwb's channels and ParaView's functions, measured densely
  // over the window (off the nodes themselves, where a step's side is a convention), for the notes.
  const auto measured = [&](auto&& difference) {
    constexpr int kSamples = 20011;
    double worst = 0.0;
    for (int i = 1; i < kSamples; ++i) {
      const double s = double(i) / kSamples;
      worst = std::max(worst, difference(s, window.lo + s * (window.hi - window.lo)));
    }
    return " (measured max deviation " + format_number(std::round(worst * 1e6) / 1e6) + ")";
  };
  if (!pv.colors.empty()) {
    const Polyline color = color_polyline(pv);
    doc.channels.color = to_control_points(color, window, false);
    if (pv.space != PvColorSpace::Rgb || pv.log_scale)
      result.notes.push_back(std::string(space_label(pv.space)) + (pv.log_scale ? " (log-scale)" : "") +
                             " colour interpolation sampled into " + std::to_string(doc.channels.color.size()) +
                             " RGB points within " + format_number(kPvColorTolerance) + " per channel" +
                             measured([&](double s, double x) {
                               return max_difference(evaluate(doc.channels.color, Channel::Color, s),
                                                     pv_color_at(pv.colors, x, pv.space, pv.hsv_wrap, pv.log_scale));
                             }));
  }
  if (!pv.opacities.empty()) {
    const Polyline opacity = opacity_polyline(pv, options.l0_mm, options.unit_distance_mm);
    doc.channels.opacity = to_control_points(opacity, window, true);
    const bool shaped = std::any_of(pv.opacities.begin(), pv.opacities.end() - 1,
                                    [](const PvOpacityNode& o) { return o.midpoint != 0.5 || o.sharpness != 0.0; });
    const bool converted = options.l0_mm != options.unit_distance_mm;
    if (shaped || converted || pv.log_scale) {
      std::string what = shaped ? "opacity midpoint/sharpness curves" : "opacity";
      if (converted)
        what += " converted from ParaView's unit distance " + format_number(options.unit_distance_mm) +
                " mm to tfwb's l0 = " + format_number(options.l0_mm) + " mm (alpha = 1 - (1 - alpha_pv)^" +
                format_number(options.l0_mm / options.unit_distance_mm) + ")";
      result.notes.push_back(what + " sampled into " + std::to_string(doc.channels.opacity.size()) + " points within " +
                             format_number(kPvOpacityTolerance) + measured([&](double s, double x) {
                               const double pv_alpha = pv_opacity_at(pv.opacities, x, pv.log_scale);
                               const double want = converted ? corrected_alpha(pv_alpha, options.unit_distance_mm, options.l0_mm)
                                                             : pv_alpha;
                               return std::abs(evaluate(doc.channels.opacity, Channel::Opacity, s)[0] - want);
                             }));
    }
  } else {
    result.notes.push_back("the preset has no opacity Points: tfwb's opacity channel is left empty (transparent)");
  }
  if (pv.colors.empty()) result.notes.push_back("the preset has no RGBPoints: the colour channel is left empty (white)");
  if (const std::string p = document_problem(doc); !p.empty())
    throw Error(source, entries[result.index].position(), "the imported transfer function is invalid: " + p);

  result.preset.name = one_line(display_name.empty() ? "ParaView preset" : display_name, 200);
  std::string description = "Imported from the ParaView preset '" + display_name + "' (" + pv.space_name + " colour space";
  if (!pv.creator.empty()) description += ", by " + pv.creator;
  description += ")";
  result.preset.description = one_line(description, 1000);
  result.preset.document = std::move(doc);
  return result;
}

ParaViewImport load_paraview_preset(const std::filesystem::path& path, const ParaViewImportOptions& options) {
  const std::vector<std::byte> bytes = read_file_bytes(path);
  return import_paraview_preset(std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path.string(),
                                options);
}

}  // namespace tfwb
