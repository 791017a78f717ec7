#pragma once
// The slice renderer's pre-integration textures: the table (2D for a 1D TF, 3D for a 2D TF) or
// the TF's integrals (2D), with their indirect channels, and what a frame checks them against.
// A table's texels hold (associated colour, optical depth): the shaders rescale the depth to a
// slab's length (PreintegrationTexture::depth).
#include <cstddef>
#include <vector>

#include "render/slicer/scene_data.h"
#include "render/slicer/table_texture.h"
#include "render/slicer/table_upload.h"

namespace tfwb {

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
  std::vector<float> texels_;  // a table's (C, depth), kept for the next upload's memory
};

}  // namespace tfwb
