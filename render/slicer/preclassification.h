#pragma once
// Pre-classification (for comparison with post-classification and pre-integration): the TF is
// applied at the voxels and the resulting associated colours are interpolated, seed ch. 6.2.
#include <array>
#include <optional>
#include <stop_token>
#include <vector>

#include "render/slicer/scene_data.h"

namespace tfwb {

// Per voxel (alpha c, alpha) with alpha for the TF's l0, from tf_1d at s or tf_2d at (s, g), or
// (s, y) where the scene has a y axis.
// Throws std::invalid_argument when the scene lacks the TF (or the gradients a 2D TF needs).
std::vector<std::array<float, 4>> preclassify(const SceneData& scene);
// The same, for a worker thread: nullopt once `stop` is requested (looked at every 1024 voxels).
std::optional<std::vector<std::array<float, 4>>> preclassify(const SceneData& scene, std::stop_token stop);

}  // namespace tfwb
