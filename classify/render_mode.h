#pragma once
// The render modes, declared once: the enum, and a table saying per mode its name (the word of the
// command line, presets and GUI scripts), its GUI label, what it can do (classify through a TF,
// half-angle lighting) and what data it reads. Local shading (--shade) applies to the modes that
// classify; iso is always shaded. The CLI, presets, the GUI and the renderer's plan checks read
// this table instead of listing modes of their own.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace tfwb {

enum class RenderMode {
  Post,      // post-classification: interpolate s, then look up the TF, 1D or 2D (seed ch. 15)
  Preint,    // pre-integrated slabs: (front s, back s[, mean g]) -> pre-integrated table (seed ch. 19-20)
  Preclass,  // pre-classification: TF at the voxels, then interpolate RGBA (seed Fig. 15.2, for comparison)
  Mip,       // maximum intensity projection m of s, premultiplied grey (m, m, m, m)
  Iso,       // shaded opaque iso-surface s = iso_value, found in slabs between slices
};

struct RenderModeInfo {
  RenderMode mode;
  const char* name;   // command line, preset and script word
  const char* label;  // GUI
  bool classifies;    // looks s (and g) up in a transfer function
  bool lightable;     // half-angle lighting: shadows and translucency (seed ch. 16.4-16.5)
  // What it reads besides the scalar volume (the TF where it classifies). Gradients: always
  // (iso's normals); the classifying modes need them too when shaded or with a 2D TF.
  bool needs_gradients;
  bool needs_preintegration;      // the pre-integrated table (or the TF's integrals)
  // The TF applied at the voxels and their classified colours interpolated (in the shader, from
  // the scalar texture): no reconstruction filter of s.
  bool classifies_voxels;
};

// In the enum's order: kRenderModes[i].mode == RenderMode(i) (checked below).
inline constexpr std::array<RenderModeInfo, 5> kRenderModes{{
    {RenderMode::Post, "post", "post-classification", true, true, false, false, false},
    {RenderMode::Preint, "preint", "pre-integrated", true, true, false, true, false},
    {RenderMode::Preclass, "preclass", "pre-classification", true, false, false, false, true},
    {RenderMode::Mip, "mip", "MIP", false, false, false, false, false},
    {RenderMode::Iso, "iso", "isosurface", false, false, true, false, false},
}};

constexpr bool render_modes_in_order() {
  for (std::size_t i = 0; i < kRenderModes.size(); ++i)
    if (static_cast<std::size_t>(kRenderModes[i].mode) != i) return false;
  return true;
}
static_assert(render_modes_in_order(), "kRenderModes lists every RenderMode once, in the enum's order");

constexpr const RenderModeInfo& mode_info(RenderMode mode) { return kRenderModes[static_cast<std::size_t>(mode)]; }
constexpr const char* mode_name(RenderMode mode) { return mode_info(mode).name; }
constexpr const char* mode_label(RenderMode mode) { return mode_info(mode).label; }
// Post, preint and preclass: the modes that classify s through a TF.
constexpr bool classifies(RenderMode mode) { return mode_info(mode).classifies; }
// Post and preint: the modes half-angle slicing draws with shadows and translucency.
constexpr bool lightable(RenderMode mode) { return mode_info(mode).lightable; }

// The names in the table's order.
inline constexpr std::array<const char*, kRenderModes.size()> kRenderModeNames = [] {
  std::array<const char*, kRenderModes.size()> names{};
  for (std::size_t i = 0; i < kRenderModes.size(); ++i) names[i] = kRenderModes[i].name;
  return names;
}();

// The mode named `name` (kRenderModes' names), or nothing.
std::optional<RenderMode> parse_mode(std::string_view name);

// The names of the modes for which `keep` holds (all modes for null), for messages and help:
// "post, preint or mip" with conjunction "or"; mode_list(" | ", " | ") gives "post | preint | mip".
std::string mode_list(std::string_view separator, std::string_view last_separator, bool (*keep)(RenderMode) = nullptr);
std::string mode_names(std::string_view conjunction = "or", bool (*keep)(RenderMode) = nullptr);

}  // namespace tfwb
