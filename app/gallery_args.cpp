#include "app/gallery_args.h"

#include "classify/error.h"

namespace tfwb::app {

void GallerySamplingArgs::add_to(CLI::App& command) {
  command.add_option("--count", count, "How many TFs to sample and render")->capture_default_str();
  command.add_option("--clusters", clusters, "How many of the most different to show")->capture_default_str();
  command.add_option("--seed", seed, "Seed of the sampling: the same seed gives the same gallery")->capture_default_str();
  command.add_option("--size", size, "Thumbnail width and height in pixels")->capture_default_str();
  command.add_option("--slices-per-voxel", slices_per_voxel, "The thumbnails' samples per voxel")->capture_default_str();
  command.add_flag("--placements", placements,
                   "Sample over widget placements (1D Gaussians and 2D triangles anywhere on the value range) instead "
                   "of perturbing the start's widgets");
}

GalleryOptions GallerySamplingArgs::options() const {
  GalleryOptions o;
  o.sampling.mode = placements ? GallerySamplingMode::Placements : GallerySamplingMode::Perturb;
  o.sampling.count = count;
  o.sampling.seed = seed;
  o.clusters = clusters;
  o.thumbnail_size = size;
  o.slices_per_voxel = slices_per_voxel;
  if (const std::string problem = gallery_options_problem(o); !problem.empty()) throw Error("", "", problem);
  return o;
}

}  // namespace tfwb::app
