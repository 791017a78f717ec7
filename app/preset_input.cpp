// Presets from either format and the volume facts their tables need (app/preset_input.h).
#include "app/preset_input.h"

#include <algorithm>
#include <cstddef>
#include <iostream>
#include <utility>

#include "app/volume_args.h"
#include "classify/analysis/gradient.h"
#include "classify/analysis/gradient_percentile.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "widgets/strict_json.h"

namespace tfwb::app {

std::string read_text(const std::string& path) {
  const std::vector<std::byte> bytes = read_file_bytes(path);
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

PresetFormat detect_format(const std::string& text, const std::string& path) {
  const nlohmann::json root = parse_strict_json(text, path);  // malformed JSON: line and column
  if (looks_like_tfwb_preset(root)) return PresetFormat::Tfwb;
  if (looks_like_paraview_preset(root)) return PresetFormat::Paraview;
  throw Error(path, "", "neither a tfwb preset (no \"format\": \"tfwb-preset\") nor a ParaView preset "
                        "(no RGBPoints, Points or IndexedColors)");
}

void print_notes(const std::vector<std::string>& notes) {
  for (const std::string& n : notes) std::cerr << "tfwb: note: " << n << "\n";
}

VolumeFacts volume_facts(const std::string& spec, bool with_gradient_max) {
  VolumeFacts f;
  if (spec.empty()) return f;
  VolumeArgs args;
  args.spec = spec;
  const Volume v = args.load();
  const auto spacing = v.spacing_mm();
  f.l0_mm = std::min({spacing[0], spacing[1], spacing[2]});
  f.mean_spacing_mm = (spacing[0] + spacing[1] + spacing[2]) / 3.0;
  const ValueWindow w = v.default_window();
  if (w.hi > w.lo) f.window = w;
  if (with_gradient_max) f.gradient_max = streamed_gradient_percentile(v, kDefaultGradientPercentile);
  return f;
}

Preset read_any_preset(const std::string& path, const ParaViewImportOptions& pv_options) {
  const std::string text = read_text(path);
  if (detect_format(text, path) == PresetFormat::Tfwb) return preset_from_json(text, path);
  ParaViewImport imported = import_paraview_preset(text, path, pv_options);
  std::cerr << "tfwb: imported ParaView preset '" << imported.available[imported.index] << "' (" << imported.index + 1
            << " of " << imported.available.size() << " in " << path << ")\n";
  print_notes(imported.notes);
  return std::move(imported.preset);
}

}  // namespace tfwb::app
