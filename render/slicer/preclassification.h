#pragma once
// Pre-classification (for comparison with post-classification and pre-integration): the TF is
// applied at the voxels and the resulting associated colours are interpolated, seed ch. 6.2.
// The CPU's classified voxels, which the reference integrates (ReferenceOptions::
// integrate_preclassified); the slice renderer classifies in its shader the same way
// (shaders/slice/pass_eye_slab.glsl classified_at).
#include <array>
#include <vector>

#include "render/slicer/scene_data.h"

namespace tfwb {

// Per voxel (alpha c, alpha) with alpha for the TF's l0, from tf_1d at s or tf_2d at (s, g), or
// (s, y) where the scene has a y axis.
// Throws std::invalid_argument when the scene lacks the TF (or the gradients a 2D TF needs).
std::vector<std::array<float, 4>> preclassify(const SceneData& scene);

}  // namespace tfwb
