#pragma once
// The options `tfwb gallery` and `tfwb bench gallery` share: how many TFs, how many shown, the
// seed, the thumbnails' size and rate, perturbation or placements, and the GalleryOptions they
// make (scene/gallery.h).
#include <cstdint>

#include <CLI/CLI.hpp>

#include "scene/gallery.h"

namespace tfwb::app {

struct GallerySamplingArgs {
  int count = 64;
  int clusters = 8;
  std::uint64_t seed = 1;
  int size = 128;
  double slices_per_voxel = GalleryOptions{}.slices_per_voxel;
  bool placements = false;

  void add_to(CLI::App& command);
  // Throws Error naming the first option with a problem (gallery_options_problem).
  GalleryOptions options() const;
};

}  // namespace tfwb::app
