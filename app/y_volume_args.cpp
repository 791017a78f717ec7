#include "app/y_volume_args.h"

#include <filesystem>
#include <iostream>

#include "classify/analysis/y_axis.h"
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

}  // namespace tfwb::app
