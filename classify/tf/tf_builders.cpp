#include "classify/tf/tf_builders.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "classify/tf/optical_model.h"

namespace tfwb {
namespace {

void check_step(double step_length) {
  if (!(std::isfinite(step_length) && step_length > 0.0))
    throw std::invalid_argument("opacity correction needs a positive, finite step length");
}

// alpha_D from alpha_l0 (DESIGN.md: tau = -ln(1 - min(alpha, 1 - 1e-6)) / l0, alpha_D = 1 - exp(-tau D)).
float corrected(float alpha, double l0, double step) {
  return static_cast<float>(corrected_alpha(static_cast<double>(alpha), l0, step));
}

void correct_entries(std::vector<TfSample>& entries, double l0, double step, bool indirect) {
  for (TfSample& e : entries) {
    e.alpha = corrected(e.alpha, l0, step);
    if (indirect)
      for (float& i : e.indirect) i = corrected(i, l0, step);
  }
}

float max_alpha(const std::vector<TfSample>& entries) {
  float m = 0.f;
  for (const TfSample& e : entries) m = std::max(m, e.alpha);
  return m;
}

void faux_shade_entries(std::vector<TfSample>& entries, float reference_alpha) {
  const float ref = reference_alpha > 0.f ? reference_alpha : max_alpha(entries);
  if (!(ref > 0.f)) return;
  for (TfSample& e : entries) e.color = faux_shaded(e.color, e.alpha / ref);
}

// viridis at t = i / 16 (matplotlib's map, as OpenCV tabulates it), 8-bit precision.
constexpr std::array<std::array<float, 3>, 17> kViridis{{
    {0.267f, 0.004f, 0.329f}, {0.282f, 0.094f, 0.416f}, {0.278f, 0.176f, 0.482f},
    {0.259f, 0.251f, 0.525f}, {0.231f, 0.322f, 0.545f}, {0.200f, 0.388f, 0.553f},
    {0.173f, 0.447f, 0.557f}, {0.149f, 0.510f, 0.557f}, {0.129f, 0.569f, 0.549f},
    {0.122f, 0.627f, 0.533f}, {0.157f, 0.682f, 0.502f}, {0.247f, 0.737f, 0.451f},
    {0.369f, 0.788f, 0.384f}, {0.518f, 0.831f, 0.294f}, {0.678f, 0.863f, 0.188f},
    {0.847f, 0.886f, 0.098f}, {0.992f, 0.906f, 0.145f},
}};

}  // namespace

namespace {
// Both table kinds: every entry corrected from l0 to the step; the step becomes the new l0.
template <class Table>
Table opacity_corrected_table(const Table& table, double step_length, bool correct_indirect) {
  check_step(step_length);
  Table out = table;
  correct_entries(out.entries, table.l0, step_length, correct_indirect);
  out.l0 = step_length;
  return out;
}
}  // namespace

TfTable1D opacity_corrected(const TfTable1D& table, double step_length, bool correct_indirect) {
  return opacity_corrected_table(table, step_length, correct_indirect);
}

TfTable2D opacity_corrected(const TfTable2D& table, double step_length, bool correct_indirect) {
  return opacity_corrected_table(table, step_length, correct_indirect);
}

std::array<float, 3> perceptual_color(double t) {
  const double c = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0);
  const double x = c * static_cast<double>(kViridis.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), kViridis.size() - 2);
  const float w = static_cast<float>(x - static_cast<double>(i));
  std::array<float, 3> rgb{};
  for (int k = 0; k < 3; ++k) rgb[k] = kViridis[i][k] + w * (kViridis[i + 1][k] - kViridis[i][k]);
  return rgb;
}

TfTable2D make_default_tf_2d(std::size_t value_bins, std::size_t gradient_bins, const DefaultTfParams& p) {
  if (value_bins < 2 || gradient_bins < 2 || value_bins > 4096 || gradient_bins > 4096)
    throw std::invalid_argument("a 2D TF table needs 2 to 4096 bins along each axis");
  TfTable2D table;
  table.value_bins = value_bins;
  table.gradient_bins = gradient_bins;
  table.entries.resize(value_bins * gradient_bins);
  const double g_span = std::max(1e-9, 1.0 - p.g_start);
  for (std::size_t j = 0; j < gradient_bins; ++j) {
    const double g = static_cast<double>(j) / static_cast<double>(gradient_bins - 1);
    const float alpha = static_cast<float>(p.peak_opacity * std::clamp((g - p.g_start) / g_span, 0.0, 1.0));
    for (std::size_t i = 0; i < value_bins; ++i) {
      const double s = static_cast<double>(i) / static_cast<double>(value_bins - 1);
      TfSample& e = table.at(i, j);
      e.color = perceptual_color(p.color_lo + (p.color_hi - p.color_lo) * s);
      e.alpha = alpha;
      const float ind = static_cast<float>(p.indirect_fraction) * alpha;
      e.indirect = {ind, ind, ind};
      e.shading = 1.f;
    }
  }
  return table;
}

void apply_faux_shading(TfTable1D& table, float reference_alpha) { faux_shade_entries(table.entries, reference_alpha); }
void apply_faux_shading(TfTable2D& table, float reference_alpha) { faux_shade_entries(table.entries, reference_alpha); }

}  // namespace tfwb
