#include "render/slicer/table_texture.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/gl/gl_error.h"

namespace tfwb {
namespace {

constexpr std::size_t kTexelBytes = 4 * sizeof(float);

bool same_texel(const float* a, const float* b) { return std::memcmp(a, b, kTexelBytes) == 0; }

GLenum texture_target(int dimensions) {
  return dimensions == 1 ? GL_TEXTURE_1D : dimensions == 2 ? GL_TEXTURE_2D : GL_TEXTURE_3D;
}

}  // namespace

std::optional<TexelBox> changed_texels(std::span<const float> before, std::span<const float> after, const TexelExtent& extent) {
  if (before.size() != 4 * extent.count() || after.size() != before.size())
    throw std::invalid_argument("changed_texels: both tables must hold the extent's texels");
  const std::size_t row_floats = 4 * extent.x;
  TexelBox box{.x0 = extent.x, .x1 = 0, .y0 = extent.y, .y1 = 0, .z0 = extent.z, .z1 = 0};
  bool any = false;
  for (std::size_t z = 0; z < extent.z; ++z) {
    for (std::size_t y = 0; y < extent.y; ++y) {
      const float* a = before.data() + row_floats * (y + extent.y * z);
      const float* b = after.data() + row_floats * (y + extent.y * z);
      if (std::memcmp(a, b, row_floats * sizeof(float)) == 0) continue;  // the common case, at memcmp speed
      std::size_t lo = 0, hi = extent.x;
      while (same_texel(a + 4 * lo, b + 4 * lo)) ++lo;
      while (same_texel(a + 4 * (hi - 1), b + 4 * (hi - 1))) --hi;
      box.x0 = std::min(box.x0, lo);
      box.x1 = std::max(box.x1, hi);
      box.y0 = std::min(box.y0, y);
      box.y1 = std::max(box.y1, y + 1);
      box.z0 = std::min(box.z0, z);
      box.z1 = z + 1;
      any = true;
    }
  }
  if (!any) return std::nullopt;
  return box;
}

TableUpload TableTexture::assign(const GlApi& gl, int dimensions, const TexelExtent& extent, std::span<const float> texels) {
  if (dimensions < 1 || dimensions > 3 || texels.size() != 4 * extent.count() || extent.count() == 0 ||
      (dimensions < 3 && extent.z != 1) || (dimensions < 2 && extent.y != 1))
    throw std::invalid_argument("a table texture needs 1 to 3 dimensions and 4 floats per texel of its extent");
  TexelBox box;
  bool reallocated = false;
  if (!texture_ || dimensions != dimensions_ || extent != extent_) {
    GLint max_size = 0;
    gl.GetIntegerv(dimensions == 3 ? GL_MAX_3D_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE, &max_size);
    for (const std::size_t edge : {extent.x, extent.y, extent.z})
      if (edge > static_cast<std::size_t>(max_size))
        throw std::invalid_argument("a table of " + std::to_string(edge) + " texels along one axis exceeds this GL's " +
                                    std::to_string(dimensions) + "D texture limit of " + std::to_string(max_size));
    GlTexture texture = make_texture(gl, texture_target(dimensions));
    const auto x = static_cast<GLsizei>(extent.x), y = static_cast<GLsizei>(extent.y), z = static_cast<GLsizei>(extent.z);
    if (dimensions == 1) gl.TextureStorage1D(texture.id(), 1, GL_RGBA32F, x);
    else if (dimensions == 2) gl.TextureStorage2D(texture.id(), 1, GL_RGBA32F, x, y);
    else gl.TextureStorage3D(texture.id(), 1, GL_RGBA32F, x, y, z);
    set_linear_clamped(gl, texture.id());
    texture_ = std::move(texture);
    dimensions_ = dimensions;
    extent_ = extent;
    texels_.assign(texels.begin(), texels.end());
    box = {.x0 = 0, .x1 = extent.x, .y0 = 0, .y1 = extent.y, .z0 = 0, .z1 = extent.z};
    reallocated = true;
  } else {
    const std::optional<TexelBox> changed = changed_texels(texels_, texels, extent);
    if (!changed) return {};
    box = *changed;
    // Outside the box nothing changed, so copying the box keeps texels_ equal to `texels`.
    for (std::size_t z = box.z0; z < box.z1; ++z)
      for (std::size_t y = box.y0; y < box.y1; ++y) {
        const std::size_t at = 4 * (box.x0 + extent.x * (y + extent.y * z));
        std::copy_n(texels.data() + at, 4 * (box.x1 - box.x0), texels_.data() + at);
      }
  }

  // The box's texels in GL's order: straight from texels_ when they are contiguous there.
  const std::size_t width = box.x1 - box.x0, height = box.y1 - box.y0, depth = box.z1 - box.z0;
  const bool whole_rows = width == extent.x;
  const bool contiguous = (height == 1 && depth == 1) || (whole_rows && (depth == 1 || height == extent.y));
  const float* data = texels_.data() + 4 * (box.x0 + extent.x * (box.y0 + extent.y * box.z0));
  if (!contiguous) {
    staging_.resize(4 * box.count());
    float* out = staging_.data();
    for (std::size_t z = box.z0; z < box.z1; ++z)
      for (std::size_t y = box.y0; y < box.y1; ++y, out += 4 * width)
        std::copy_n(texels_.data() + 4 * (box.x0 + extent.x * (y + extent.y * z)), 4 * width, out);
    data = staging_.data();
  }
  const auto x0 = static_cast<GLint>(box.x0), y0 = static_cast<GLint>(box.y0), z0 = static_cast<GLint>(box.z0);
  const auto w = static_cast<GLsizei>(width), h = static_cast<GLsizei>(height), d = static_cast<GLsizei>(depth);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  if (dimensions == 1) gl.TextureSubImage1D(texture_.id(), 0, x0, w, GL_RGBA, GL_FLOAT, data);
  else if (dimensions == 2) gl.TextureSubImage2D(texture_.id(), 0, x0, y0, w, h, GL_RGBA, GL_FLOAT, data);
  else gl.TextureSubImage3D(texture_.id(), 0, x0, y0, z0, w, h, d, GL_RGBA, GL_FLOAT, data);
  check_gl_error(gl, "uploading a lookup table");
  return {.texels = box.count(), .reallocated = reallocated};
}

void TableTexture::reset() {
  texture_.reset();
  dimensions_ = 0;
  extent_ = {};
  texels_ = {};
  staging_ = {};
}

}  // namespace tfwb
