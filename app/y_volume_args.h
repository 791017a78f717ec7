#pragma once
// --y-volume FILE: the second volume whose values are the 2D TF's y axis instead of the gradient
// magnitude (multivariate TFs, docs/multivariate.md), for the commands that take one.
#include <CLI/CLI.hpp>

#include <memory>
#include <optional>
#include <string>

#include "classify/volume.h"
#include "widgets/preset_json.h"

namespace tfwb::app {

struct YVolumeArgs {
  std::string path;  // empty: the y axis is the gradient magnitude

  void add_to(CLI::App& command);
  bool given() const { return !path.empty(); }
  // Loads the y volume and checks that it lies on `primary`'s grid; throws tfwb::Error naming
  // the y file. Null when no y volume was given.
  std::shared_ptr<const Volume> load(const Volume& primary) const;
  // The y axis' name for labels and messages: the file's name without its folders.
  std::string name() const;
  // The y range a preset's 2D TF asks for (its y_axis a volume), else none (the y volume's
  // min..max). Throws tfwb::Error naming `preset_path` and /y_axis when the preset reads y from
  // a volume and no y volume was given; notes on stderr when a y volume meets a preset made over
  // g, or a volume of another name than the preset's.
  std::optional<ValueWindow> preset_y_range(const std::optional<Preset>& preset, const std::string& preset_path) const;
  // The document's y axis for a preset saved with this y volume over `range`.
  TfYAxis axis(const ValueWindow& range) const { return {name(), range}; }
};

}  // namespace tfwb::app
