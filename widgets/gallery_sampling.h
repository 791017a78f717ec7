#pragma once
// The transfer functions of a design gallery (Marks et al. 1997): N documents sampled around a
// starting one, deterministic for a seed (std::mt19937_64, which the standard fixes bit for bit,
// and uniform numbers made from its bits here, not by a library's distribution).
//
// Perturb (around the start): every widget's shape parameters and opacity move within
//   positions (fields in [0, 1]: centres, apex, edges, g cut-offs)  + U(-position, +position)
//   extents (radii, widths)                                         * 2^U(-width_octaves, +width_octaves)
//   angles                                                          + U(-angle_rad, +angle_rad)
//   opacity                                                         * 2^U(-opacity_octaves, +opacity_octaves)
// and are then brought into their valid ranges (sanitized(): positions clamped to [0, 1],
// extents to at least kMinWidgetExtent, opacity to [0, 1]). Everything else of the document
// (channels, paint, window, render settings) stays the start's. A start without widgets has
// nothing to perturb and is sampled by placements.
//
// Placements (over the space of widget placements): the start's colour channel, window and
// render settings with its opacity channel, widgets and paint cleared, and 1 to max_widgets new
// widgets coloured by the colour channel, each a 1D Gaussian (centre U(0.05, 0.95), radius
// U(0.01, 0.08)) or a 2D triangle (apex U(0.05, 0.95), top width U(0.05, 0.4), cut-off
// U(0.02, 0.2), g top 1), opacity U(0.3, 1), indirect half the opacity (grey).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "widgets/tf_document.h"

namespace tfwb {

enum class GallerySamplingMode { Perturb, Placements };

struct GallerySampling {
  GallerySamplingMode mode = GallerySamplingMode::Perturb;
  int count = 64;
  std::uint64_t seed = 1;
  double position = 0.08;
  double width_octaves = 0.75;
  double angle_rad = 0.35;
  double opacity_octaves = 1.0;
  int max_widgets = 3;
};

// "" when the options can be sampled (count in [1, 4096], spreads finite and >= 0, max_widgets
// in [1, 16]), else a sentence naming the first one that is not.
std::string gallery_sampling_problem(const GallerySampling& sampling);

// `count` documents (std::invalid_argument when gallery_sampling_problem() finds one); each has
// its revision 0 and no selection.
std::vector<TfDocument> sample_gallery_tfs(const TfDocument& start, const GallerySampling& sampling);

// One widget perturbed as above, drawing from `rng`.
Widget perturbed_widget(const Widget& widget, const GallerySampling& sampling, std::mt19937_64& rng);

}  // namespace tfwb
