#pragma once
// Whole-table operations on TF lookup tables: opacity correction for a step length, the
// "default" 2D transfer function of seed Fig. 17.7, faux shading (seed Fig. 15.5) and the
// perceptual colour map they use. No GL here.
#include <array>
#include <cstddef>

#include "classify/tf/tf_table.h"

namespace tfwb {

// ---- Opacity correction -------------------------------------------------------------------
// alpha_D = 1 - (1 - alpha_l0)^(D / l0) = 1 - exp(-tau D)   (DESIGN.md optical model; seed ch. 2)
// for every entry; the result's l0 becomes `step_length` (same unit as the table's l0, mm).
// Alpha is clamped to kMaxOpacity before the logarithm, so alpha = 1 stays finite
// (1 - 1e-6 for D = l0). With `correct_indirect`, the indirect attenuation of each channel is
// corrected the same way (it is an attenuation per l0 as well, seed eq. 16.12).
// Throws std::invalid_argument unless step_length > 0 and finite.
TfTable1D opacity_corrected(const TfTable1D& table, double step_length, bool correct_indirect = true);
TfTable2D opacity_corrected(const TfTable2D& table, double step_length, bool correct_indirect = true);

// ---- A table from a function --------------------------------------------------------------
// n >= 2 nodes at s_i = i / (n - 1), node i being sample(s_i) (a TfSample), with reference length
// l0: the TFs that code makes (tests, benchmarks, the CLI's built-in ones) without repeating
// the loop.
template <class Sample>
TfTable1D sampled_tf(std::size_t n, double l0, Sample&& sample) {
  TfTable1D tf;
  tf.l0 = l0;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) tf.entries[i] = sample(static_cast<double>(i) / static_cast<double>(n - 1));
  return tf;
}

// ---- Perceptual colour map ----------------------------------------------------------------
// A perceptually uniform sequential map (viridis, sampled at 17 nodes, linear in between)
// over t in [0, 1], clamped.
std::array<float, 3> perceptual_color(double t);

// ---- The default transfer function (seed 17.3, Fig. 17.7) ----------------------------------
// "Assigning higher opacity to higher gradient magnitudes and varying color based on data value"
// shows most structures of an unknown volume at once:
//   alpha(s, g) = peak_opacity * clamp((g - g_start) / (1 - g_start), 0, 1)
//   color(s)    = perceptual_color(color_lo + (color_hi - color_lo) s)
//   indirect    = indirect_fraction * alpha (grey), shading = 1.
// Homogeneous regions (g < g_start: air, material interiors) stay transparent; boundaries show
// with a colour that tells their value.
struct DefaultTfParams {
  double peak_opacity = 0.3;       // alpha at g = 1, for l0
  double g_start = 0.05;           // alpha is 0 up to this normalized gradient magnitude
  double color_lo = 0.15;          // part of the colour map used: skips viridis' darkest blue,
  double color_hi = 1.0;           //   which a black background would hide
  double indirect_fraction = 0.5;  // indirect attenuation relative to alpha (seed: alpha_i <= alpha)
};
TfTable2D make_default_tf_2d(std::size_t value_bins = 256, std::size_t gradient_bins = 128,
                             const DefaultTfParams& params = {});

// ---- Faux shading (seed 15, Fig. 15.5) ------------------------------------------------------
// "Forcing the color to ramp to black proportionally to the alpha ramping to zero":
//   c' = c * min(1, alpha / reference_alpha).
// Dark colour only at low opacity, so it accumulates only where rays graze a feature: silhouettes.
inline std::array<float, 3> faux_shaded(const std::array<float, 3>& color, float profile) {
  const float p = profile < 0.f ? 0.f : (profile > 1.f ? 1.f : profile);
  return {color[0] * p, color[1] * p, color[2] * p};
}
// The table form: reference_alpha <= 0 means "the table's maximum alpha" (a table without any
// opacity is left unchanged).
void apply_faux_shading(TfTable1D& table, float reference_alpha = 0.f);
void apply_faux_shading(TfTable2D& table, float reference_alpha = 0.f);

}  // namespace tfwb
