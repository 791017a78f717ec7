#pragma once
// Transfer-function lookup tables: what widgets rasterize into and what the renderer, the
// reference integrator and pre-integration read. No GL here.
//
// Sampling convention: a 1D table with N entries holds s_i = i / (N - 1), i = 0..N-1, so both
// ends of the scalar domain [0, 1] are entries; between entries the TF is linear. A 2D table
// holds (s_i, g_j) = (i / (Ns - 1), j / (Ng - 1)), value index fastest.
#include <array>
#include <cstddef>
#include <vector>

namespace tfwb {

// One TF entry: the channels of DESIGN.md's optical model.
struct TfSample {
  std::array<float, 3> color{0.f, 0.f, 0.f};     // reflective colour, non-associated RGB in [0,1]
  float alpha = 0.f;                             // opacity for the reference length l0
  std::array<float, 3> indirect{0.f, 0.f, 0.f};  // indirect attenuation per channel; transport colour = 1 - indirect
  float shading = 1.f;                           // shading weight in [0,1]: how much of the surface scalar applies

  bool operator==(const TfSample&) const = default;
};

// A 1D table over s in [0, 1].
struct TfTable1D {
  std::vector<TfSample> entries;  // at least 2
  double l0 = 1.0;                // reference length of `alpha` in mm (default: the smallest voxel spacing)

  std::size_t size() const { return entries.size(); }
  // Linear interpolation between entries; s is clamped to [0, 1].
  TfSample lookup(double s) const;
};

// A 2D table over (s, g) in [0, 1]^2, value index fastest.
struct TfTable2D {
  std::size_t value_bins = 256;
  std::size_t gradient_bins = 128;
  std::vector<TfSample> entries;  // value_bins * gradient_bins
  double l0 = 1.0;  // as TfTable1D::l0

  TfSample& at(std::size_t i_value, std::size_t j_gradient) { return entries[i_value + value_bins * j_gradient]; }
  const TfSample& at(std::size_t i_value, std::size_t j_gradient) const {
    return entries[i_value + value_bins * j_gradient];
  }
  // Bilinear interpolation; s and g are clamped to [0, 1].
  TfSample lookup(double s, double g) const;
};

// Linear blend a + t (b - a) of every channel.
TfSample mix(const TfSample& a, const TfSample& b, float t);

}  // namespace tfwb
