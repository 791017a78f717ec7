#pragma once
// Gradient of the data values in physical units (data units per mm): central differences,
// one-sided at the borders, spacing-aware. Computed multi-threaded.
#include <array>
#include <span>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

class GradientField {
 public:
  static GradientField compute(const Volume& volume);

  const Dims& dims() const { return dims_; }
  std::span<const std::array<float, 3>> vectors() const { return vectors_; }
  std::span<const float> magnitudes() const { return magnitudes_; }

  // The p-th percentile (0..100) of the finite gradient magnitudes; 0 when there is none.
  double percentile(double p) const;

 private:
  Dims dims_{};
  std::vector<std::array<float, 3>> vectors_;
  std::vector<float> magnitudes_;
};

// g_max default of DESIGN.md.
inline constexpr double kDefaultGradientPercentile = 99.9;

}  // namespace tfwb
