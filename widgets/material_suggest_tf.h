#pragma once
// Materials and boundaries found in the 2D histogram (classify/analysis/material_suggest.h) as an
// ordinary 2D transfer function: a Gaussian per material (centre (s, 0), radius sqrt 2 spread in
// s and the low-gradient band in g) and an inverted triangle per boundary (apex at the arch's
// midpoint (s_a + s_b) / 2, g = 0; at the arch's top g its base spans s_a .. s_b; cut off below
// the low-gradient band, or half the top when that is lower).
// Colours: evenly spaced hues, materials first. Opacities (for l0, one voxel: a thick material
// adds up): the materials by how common they are, geometrically from kCommonMaterialOpacity (the
// most common) to kRareMaterialOpacity (the rarest), the background (the lowest value when it
// also has the most voxels) 0; boundaries kBoundaryOpacity, those with the background
// kBackgroundBoundaryOpacity, so that the inner ones stay visible. Indirect attenuation half
// the opacity (grey), shading 1.
#include <optional>
#include <string>
#include <vector>

#include "classify/analysis/material_suggest.h"
#include "widgets/edit_action.h"
#include "widgets/preset_json.h"
#include "widgets/tf_document.h"

namespace tfwb {

inline constexpr double kCommonMaterialOpacity = 0.004;
inline constexpr double kRareMaterialOpacity = 0.3;
inline constexpr double kBoundaryOpacity = 0.3;
inline constexpr double kBackgroundBoundaryOpacity = 0.08;

struct SuggestedTf {
  MaterialSuggestion suggestion;
  std::vector<Widget> widgets;     // the materials by s, then the boundaries; ids 1, 2, ...
  std::vector<std::string> names;  // one per widget: "material 2 (s 0.31)",
                                   // "boundary between material 1 (s 0.02) and material 3 (s 0.55)"
};

// "material I (s S)", I counted from 1 in order of s, S with two decimals.
std::string material_name(const MaterialSuggestion& suggestion, std::size_t material);
std::string boundary_name(const MaterialSuggestion& suggestion, const SuggestedBoundary& boundary);

SuggestedTf suggested_tf(const MaterialSuggestion& suggestion, const SuggestOptions& options = {});

// From the analysis' 2D histogram over `window` (default: the volume's min..max). Throws
// std::invalid_argument for options with a problem.
SuggestedTf suggest_transfer_function(VolumeAnalysis& analysis, const SuggestOptions& options = {},
                                      const std::optional<ValueWindow>& window = std::nullopt);

// The document of the suggestion alone: the histogram's window, the widgets, nothing else.
TfDocument suggested_document(const SuggestedTf& tf);
// As a preset: named after the volume, the widgets' names in the description (shortened to the
// schema's 1000 bytes with "..." when there are many).
Preset suggested_preset(const SuggestedTf& tf, const std::string& volume_name);
// The suggestion as one edit of `current`: its window, widgets and 1D channels replaced by the
// suggestion's (the 1D channels and the paint layer emptied, so only the widgets classify),
// render settings and table sizes kept, selection cleared. Undo gives `current` back exactly.
ReplaceDocument suggest_edit(const TfDocument& current, const SuggestedTf& tf);

}  // namespace tfwb
