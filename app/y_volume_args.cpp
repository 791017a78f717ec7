// --y-volume FILE and a preset's y axis (app/y_volume_args.h).
#include "app/y_volume_args.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "classify/analysis/y_axis.h"
#include "classify/error.h"
#include "classify/io/volume_io.h"
#include "scene/progress.h"

namespace tfwb::app {

void YVolumeArgs::add_to(CLI::App& command) {
  command.add_option("--y-volume", path,
                     "A second volume on the same grid whose values are the 2D TF's y axis instead of the gradient "
                     "magnitude (over its min..max)");
}

std::shared_ptr<const Volume> YVolumeArgs::load(const Volume& primary) const {
  if (path.empty()) return nullptr;
  Volume y = [&] {
    ProgressLine progress("loading " + path);
    LoadOptions options;
    options.read.progress = progress.callback();
    return load_volume(path, options);
  }();
  for (const std::string& note : y.metadata().notes) std::cerr << "tfwb: note: " << note << "\n";
  check_y_volume_grid(primary, y, path);
  return std::make_shared<const Volume>(std::move(y));
}

std::string YVolumeArgs::name() const { return std::filesystem::path(path).filename().string(); }

std::optional<ValueWindow> YVolumeArgs::preset_y_range(const std::optional<Preset>& preset,
                                                       const std::string& preset_path) const {
  if (!preset) return std::nullopt;
  const TfYAxis& axis = preset->document.y_axis;
  if (axis.is_gradient()) {
    if (given())
      std::cerr << "tfwb: note: " << preset_path << " was made over the gradient magnitude; its 2D TF now reads y of "
                << name() << " (over its min..max) instead\n";
    return std::nullopt;
  }
  char range[96];
  std::snprintf(range, sizeof range, "[%g, %g]", axis.range.lo, axis.range.hi);
  if (!given())
    throw Error(preset_path, "/y_axis",
                "this preset's 2D TF reads y from a second volume (" + axis.volume + " over " + range +
                    "), not the gradient magnitude: give that volume with --y-volume FILE");
  if (name() != axis.volume)
    std::cerr << "tfwb: note: " << preset_path << " was made over " << axis.volume << "; taking " << name()
              << " over the preset's range " << range << "\n";
  return axis.range;
}

}  // namespace tfwb::app
