#pragma once
// An RGBA32F lookup-table texture (1D, 2D or 3D; linear filtering, clamped to its edges) with a
// CPU copy of what it holds, so that a new table uploads only the box of texels that changed.
// Internal to render/.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "render/gl/gl_objects.h"
#include "render/slicer/table_upload.h"

namespace tfwb {

// Texels along x (fastest), y and z; 1 along the axes a texture does not have.
struct TexelExtent {
  std::size_t x = 1, y = 1, z = 1;
  std::size_t count() const { return x * y * z; }
  bool operator==(const TexelExtent&) const = default;
};

// Half-open texel ranges [x0, x1) x [y0, y1) x [z0, z1).
struct TexelBox {
  std::size_t x0 = 0, x1 = 0, y0 = 0, y1 = 0, z0 = 0, z1 = 0;
  std::size_t count() const { return (x1 - x0) * (y1 - y0) * (z1 - z0); }
};

// The smallest box holding every texel (4 floats) whose bits differ between `before` and
// `after`, both extent.count() texels; nullopt when none does.
std::optional<TexelBox> changed_texels(std::span<const float> before, std::span<const float> after, const TexelExtent& extent);

class TableTexture {
 public:
  // Makes the texture hold `texels` (extent.count() RGBA, x fastest) as a `dimensions`-D
  // texture: new storage when there is none or the extent or dimensions differ, else only the
  // box of changed texels (nothing, and no GL call, when none changed). Throws
  // std::invalid_argument for an extent beyond the GL's texture size limit.
  TableUpload assign(const GlApi& gl, int dimensions, const TexelExtent& extent, std::span<const float> texels);
  void reset();

  GLuint id() const { return texture_.id(); }
  explicit operator bool() const { return static_cast<bool>(texture_); }

 private:
  GlTexture texture_;
  int dimensions_ = 0;
  TexelExtent extent_;
  std::vector<float> texels_;  // what the texture holds
  std::vector<float> staging_;  // a changed box that is not contiguous in texels_, packed
};

}  // namespace tfwb
