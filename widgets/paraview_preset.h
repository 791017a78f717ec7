#pragma once
// Exchange with ParaView's colour-map presets (the JSON its "Choose Preset" dialog imports and
// exports: an array of objects, or one object, each with Name, ColorSpace, RGBPoints as
// (x, r, g, b) quadruples, Points as (x, alpha, midpoint, sharpness) quadruples, NanColor, ...).
//
// Import. ParaView positions x are data values; tfwb's control points sit at s in [0, 1] over the
// document's value window, which becomes the preset's range (first..last x of both functions)
// unless options.window is given. With options.rescale the preset's own range is stretched onto
// the window instead (what ParaView does when it applies a preset to data). Colours in a space
// other than RGB, opacity segments with midpoint/sharpness other than (0.5, 0) and the opacity
// mapping below are sampled adaptively into piecewise-linear points within kPvColorTolerance /
// kPvOpacityTolerance of ParaView's function (steps stay exact steps).
// Opacity: ParaView's alpha is per unit distance (ScalarOpacityUnitDistance, 1 world unit = 1 mm
// by default); tfwb's alpha is per l0 (the volume's smallest spacing), so
//   alpha_tfwb = 1 - (1 - alpha_pv)^(l0 / unit_distance)          (DESIGN.md opacity correction)
// and its inverse on export. Categorical presets (IndexedColors) are refused.
//
// Export writes the 1D part (colour and opacity, "ColorSpace": "RGB") as a one-preset array and
// lists what ParaView cannot hold (2D widgets, paint, indirect and shading, render settings) in
// `notes` and in a "Comment" member (ParaView skips members that name no property, as it does
// its own presets' "Creator").
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "widgets/preset_json.h"

namespace tfwb {

inline constexpr double kPvColorTolerance = 1.0 / 512.0;  // max |error| per RGB channel
inline constexpr double kPvOpacityTolerance = 1e-3;       // max |error| of alpha

struct ParaViewImportOptions {
  std::string name;                   // the preset to take from a list; "" = the first
  std::optional<ValueWindow> window;  // the document's window in data units
  bool rescale = false;               // stretch the preset's range onto `window` (needs one)
  double l0_mm = 1.0;                 // tfwb's reference length: the volume's smallest spacing
  double unit_distance_mm = 1.0;      // ParaView's ScalarOpacityUnitDistance
};

struct ParaViewImport {
  Preset preset;
  std::size_t index = 0;               // of the imported preset in the file
  std::vector<std::string> available;  // the Name of every preset in the file, in order
  std::vector<std::string> notes;      // what was approximated or not carried over
};

// Throws Error(source, position, message): malformed JSON (line, column), an unknown --name
// (listing the names), a categorical preset, or a member of the wrong type or range (its JSON
// path, e.g. "/1/Points/6").
ParaViewImport import_paraview_preset(const std::string& text, const std::string& source,
                                      const ParaViewImportOptions& options = {});
ParaViewImport load_paraview_preset(const std::filesystem::path& path, const ParaViewImportOptions& options = {});

struct ParaViewExportOptions {
  std::optional<ValueWindow> window;  // used when the document has none (e.g. the volume's range)
  double l0_mm = 1.0;
  double unit_distance_mm = 1.0;
};

struct ParaViewExport {
  std::string text;                // the JSON file
  std::vector<std::string> notes;  // what did not carry over
};

ParaViewExport export_paraview_preset(const Preset& preset, const ParaViewExportOptions& options = {});

// A JSON array of objects, or an object, with RGBPoints, Points or IndexedColors (format detection).
bool looks_like_paraview_preset(const nlohmann::json& root);

}  // namespace tfwb
