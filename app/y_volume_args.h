#pragma once
// --y-volume FILE: the second volume whose values are the 2D TF's y axis instead of the gradient
// magnitude (multivariate TFs, docs/multivariate.md), for the commands that take one.
#include <CLI/CLI.hpp>

#include <memory>
#include <string>

#include "classify/volume.h"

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
};

}  // namespace tfwb::app
