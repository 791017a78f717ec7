#pragma once
// Rasterization of a TF document into classify's lookup tables.
//
// Contributors: the 1D control-point TF, every widget, the paint layer. Each gives, at (s, g),
// an opacity a_k, an indirect attenuation i_k (per channel), a colour c_k and a shading weight
// h_k. For a widget, a_k = opacity * f, i_k = indirect * f (f its shape function), c_k its
// colour (or the colour channel at s with use_color_map), h_k its shading weight.
// They combine ORDER INDEPENDENTLY (symmetric in the contributors):
//   alpha    = 1 - prod_k (1 - a_k)          attenuations: transmittances multiply
//   indirect = 1 - prod_k (1 - i_k)          per channel
//   color    = sum_k a_k c_k / sum_k a_k     appearance: opacity-weighted mean
//   shading  = sum_k a_k h_k / sum_k a_k
// Where sum_k a_k = 0, colour and shading are those of the 1D channels at s.
// The 1D table combines the 1D contributors (control points, 1D widgets); the 2D table combines
// all of them, 1D ones constant along g: wherever no 2D widget or paint reaches, every row of
// the 2D table equals the 1D table.
// With faux shading, each contributor's colour is scaled by its own opacity profile first
// (widgets: f; control points: opacity(s) / max opacity; paint: alpha / max alpha).
#include <cstddef>

#include "classify/tf/tf_table.h"
#include "widgets/tf_document.h"

namespace tfwb {

// `l0` goes into the table (reference length of its opacities, mm). Sizes must be in [2, 4096]
// (std::invalid_argument otherwise).
TfTable1D rasterize_1d(const TfDocument& doc, std::size_t entries, double l0 = 1.0);
TfTable2D rasterize_2d(const TfDocument& doc, std::size_t value_bins, std::size_t gradient_bins, double l0 = 1.0);

// Whether the document classifies by gradient magnitude too: a 2D widget or the paint layer
// contributes. Otherwise its 2D table is its 1D table repeated along g, and the 1D table serves.
bool needs_2d_table(const TfDocument& doc);

// At the document's own resolution, for l0 = 1.
inline TfTable1D rasterize_1d(const TfDocument& doc) { return rasterize_1d(doc, doc.resolution.entries_1d); }
inline TfTable2D rasterize_2d(const TfDocument& doc) {
  return rasterize_2d(doc, doc.resolution.value_bins, doc.resolution.gradient_bins);
}

}  // namespace tfwb
