#pragma once
// Reading a preset from either format (tfwb's JSON or ParaView's colour-map JSON, told apart by
// content) and the volume facts a TF's tables need without a renderer (l0, window): what
// `tfwb preset` and `tfwb preintegrate` share.
#include <optional>
#include <string>
#include <vector>

#include "classify/volume.h"
#include "widgets/paraview_preset.h"
#include "widgets/preset_json.h"

namespace tfwb::app {

enum class PresetFormat { Tfwb, Paraview };

// The whole file as text; throws tfwb::Error naming it when it cannot be read.
std::string read_text(const std::string& path);
// The format from the content: a JSON object with "format", or ParaView's layout. Throws
// tfwb::Error for malformed JSON (line and column) or neither layout.
PresetFormat detect_format(const std::string& text, const std::string& path);
// "tfwb: note: ..." on stderr, one line each.
void print_notes(const std::vector<std::string>& notes);

struct VolumeFacts {
  double l0_mm = 1.0;                 // smallest spacing
  double mean_spacing_mm = 1.0;       // the mean of the three spacings
  std::optional<ValueWindow> window;  // min..max
  double gradient_max = 0.0;          // g_max (tfwb's gradient normalization), when asked for
};
// The facts of the volume `spec` names (tfwb's volume syntax); defaults for an empty spec.
// `with_gradient_max` adds g_max (one streamed pass over the gradients).
VolumeFacts volume_facts(const std::string& spec, bool with_gradient_max = false);

// A preset from either format; ParaView files become tfwb presets (notes on stderr).
Preset read_any_preset(const std::string& path, const ParaViewImportOptions& pv_options);

}  // namespace tfwb::app
