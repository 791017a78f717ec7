#pragma once
// Internal to pre-integration: the three methods fill a chosen set of table entries, so a full
// build and a local update (seed 19.1) run the same code. Not part of the renderer's API.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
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

// 2^(i/32), i = 0..31, for opacity_from_depth_fast.
inline const std::array<double, 32> kExp2Fraction = [] {
  std::array<double, 32> t{};
  for (int i = 0; i < 32; ++i) t[static_cast<std::size_t>(i)] = std::exp2(i / 32.0);
  return t;
}();

// The same inline, in a third of the time, to a relative error below 3e-13 (float, which the
// tables store, has 6e-8): exp(-d) = 2^(j/32) exp(r), |r| <= ln 2 / 64, by a degree-5
// polynomial; below d = 1e-3 the series of 1 - exp(-d) (no cancellation). For the entries
// formed from a sum of depths, where the exp is most of an entry's cost (docs/preintegration.md).
inline double opacity_from_depth_fast(double depth) {
  if (!(depth > 0.0)) return 0.0;
  if (depth < 1e-3) return depth * (1.0 - depth * (0.5 - depth * (1.0 / 6.0 - depth * (1.0 / 24.0))));
  if (depth > 40.0) return 1.0;  // exp(-40) = 4e-18: 1 - exp(-d) rounds to 1
  constexpr double kScale = 32.0 / 0.69314718055994530942;  // 32 / ln 2
  constexpr double kStepHi = 0x1.62e42fefa3800p-6, kStepLo = 0x1.ef35793c7673p-50;  // ln 2 / 32, split
  constexpr double kRound = 0x1.8p52;  // adding and subtracting it rounds to the nearest integer
  const double jd = (-depth * kScale + kRound) - kRound;
  const double r = (-depth - jd * kStepHi) - jd * kStepLo;
  const auto j = static_cast<std::int64_t>(jd);  // -1847 .. 0
  const double p = 1.0 + r * (1.0 + r * (0.5 + r * (1.0 / 6.0 + r * (1.0 / 24.0 + r * (1.0 / 120.0)))));
  const std::uint64_t bits = static_cast<std::uint64_t>(1023 + (j >> 5)) << 52;  // 2^floor(j / 32)
  double scale;
  std::memcpy(&scale, &bits, sizeof scale);
  return 1.0 - p * (scale * kExp2Fraction[static_cast<std::size_t>(j & 31)]);
}

// The single-value slab (s_f == s_b): alpha = 1 - exp(-tau D), C = c alpha, via optical_model.h.
PreintegratedSample single_value(const TfSample& sample, double l0, double length);
// Stores one entry's colour and opacity as floats, clamping away rounding (C to [0, alpha],
// alpha to [0, 1]), leaving its indirect opacities as they are.
inline void store_rgba(float* rgba, const double* color, double alpha) {
  alpha = std::clamp(alpha, 0.0, 1.0);
  for (int c = 0; c < 3; ++c) rgba[c] = static_cast<float>(std::clamp(color[c], 0.0, alpha));
  rgba[3] = static_cast<float>(alpha);
}
// An entry's optical depth as stored: clamped to [0, the TF's largest extinction times D] (an
// underflowed transmittance's infinity, or NaN, to the largest).
inline const double kMaxDepthPerL0 = -std::log1p(-kMaxOpacity);  // 13.8
inline double max_depth(const PreintegrationTable& table) { return kMaxDepthPerL0 * table.length / table.l0; }
inline float stored_depth(double max_depth, double depth) {
  return static_cast<float>(std::isnan(depth) ? max_depth : std::clamp(depth, 0.0, max_depth));
}
// store_rgba and the entry's optical depth.
inline void store_direct(PreintegrationTable& table, std::size_t i_front, std::size_t i_back, const double* color,
                         double alpha, double depth) {
  const std::size_t k = table.index(i_front, i_back);
  store_rgba(&table.rgba[4 * k], color, alpha);
  table.depth[k] = stored_depth(max_depth(table), depth);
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
