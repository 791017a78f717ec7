#pragma once
// tfwb presets: a whole transfer function (TfDocument) with a name and a one-line description,
// as versioned JSON ("format": "tfwb-preset", "version": 1). The schema, field by field, is in
// presets/README.md.
//
// Loading checks everything (types, missing and unknown fields, ranges, shape kinds, sorted
// control points, the paint layer's size) and throws Error(file, JSON path, message), e.g.
// position "/widgets/2/style/opacity"; malformed JSON is reported as "line L, column C". The
// document is built aside and returned only when all of it is valid.
// Saving writes through write_file_atomic. save -> load -> save gives identical bytes: numbers are
// printed in their shortest form that reads back to the same double, keys in a fixed order, the
// paint layer as base64 of its float32 cells.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "widgets/tf_document.h"

namespace tfwb {

inline constexpr const char* kPresetFormat = "tfwb-preset";
inline constexpr int kPresetVersion = 1;

struct Preset {
  std::string name;         // non-empty, one line
  std::string description;  // one line (may be empty)
  TfDocument document;      // the editor state (selection, revision) is not saved
  bool operator==(const Preset&) const = default;
};

// Where a preset breaks the schema's rules: the JSON path and what is wrong ("" path: none).
struct PresetProblem {
  std::string path;
  std::string message;
  explicit operator bool() const { return !message.empty(); }
};
// The checks that do not depend on the JSON text: ranges, ordering, ids, sizes (what loading
// applies after parsing and saving before writing). The light direction must be unit length.
PresetProblem preset_problem(const Preset& preset);

// Text of the preset; throws Error(source, path, message) when preset_problem() finds one.
// The light direction is normalized first (the stored value then reads back bit-exactly).
std::string preset_to_json(const Preset& preset, const std::string& source = "");
// Throws Error(source, position, message); see the top of this file.
Preset preset_from_json(const std::string& text, const std::string& source);

// True when `root` is a JSON object with a "format" member: meant as a tfwb preset (format
// detection; preset_from_json then says whether it is a valid one).
bool looks_like_tfwb_preset(const nlohmann::json& root);

Preset load_preset(const std::filesystem::path& path);
void save_preset(const std::filesystem::path& path, const Preset& preset);

// Base64 (RFC 4648, with padding) of the document's paint cells as little-endian float32 in the
// order color r g b, alpha, indirect r g b, shading; value index fastest. Exposed for tests.
std::string encode_paint_cells(const PaintLayer& layer);

}  // namespace tfwb
