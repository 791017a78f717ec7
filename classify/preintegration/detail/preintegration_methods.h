#pragma once
// Internal to pre-integration: the three methods fill a chosen set of table entries, so a full
// build and a local update (seed 19.1) run the same code. Not part of the renderer's API.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "classify/preintegration/detail/preintegration_slabs.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/optical_model.h"

namespace tfwb::preint {

// Off-diagonal entries whose segment crosses a bin in [bin_lo, bin_hi] and diagonal entries of
// the nodes [node_lo, node_hi] (bin m joins node m and m + 1). Empty ranges have lo > hi.
// `indirect` false: the TF's indirect channels are zero and so are the selected entries', so
// a method may leave them as they are (the Exact method then neither composes nor stores them).
struct EntrySelection {
  std::size_t bin_lo = 1, bin_hi = 0, node_lo = 1, node_hi = 0;
  bool indirect = true;

  static EntrySelection all(std::size_t n) { return {0, n - 2, 0, n - 1}; }
  // Does the segment between nodes lo < hi (bins lo .. hi-1) cross a selected bin?
  bool segment(std::size_t lo, std::size_t hi) const { return lo <= bin_hi && hi - 1 >= bin_lo && bin_lo <= bin_hi; }
  bool node(std::size_t i) const { return node_lo <= i && i <= node_hi; }
};

// The first and last node (of the first min(size) nodes) at which two TFs differ in a
// pre-integrated channel (colour, alpha, indirect; not shading); nullopt when they do not.
struct NodeRange {
  std::size_t first = 0, last = 0;
};
std::optional<NodeRange> changed_nodes(const TfTable1D& before, const TfTable1D& after);

// Does any entry of `tf` have a non-zero indirect attenuation?
bool has_indirect(const TfTable1D& tf);

// Throws tfwb::Error for a TF pre-integration cannot take (see build_preintegration_table).
void check_tf(const TfTable1D& tf);

// 1 - exp(-depth), skipping the call for the common transparent channel.
inline double opacity_from_depth(double depth) { return depth > 0.0 ? -std::expm1(-depth) : 0.0; }

// The single-value slab (s_f == s_b): alpha = 1 - exp(-tau D), C = c alpha, via optical_model.h.
PreintegratedSample single_value(const TfSample& sample, double l0, double length);
// Stores one entry's colour, opacity and optical depth as floats, clamping away rounding (C to
// [0, alpha], alpha to [0, 1], the depth to [0, the TF's largest extinction times D]), leaving
// its indirect opacities as they are.
inline void store_direct(PreintegrationTable& table, std::size_t i_front, std::size_t i_back, const double* color,
                         double alpha, double depth) {
  alpha = std::clamp(alpha, 0.0, 1.0);
  const std::size_t k = table.index(i_front, i_back);
  float* rgba = &table.rgba[4 * k];
  for (int c = 0; c < 3; ++c) rgba[c] = static_cast<float>(std::clamp(color[c], 0.0, alpha));
  rgba[3] = static_cast<float>(alpha);
  const double max_depth = extinction_from_alpha(1.0, table.l0) * table.length;
  table.depth[k] = static_cast<float>(std::isnan(depth) ? max_depth : std::clamp(depth, 0.0, max_depth));
}
// The same with the indirect opacities (clamped to [0, 1]).
inline void store(PreintegrationTable& table, std::size_t i_front, std::size_t i_back, const double* color,
                  double alpha, double depth, const double* indirect) {
  store_direct(table, i_front, i_back, color, alpha, depth);
  float* ind = &table.indirect[3 * table.index(i_front, i_back)];
  for (int c = 0; c < 3; ++c) ind[c] = static_cast<float>(std::clamp(indirect[c], 0.0, 1.0));
}
inline void store(PreintegrationTable& table, std::size_t i_front, std::size_t i_back, const PreintegratedSample& v) {
  store(table, i_front, i_back, v.color.data(), v.alpha, v.depth, v.indirect.data());
}
void fill_diagonal(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel);
// The selected entries by the table's method (diagonal included): what a build and an update run.
// `tf` must be valid and of the table's size and l0. `slabs` (Exact only; may be null) holds the
// slabs of the TF the table was filled from last, or is not valid; afterwards it holds `tf`'s.
void fill(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel, ExactSlabCache* slabs = nullptr);

void fill_exact(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel, ExactSlabCache* slabs);
void fill_approximate(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel);
void fill_reference(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel);

// Reference slab of the segment from node coordinate u_front to u_back (u = s (N - 1)).
PreintegratedSample reference_segment(const TfTable1D& tf, double u_front, double u_back, double length);

}  // namespace tfwb::preint
