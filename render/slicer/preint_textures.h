#pragma once
// The slice renderer's pre-integration textures: the table (2D for a 1D TF, 3D for a 2D TF) or
// the TF's integrals (2D), with their indirect channels, and what a frame checks them against.
// A table's texels hold the associated colour and preint_texel_a: its opacity, or past optical
// depth 9 its depth, which the shaders rescale to a slab's length.
#include <cstddef>
#include <vector>

#include "render/slicer/scene_data.h"
#include "render/slicer/table_texture.h"
#include "render/slicer/table_upload.h"

namespace tfwb {

// A table texel's A for a slab of opacity `alpha` and optical depth `depth`: alpha itself up to
// depth kPreintKneeDepth (so that filtering and compositing read the opacity, as without
// depths), beyond it 1 - exp(-9) + (depth - 9) exp(-9), which goes on from the opacity with its
// slope and keeps the depth (float resolves it to 1e-3 up to a depth of about 1e4) where float
// rounds the opacity to 1. The shaders invert it (optics.glsl preint_entry_depth).
inline constexpr double kPreintKneeDepth = 9.0;
float preint_texel_a(float alpha, double depth);

struct PreintTextures {
  TableTexture table, indirect;
  std::size_t size = 0;
  std::size_t gradient_bins = 0;  // 1: table for a 1D TF, > 1: for a 2D TF
  double length_mm = 0.0;
  bool integrals = false;  // PreintegrationTexture::integrals
  double l0_mm = 0.0;

  // Throws std::invalid_argument for a malformed table. `nodes_changed` tells whether the node
  // spacing (size, gradient bins or kind), on which the bricks' visibility in preint depends,
  // changed.
  TableUpload set(const GlApi& gl, const PreintegrationTexture& texture, bool& nodes_changed);

 private:
  std::vector<float> texels_;  // a table's texels where they differ from its RGBA, kept for the next upload
};

}  // namespace tfwb
