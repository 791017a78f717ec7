#pragma once
// Where the readers of |grad f| per voxel (the 2D histogram, the contour spectrum, probing) take
// it from: magnitudes held in memory (GradientField::magnitudes, 4 bytes a voxel), or the volume
// itself, each piece computed from its voxels' neighbours as it is read, bit for bit the held
// numbers (classify/analysis/gradient.h), so that a large volume's readers need no full-size
// field. Computed pieces cost a gradient pass over their rows each time they are read.
#include <cstddef>
#include <span>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

// Callers that read the magnitudes more than once (g_max and a histogram, a workbench's
// histograms and probes) hold them up to this many voxels (64 MiB of floats); above, they let
// each reader compute them, so that a large volume never carries 4 bytes a voxel more.
inline constexpr std::size_t kHeldMagnitudeVoxels = std::size_t{256} * 256 * 256;
inline bool holds_magnitudes(const Volume& volume) { return volume.voxel_count() <= kHeldMagnitudeVoxels; }

// |grad f| of voxels [first, first + count) (x fastest) into `out`, the numbers of
// GradientField::magnitudes(), on the calling thread. Throws std::out_of_range past the volume.
void gradient_magnitudes_of(const Volume& volume, std::size_t first, std::size_t count, float* out);

class MagnitudeSource {
 public:
  // Held magnitudes, one per voxel (implicit: a span is the usual source).
  MagnitudeSource(std::span<const float> held) : held_(held), size_(held.size()) {}  // NOLINT
  MagnitudeSource(const std::vector<float>& held) : MagnitudeSource(std::span<const float>(held)) {}  // NOLINT
  // Computed from `volume` (which must outlive the source) when read.
  static MagnitudeSource computed_from(const Volume& volume) { return MagnitudeSource(volume); }

  std::size_t size() const { return size_; }
  bool held() const { return volume_ == nullptr; }
  // The magnitudes of voxels [first, first + count): into the held ones, or `scratch` (room for
  // `count`) filled.
  const float* read(std::size_t first, std::size_t count, float* scratch) const {
    if (!volume_) return held_.data() + first;
    gradient_magnitudes_of(*volume_, first, count, scratch);
    return scratch;
  }
  float at(std::size_t i) const {
    float m;
    return *read(i, 1, &m);
  }

 private:
  explicit MagnitudeSource(const Volume& volume) : volume_(&volume), size_(volume.voxel_count()) {}
  std::span<const float> held_;
  const Volume* volume_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace tfwb
